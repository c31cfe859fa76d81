# ILPO on CartPole-v1 with the paper's step-1 length (1000 epochs; the authors' code used 100).
# About 30 minutes of step 1 on one core; configs/cartpole_ilpo.yaml (5 epochs) reaches the same
# curve: measured over 10 seeds, 500 by 50 interactions (see README).
name: cartpole_ilpo_paper
method: ilpo
seeds: 1
env:
  name: CartPole-v1
demos:
  generate: {expert: scripted, steps: 50000, noise: 0.25, seed: 0}
schedule: {interactions: 1000, eval_every: 50, eval_episodes: 10}
ilpo:
  epochs: 1000
