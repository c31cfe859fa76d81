# One run of the paper's CoinRun protocol at the paper's sizes: configs/coinrun_original_cpu.yaml
# (the original 2018 game's rules, the authors' step 2 and evaluation, the easy level 2) with
# 128 x 128 frames (the authors resized the game's 64 x 64 to 128 x 128) and
# configs/coinrun_easy.yaml's step 1 (37,000 demonstration steps, batch 100, 10 epochs).
#   build/ilpo run configs/coinrun_original.yaml [--set env.params.start_level=2973]
# The table's rows at these sizes: configs/paper/coinrun_original_cpu.yaml with the same five
# keys as --set overrides (its header has the command).
# Not measured: this project's machines have had no GPU so far. On a CPU one step of this size
# takes about 5.6 s (`ilpo bench train --only conv`, 128x128, batch 100, |Z| 7): 3,330 steps of
# step 1 are about 5 hours a model, so run it where `device: auto` finds CUDA (a CUDA build of
# LibTorch).
base: coinrun_original_cpu.yaml
name: coinrun_original
device: auto
threads: 2
env:
  params: {resolution: 128}
demos:
  generate: {steps: 37000}
ilpo:
  batch_size: 100
  epochs: 10
