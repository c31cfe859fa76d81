# ILPO on CoinRun, easy mode, at the paper's scale (ICML 2019, section 5.3 and appendix):
# 128 x 128 RGB observations, the conv/deconv networks, |Z| = 5, step-1 batch 100, 10 epochs,
# demonstrations from the planner expert on one fixed easy level (level 0 of procgen's rules),
# 1000 interactions of step 2.
# The paper used 1000 demonstration episodes; datasets here are sized in steps, and the planner
# with 25% random actions averages 37 steps an episode on this level (40 episodes measured), so
# 37,000 steps is about 1000 episodes.
#
# Step 1 at this scale is 10 x 333 = 3,330 gradient steps of ~130 G multiply-adds each (4x the
# 64 x 64 step): a day or more on this project's 2-core CPU, minutes on a GPU (`device: auto`). It must
# stream its minibatches from the dataset file: 37,000 decoded 128 x 128 pairs are 14.5 GB.
# configs/coinrun_easy_cpu.yaml is the variant sized for the CPU.
name: coinrun_easy
method: ilpo
seeds: 1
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
