# The appendix (deterministic vs 25%-random demonstrations, ILPO and BCO) under the authors' own
# protocol, with the keys of classic_control_original.yaml (read its header for why each is
# here): for ILPO one shared step-1 model per (environment, noise) trained with the sweep's first
# seed, 100 epochs, raw states, Glorot-uniform weights with zero biases, the extra linear layer
# in G; for both methods a reset at every evaluation and one greedy episode per evaluation.
# Compare with deterministic_demos.yaml (this project's defaults).
# Run:  scripts/reproduce_figure.sh deterministic_demos_original     (also --quick)
name: deterministic_demos_original
demos:
  generate: {expert: scripted, steps: 50000, seed: 0}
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
    method: [ilpo, bco]
    demos.generate.noise: [0.0, 0.25]
  cases:
    - {env.name: CartPole-v1}
    - {env.name: Acrobot-v1}
    - {env.name: MountainCar-v0}
