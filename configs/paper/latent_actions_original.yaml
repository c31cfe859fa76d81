# Figure 4 (|Z| in {1, 2, 3, 4} on CartPole-v1 and Acrobot-v1) under the authors' own protocol,
# with the keys of classic_control_original.yaml (read its header for why each is here): one
# shared step-1 model per (environment, |Z|) trained with the sweep's first seed, 100 epochs,
# raw states, Glorot-uniform weights with zero biases, the extra linear layer in G, a reset at
# every evaluation and one greedy episode per evaluation. No per-environment settings: the
# authors' code has none. Compare with latent_actions.yaml (this project's defaults).
# Run:  scripts/reproduce_figure.sh latent_actions_original     (also --quick)
name: latent_actions_original
method: ilpo
demos:
  generate: {expert: scripted, steps: 50000, noise: 0.25, seed: 0}
schedule: {interactions: 1000, eval_every: 50, eval_episodes: 1, reset_at_eval: true}
ilpo:
  share_step1: true
  epochs: 100
  normalize: false
  init: authors
  state_action_layer: true
sweep:
  seeds: 50
  grid:
    ilpo.latent_actions: [1, 2, 3, 4]
  cases:
    - {env.name: CartPole-v1}
    - {env.name: Acrobot-v1}
