# The paper's CoinRun comparison (ICML 2019, figure 5): ILPO against BCO on one easy CoinRun
# level at 128 x 128, both from the same planner demonstrations, over several seeds:
#   build/ilpo sweep configs/paper/coinrun.yaml
# procgen's hard mode of the same level 0: add `--set env.params.distribution_mode=hard` (or run
# configs/coinrun_hard.yaml); it is not a hard level (difficulty 1, no hazard). The paper's easy
# and hard levels on the original 2018 game's rules: configs/paper/coinrun_original_cpu.yaml.
# At this scale step 1 is hours per seed on a CPU; use a GPU (`device: auto`) or
# configs/coinrun_easy_cpu.yaml's sizes.
base: ../coinrun_easy.yaml  # every key is there
name: paper_coinrun
sweep: {seeds: 5, grid: {method: [ilpo, bco]}}
