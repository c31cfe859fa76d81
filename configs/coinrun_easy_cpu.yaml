# ILPO on CoinRun (level 0 of procgen's rules, easy mode) sized for this project's 2-core CPU
# machine: 64 x 64 (procgen's native size; the conv stack has one stride-2 level fewer than at
# 128), the paper's |Z| = 5, but
# 8,000 demonstration steps (212 planner episodes of ~38 steps) and batch 32 for 5 epochs at
# Adam lr 1e-3: 1,120 step-1 gradient steps, about 14 minutes here. The paper's lr 2e-4 had
# thousands of steps; with a few hundred it left G predicting "jump" or "not jump" only, so
# "right" from the spawn got the same latent as "no-op" and the remap could not learn which one
# a latent meant (docs/coinrun_log.md). One level with deterministic physics and greedy evaluation
# makes every evaluation episode the same, so one episode per evaluation is all the information
# there is.
#   build/ilpo run configs/coinrun_easy_cpu.yaml --out /tmp/coinrun-x      # ILPO, one seed
#   build/ilpo run configs/coinrun_easy_cpu.yaml --set method=bco          # BCO
#   build/ilpo sweep configs/paper/coinrun_cpu.yaml --jobs 2               # both, 5 seeds each
name: coinrun_easy_cpu
method: ilpo
seeds: 1
threads: 1
env:
  name: CoinRun
  params: {distribution_mode: easy, start_level: 0, num_levels: 1, resolution: 64}
demos:
  # 8,000 planner steps (212 episodes; the paper had 1,000). With 2,000 (and 15 epochs), step 2
  # from two of five step-1 models stood still short of the coin at most evaluations
  # (docs/coinrun_log.md, 2026-12-17).
  generate: {expert: planner, steps: 8000, noise: 0.25, seed: 0}
schedule:
  interactions: 1000
  eval_every: 100
  eval_episodes: 1
  # Training episodes (ILPO's and BCO's alike) end after 50 steps instead of the level's 1,000, so
  # that an agent stuck at the spawn comes back to its start 20 times in 1,000 interactions, not
  # once. The planner needs 22 steps; evaluation keeps the 1,000-step limit.
  train_episode_steps: 50
ilpo:
  net: conv
  latent_actions: 5
  batch_size: 32
  epochs: 5  # 5 x 224 = 1,120 gradient steps on 7,179 training transitions
  lr: 1e-3
  # Act by the mixture Σ_z π(z|s) π_ξ(a|z,s), not by the likeliest latent alone: from the same
  # step-1 models it raised the 5-seed mean from 4 to 6 at 7 of 11 evaluations
  # (docs/coinrun_log.md, 2026-12-15).
  act: marginal
  # Step 2 acts through a memory of how well each tried action's outcome fitted the latent policy
  # at the states it has been in, and tries untried actions where none fitted: with it, on
  # 2026-12-15's 5 seeds, all reached the coin by 500 interactions, without it 2 or 3 never did
  # (docs/coinrun_log.md). The memory does the exploring, so ε is 0.05 instead of 0.2.
  outcome_memory: true
  epsilon: 0.05
  # A training episode ends right after a transition that did not fit the latent policy while
  # the state still has untried actions; the next one walks back there through the actions that
  # fitted and tries another. Over 22 held-out runs (new step-2 seeds and six new step-1
  # models), the coin at 199 of 242 evaluations and above BCO at every one; without the reset,
  # models 0-9 reached it at 109 of 220 (README; docs/coinrun_log.md, 2026-12-17). Resets cost no
  # interaction, as with train_episode_steps above.
  reset_on_misfit: true
bc:
  normalize: false  # images are already scaled to [0, 1]
bco:
  normalize: false
  inverse_updates: 200
  policy_updates: 200
