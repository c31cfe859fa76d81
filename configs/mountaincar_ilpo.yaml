# ILPO on MountainCar-v0, with standardised states and deltas.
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
