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
# The table, each step-1 model trained once and loaded by every ILPO row and both protocols:
#   scripts/coinrun_original_tables.sh run OUT --models 10 --jobs 2 [--streams 2]
#   scripts/coinrun_original_tables.sh table OUT
# (step 1: configs/paper/coinrun_original_step1_cpu.yaml; then, per level, model K and step-2
# seed S = K (and K + 10 with --streams 2, the held-out streams), this sweep with
# --set seeds=[S] --set env.params.start_level=L --set ilpo.step1_checkpoint=MODEL_K).
# `build/ilpo sweep configs/paper/coinrun_original_cpu.yaml --jobs 2` alone runs the easy level
# with every ILPO row training its own step 1: the same results, 7 times the step-1 time.
# At the paper's sizes (configs/coinrun_original.yaml; not measured, it needs a GPU): the same
# sweep or tables with --set env.params.resolution=128 --set device=auto
# --set ilpo.batch_size=100 --set ilpo.epochs=10 --set demos.generate.steps=37000.
#
# Cost, measured on 2026-12-18 on this project's 2-core machine while other work kept its load
# at about 5 (so expect less on free cores): one shortened run,
#   /usr/bin/time -v build/ilpo run configs/coinrun_original_cpu.yaml --set ilpo.epochs=1 \
#     --set schedule.interactions=200
# took 3m37s wall, 1.6 GB resident: step 1 169 s (one epoch of 7,192 transitions: 136 s), step 2
# 0.15 s an interaction, an evaluation (10 episodes of at most 200 steps) 4.9 s, the 8,008
# demonstration steps 1.8 s (generated once per level, then cached), the reference returns 0.2 s.
# Extrapolated: a step-1 model (5 epochs) about 12 minutes; an ILPO row's step 2 about 7.5
# (2,200 x 0.15 s + 23 evaluations x 4.9 s); under greedy evaluation an episode that never
# reaches the coin runs the level's 1,000 steps, so up to 5 times the evaluation time, up to
# about 15 minutes; BCO was not measured at these sizes (about 8 minutes at 1,000 interactions on
# procgen's rules, README), so perhaps 15; the planner and random actions seconds. The table with
# 10 models per level and one step-2 stream: step 1 20 x 12 min = 4 h, then per level and seed 7
# ILPO rows x (7.5 + up to 15) + 2 x BCO 15 = up to 3.1 h, 20 of them up to 62 h: with --jobs 2
# about 2 + 31 hours at most. --streams 2 (held-out step-2 streams) doubles the step-2 part.
# Training each row's own step 1 instead would add 6 x 4 h.
# The pipeline check (numbers not results: 2 models, 600 demonstration steps, 1 epoch, 20
# interactions; 4 step-1 runs and 8 sweeps of 10 runs, --jobs 1, same machine):
#   /usr/bin/time -v scripts/coinrun_original_tables.sh run /tmp/tiny --models 2 --jobs 1 \
#     --set demos.generate.steps=600 --set ilpo.epochs=1 --set schedule.interactions=20 \
#     --set bco.inverse_updates=20 --set bco.policy_updates=20
#   scripts/coinrun_original_tables.sh table /tmp/tiny
# took 21m47s wall (777 s user; scripts/test.sh ran beside it most of that time), 0.4 GB
# resident: 4 step-1 runs of 21-28 s and 80 runs of 6-55 s, mostly process start, loading the
# model and evaluating; the table printed every row for both levels and protocols.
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
