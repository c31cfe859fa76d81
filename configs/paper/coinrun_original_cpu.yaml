# The paper's Figure 5 panels, CoinRun easy and CoinRun hard, on the game the paper ran: OpenAI's
# original CoinRun of 2018 (env.params.rules: coinrun2018: its level generator, physics and 7
# actions in its own order), at this project's CPU sizes: 64 x 64 frames (the game's own size; the
# authors resized them to 128 x 128).
#
# SKELETON (issue 29): the game and the two levels are set; the paper's protocol keys are still to
# come (evaluation with 10% random actions, 10 evaluation episodes of at most 200 steps, 2,200
# interactions, |Z| = 4, and the paper's step 2 without this project's additions). Until then the
# other keys are configs/coinrun_easy_cpu.yaml's, additions included.
#
# The levels, chosen by content with
#   build/ilpo envs describe-level --env CoinRun --env-param rules=coinrun2018 --level N --plan
# (the level seed is the 2018 game's: what it plays with num_levels N + 1 and no set_seed):
# - easy, level 2: difficulty 1, one section (x 5-7) one tile above the floor with nothing on it,
#   the coin at (8, 2): walk right, jump the one-tile step, walk on to the coin. No pit, no saw,
#   no enemy, no crate. The planner reaches the coin in 20 steps; 8,000 demonstration steps with
#   25% random actions are 278 episodes, all at the coin; random actions alone get 8.0.
# - hard, level 2973: difficulty 3, 22 columns to the coin. A 5-high rise (x 5-8, a 3-high crate
#   stack on it), then a platform at height 9 (x 9-16) with a gap in its middle: a 4-wide pit
#   (x 11-14) with lava at its floor, which a fall does not come back from. On the other side the
#   ground drops to height 6 (x 17-22), where a saw waits at (20, 6) right behind a 3-high crate
#   stack (x 19): the trap. The coin at (23, 6). The planner reaches the coin in 71 steps; 8,000
#   demonstration steps with 25% random actions are 112 episodes, mean return 7.23; random
#   actions alone get 0.
# Both levels' grids are in tests/data/coinrun2018/fixture.txt, derived independently of this
# project's code from the 2018 game's source.
#   build/ilpo sweep configs/paper/coinrun_original_cpu.yaml --jobs 2
base: ../coinrun_easy_cpu.yaml
name: paper_coinrun_original_cpu
env:
  params: {rules: coinrun2018, action_set: original, num_levels: 1, resolution: 64}
sweep:
  seeds: 10
  grid: {method: [ilpo, bco]}
  cases:
    - {env.params.start_level: 2}     # easy
    - {env.params.start_level: 2973}  # hard
