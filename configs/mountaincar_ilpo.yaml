# ILPO on MountainCar-v0, with standardised states and deltas. Three step-1 restarts, the one with
# the lowest validation L_min + L_exp kept: a single step 1 collapses its latent policy onto one
# latent in about one seed of five, and those seeds never reach the goal (docs/seed_failures.md).
name: mountaincar_ilpo
method: ilpo
seeds: 1
env:
  name: MountainCar-v0
demos:
  generate: {expert: scripted, steps: 50000, noise: 0.25, seed: 0}
schedule: {interactions: 1000, eval_every: 50, eval_episodes: 10}
ilpo:
  epochs: 30
  normalize: true
  step1_restarts: 3
