# The paper's CoinRun comparison (ICML 2019, figure 5): ILPO against BCO on one easy CoinRun
# level at 128 x 128, both from the same planner demonstrations, over several seeds:
#   build/ilpo sweep configs/paper/coinrun.yaml
# The hard level: add `--set env.params.distribution_mode=hard` (or run configs/coinrun_hard.yaml).
# At this scale step 1 is hours per seed on a CPU; use a GPU (`device: auto`) or
# configs/coinrun_easy_cpu.yaml's sizes.
name: paper_coinrun
method: ilpo
device: auto
threads: 2
env:
  name: CoinRun
  params: {distribution_mode: easy, start_level: 0, num_levels: 1, resolution: 128}
demos:
  generate: {expert: planner, steps: 37000, noise: 0.25, seed: 0}
schedule: {interactions: 1000, eval_every: 50, eval_episodes: 10}
ilpo:
  net: conv
  latent_actions: 5
  batch_size: 100
  epochs: 10
bc:
  normalize: false  # images are already scaled to [0, 1]
bco:
  normalize: false
sweep: {seeds: 5, grid: {method: [ilpo, bco]}}
