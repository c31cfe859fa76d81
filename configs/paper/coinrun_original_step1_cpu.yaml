# Step 1 only of configs/paper/coinrun_original_cpu.yaml's table: one ILPO step-1 model per seed
# and level, which every ILPO row and both evaluation protocols then load
# (ilpo.step1_checkpoint), so that the table trains each model once instead of once per row.
# Run by scripts/coinrun_original_tables.sh (which see); the models are
#   OUT/step1/runs/CoinRun__ilpo__start_level-L__sK/seed_K/ilpo_step1.pt
base: ../coinrun_original_cpu.yaml
name: paper_coinrun_original_step1_cpu
schedule: {interactions: 0}  # the offline phase and its checkpoint only
sweep:
  seeds: 10
  grid: {env.params.start_level: [2, 2973]}  # easy, hard
