# Held-out step-2 streams for the paper's step 2 on the 2018 rules: the row of
# configs/paper/coinrun_original_cpu.yaml that the paper ran (argmax latent, no outcome memory, no
# reset, ε 0.2, training episodes to the level's limit), alone, so that each step-1 model of the
# tables gets a second step-2 seed without the other rows' cost (BCO alone is 7-13 minutes a run).
# Its keys are those of configs/paper/coinrun_original_cpu.yaml (the same base and greedy
# protocol), so a run here differs from that row's runs only in its step-2 seed:
#   scripts/coinrun_original_tables.sh run OUT --models 10 --streams held-out \
#     --step1-from runs/coinrun_original --rows-config configs/paper/coinrun_original_heldout_cpu.yaml
# (step-2 seed S = K + 10 from step-1 model K of the earlier OUT; kept in
# docs/results/coinrun_original_heldout, the README's held-out line).
base: ../coinrun_original_cpu.yaml  # the protocol, every key with its source
name: paper_coinrun_original_heldout_cpu
schedule: {greedy_eval_episodes: 1}  # both protocols from each run, as in the tables
sweep:
  seeds: 10
  cases:
    - {method: ilpo, ilpo.act: argmax_latent}  # the paper's step 2
