# ILPO on OpenAI's original CoinRun of 2018 (env.params.rules: coinrun2018) with the ILPO
# authors' budget and evaluation and the paper's own step 2, at this project's CPU sizes: 64 x 64
# frames (the game's own size; the authors resized them to 128 x 128). The base of the paper's
# table, configs/paper/coinrun_original_cpu.yaml (its header: the levels, the rows, the cost, the
# commands). One seed on the easy level:
#   build/ilpo run configs/coinrun_original_cpu.yaml --out /tmp/coinrun-original
# The keys below are those that differ from configs/coinrun_easy_cpu.yaml (procgen's rules),
# whose step-1 sizes (8,000 planner demonstration steps with 25% random actions, batch 32, 5
# epochs at Adam lr 1e-3) and BCO settings are kept: a CPU step-1 model at 64 x 64 is about 15
# minutes there.
# Sources: "issue 29" is its comparison with the authors' CoinRun code; ε 0.2 is also in
# ashedwards/ILPO models/image_policy.py (the greedy action with probability 0.8) and |Z| = 4 in
# models/coin_utils.py (--n_actions, default 4).
base: coinrun_easy_cpu.yaml
name: coinrun_original_cpu
env:
  # The 2018 game, its 7 actions in its own order; level 2 is the easy level (the hard one, 2973,
  # is a --set or a sweep case: configs/paper/coinrun_original_cpu.yaml).
  params: {rules: coinrun2018, action_set: original, num_levels: 1, resolution: 64, start_level: 2}
schedule:
  interactions: 2200      # step 2's budget in the authors' code (issue 29)
  eval_every: 100         # as configs/coinrun_easy_cpu.yaml: 23 evaluations (the issue names none)
  eval_episodes: 10       # 10 evaluation episodes (issue 29; the paper's protocol)
  eval_epsilon: 0.1       # each evaluation action uniformly random with probability 0.1 (issue 29)
  eval_max_steps: 200     # evaluation episodes end after 200 steps (issue 29)
  train_episode_steps: 0  # training episodes run to the level's own 1,000-step limit (the paper)
  # Not set: the authors' code evaluates in the training env, so each evaluation also restarts
  # the training episode (image_policy.py: `terminal = True` after eval_policy); with evaluations
  # every 100 interactions that would cap training episodes at 100 steps, and issue 29 asks for
  # episodes to the level's limit. `--set schedule.reset_at_eval=true` for the authors' way.
  reset_at_eval: false
ilpo:
  latent_actions: 4       # |Z| = 4 (issue 29; models/coin_utils.py --n_actions 4), not 7
  act: argmax_latent      # the paper's greedy action: the remap's best for the likeliest latent
  outcome_memory: false   # not in the paper: this project's addition (README, CoinRun)
  reset_on_misfit: false  # not in the paper; needs outcome_memory
  epsilon: 0.2            # the paper's step-2 exploration (image_policy.py: greedy with p 0.8)
