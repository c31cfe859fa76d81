# ILPO on Acrobot-v1. Acrobot is where ILPO can collapse onto one latent: standardising states
# and deltas (ilpo.normalize) and longer step-1 training are what make it work, and three step-1
# restarts (the lowest validation L_min + L_exp kept) catch the seeds where it still collapses
# (docs/seed_failures.md).
name: acrobot_ilpo
method: ilpo
seeds: 1
env:
  name: Acrobot-v1
demos:
  generate: {expert: scripted, steps: 50000, noise: 0.25, seed: 0}
schedule: {interactions: 1000, eval_every: 50, eval_episodes: 10}
ilpo:
  epochs: 60
  normalize: true
  step1_restarts: 3
