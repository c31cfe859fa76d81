# ILPO on CoinRun level 0 in procgen's hard mode (enemies on flat ground, random colour themes),
# at the paper's scale (ICML 2019, section 5.3 and appendix):
# 128 x 128 RGB observations, the conv/deconv networks, |Z| = 5, step-1 batch 100, 10 epochs,
# demonstrations from the planner expert on that one level, 1000 interactions of step 2.
#
# Level 0 in hard mode is NOT a hard level: under procgen's rules it is difficulty 1, one section
# 4 above the floor (x 5-8) with one 2-high crate stack, the coin at (9, 5), no pit, no saw, no
# enemy; easy level 0's layout with its crates moved and other colours (`build/ilpo envs
# describe-level --level 0 --env-param distribution_mode=hard`). The paper's hard level (a gap
# that cannot be recovered from, a trap once across) is set on the original 2018 game's rules in
# configs/paper/coinrun_original_cpu.yaml (level 2973).
# The paper used 1000 demonstration episodes; datasets here are sized in steps, and the planner
# with 25% random actions averages 38 steps an episode on this level (40 episodes measured), so
# 37,000 steps is about 970 episodes.
#
# Step 1 at this scale is 10 x 333 = 3,330 gradient steps of ~130 G multiply-adds each (4x the
# 64 x 64 step): a day or more on this project's 2-core CPU, minutes on a GPU (`device: auto`). It must
# stream its minibatches from the dataset file: 37,000 decoded 128 x 128 pairs are 14.5 GB.
# configs/coinrun_easy_cpu.yaml is the CPU-sized variant (of the easy level).
base: coinrun_easy.yaml  # the same sizes; only the level's mode differs
name: coinrun_hard
env:
  params: {distribution_mode: hard}
