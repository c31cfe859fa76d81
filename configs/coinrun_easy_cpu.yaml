# ILPO on CoinRun (easy level 0) sized for this project's 2-core CPU machine: 64 x 64 (procgen's
# native size; the conv stack has one stride-2 level fewer than at 128), the paper's |Z| = 5 and
# batch 100, but 2,000 demonstration steps (~54 planner episodes of ~37 steps) and 5 epochs:
# 5 x 18 = 90 step-1 gradient steps. Sizing: one step-1 step at 64 x 64, batch 100, is ~33 G
# multiply-adds (most in the generator's deconvolutions over B x |Z| = 500 images); measured
# 24.6 s single-threaded while the machine was shared with load ~12, so expect 10-40 minutes of
# step 1 depending on the load. Step 2 evaluates every 100 interactions to save greedy episodes.
#   build/ilpo run configs/coinrun_easy_cpu.yaml --set seeds=1 --out /tmp/coinrun-x
# BCO on the same data: --set method=bco (its image networks use the smaller Conv15 -> Conv30).
name: coinrun_easy_cpu
method: ilpo
seeds: 1
threads: 2
env:
  name: CoinRun
  params: {distribution_mode: easy, start_level: 0, num_levels: 1, resolution: 64}
demos:
  generate: {expert: planner, steps: 2000, noise: 0.25, seed: 0}
schedule: {interactions: 1000, eval_every: 100, eval_episodes: 10}
ilpo:
  net: conv
  latent_actions: 5
  batch_size: 100
  epochs: 5
bc:
  normalize: false  # images are already scaled to [0, 1]
bco:
  normalize: false
  inverse_updates: 200
  policy_updates: 200
