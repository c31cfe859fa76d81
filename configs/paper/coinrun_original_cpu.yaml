# The paper's Figure 5 panels, CoinRun easy and CoinRun hard, on the game the paper ran: OpenAI's
# original CoinRun of 2018 (env.params.rules: coinrun2018: its level generator, physics and 7
# actions in its own order), at this project's CPU sizes: 64 x 64 frames (the game's own size; the
# authors resized them to 128 x 128).
#
# The protocol is the authors' (configs/coinrun_original_cpu.yaml, every key with its source):
# 2,200 step-2 interactions, |Z| = 4, ε 0.2, training episodes to the level's limit, and every
# 100 interactions 10 evaluation episodes of at most 200 steps with 10% random actions
# (schedule.eval_epsilon 0.1, schedule.eval_max_steps 200). The cases are the table's rows: the
# paper's step 2, then each of this project's additions switched on alone (reset_on_misfit
# needs the outcome memory, so its row has both), then all four (with the paper's ε 0.2), BCO
# with the same budget, the planner and random actions. 50-step training episodes and reset_on_misfit restart the level at no interaction's
# cost: they assume the environment can be restarted at will.
#
# Greedy evaluation, the second protocol, comes from the same runs: schedule.greedy_eval_episodes
# below makes every evaluation also play greedily (no random actions, the level's 1,000-step
# limit), into the curve columns greedy_return_mean and greedy_return_std. Training does not
# depend on the protocol (the evaluation's random draws have their own seed stream), so one run
# serves both. One greedy episode, not 10: on one level of the 2018 game nothing but the actions
# changes an episode (tests/envs/coinrun2018_test.cpp, "plays the same episode from every reset
# seed"), so ten greedy episodes of a deterministic policy are ten copies of one. Random actions
# are not deterministic: their row plays 10.
#
# The table, each step-1 model trained once and loaded by every ILPO row:
#   scripts/coinrun_original_tables.sh run OUT --models 10 --jobs 2 [--first K] [--streams 2]
#   scripts/coinrun_original_tables.sh keep OUT docs/results/coinrun_original
#   scripts/coinrun_original_tables.sh table docs/results/coinrun_original
# (`run` also writes step 1's ceiling per model and level, OUT/oracle/L/mK.txt: `ilpo labels
# --oracle` with both rules; `scripts/coinrun_original_tables.sh oracle OUT` alone adds it to
# models trained before.)
# (for each model K: step 1 with configs/paper/coinrun_original_step1_cpu.yaml, seed K, both
# levels; then per level this sweep with --set seeds=[S] --set env.params.start_level=L
# --set ilpo.step1_checkpoint=MODEL_K, S = K (and K + 10 with --streams 2, held-out streams;
# configs/paper/coinrun_original_heldout_cpu.yaml runs them for the paper's row alone)).
# `build/ilpo sweep configs/paper/coinrun_original_cpu.yaml --jobs 2` alone runs the easy level
# with every ILPO row training its own step 1: the same results, 6 times the step-1 time.
# At the paper's sizes (configs/coinrun_original.yaml; not measured, it needs a GPU): the same
# sweep or tables with --set env.params.resolution=128 --set device=auto
# --set ilpo.batch_size=100 --set ilpo.epochs=10 --set demos.generate.steps=37000.
#
# Cost, measured on 2026-12-23 on this project's 2-core machine with --jobs 2 (model 0, before
# BCO's case was moved first; scripts/test.sh ran beside part of the hard level's sweep): a
# step-1 model 359-361 s per level (both levels at once); the rows sweep 974 s on the easy level
# and 1,412 s on the hard one, its runs: ILPO rows 169-267 s (easy) and 184-308 s (hard), of
# which about 100 s step 2's 2,200 interactions and the rest the 23 evaluations under both
# protocols; BCO 416 s and 786 s; the planner and random actions 0.1 s. So about 46 minutes a
# model for both levels, and the table's 10 models about 7.5 hours. The times of every kept run
# are in docs/results/coinrun_original/rows/L/sS/seconds.csv. Before both protocols came from
# one run (schedule.greedy_eval_episodes) and the greedy protocol played one episode instead of
# ten, a model cost about 2 x 25 minutes of sweeps more.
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
base: ../coinrun_original_cpu.yaml  # the protocol, every key with its source
name: paper_coinrun_original_cpu
schedule: {greedy_eval_episodes: 1}  # the greedy protocol beside the paper's (above)
sweep:
  seeds: 10
  cases:
    # BCO first: its run is the longest (7-13 minutes against 3-5 for an ILPO row), so with
    # --jobs 2 the ILPO rows run beside it instead of leaving a core idle at the end.
    - {method: bco}                                # BCO, the same demonstrations and budget
    - {method: ilpo, ilpo.act: argmax_latent}      # the paper's step 2
    - {method: ilpo, ilpo.act: marginal}           # + acting by the mixture over latents
    - {method: ilpo, ilpo.outcome_memory: true}    # + the outcome memory
    - {method: ilpo, ilpo.outcome_memory: true, ilpo.reset_on_misfit: true}  # + reset on a misfit
    - {method: ilpo, schedule.train_episode_steps: 50}                      # + 50-step episodes
    - {method: ilpo, ilpo.act: marginal, ilpo.outcome_memory: true, ilpo.reset_on_misfit: true,
       schedule.train_episode_steps: 50}           # all four
    - {method: expert}                             # the planner
    - {method: random, schedule.greedy_eval_episodes: 10}  # uniformly random actions
