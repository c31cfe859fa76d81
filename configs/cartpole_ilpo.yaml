# ILPO on CartPole-v1 from 50,000 state-only demonstration transitions (25% random actions).
# Run: build/ilpo run configs/cartpole_ilpo.yaml   (every key: build/ilpo config describe)
# remap_importance_weights: in the first 50 interactions a greedy policy that repeats one action
# can fill step 2's buffer with it, and the remap then maps every latent to it (3 seeds of 50
# without the weights, none with them: docs/seed_failures.md).
name: cartpole_ilpo
method: ilpo
seeds: 1
env:
  name: CartPole-v1
demos:
  generate: {expert: scripted, steps: 50000, noise: 0.25, seed: 0}
schedule: {interactions: 1000, eval_every: 50, eval_episodes: 10}
ilpo:
  epochs: 5
  remap_importance_weights: true
