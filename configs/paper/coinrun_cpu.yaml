# The paper's CoinRun comparison (Figure 5) at configs/coinrun_easy_cpu.yaml's CPU sizes: ILPO
# against BCO on one easy 64 x 64 level, 5 seeds each, from the same planner demonstrations.
#   build/ilpo sweep configs/paper/coinrun_cpu.yaml --jobs 2
# Timings and results: README, "CoinRun from pixels".
base: ../coinrun_easy_cpu.yaml  # every key, and why it has its value, is there
name: paper_coinrun_cpu
sweep: {seeds: 5, grid: {method: [ilpo, bco]}}
