# LAPO (Schmidt and Jiang, ICLR 2024) on Acrobot-v1 with the demonstrations, schedule and budget of
# configs/acrobot_ilpo.yaml (50,000 state-only transitions, 25% random actions; 1,000 interactions,
# greedy evaluation every 50). Every lapo.* key keeps its default (see ilpo/methods/lapo/lapo_options.h).
# Run: build/ilpo run configs/lapo_acrobot.yaml --set seeds=3
name: lapo_acrobot
method: lapo
seeds: 1
env:
  name: Acrobot-v1
demos:
  generate: {expert: scripted, steps: 50000, noise: 0.25, seed: 0}
schedule: {interactions: 1000, eval_every: 50, eval_episodes: 10}
