# The paper's appendix: demonstrations from a deterministic expert (noise 0) against the noisy
# ones of the main experiments (25% random actions), for ILPO and BCO on the three classic-control
# environments. Without noise the demonstrations show fewer (state, next state) pairs per action.
# Each case's settings are classic_control.yaml's (Acrobot and MountainCar train 3 step-1
# restarts; CartPole's remap uses importance weights).
# Run:  scripts/reproduce_appendix_noise.sh [--quick]
name: deterministic_demos
demos:
  generate: {expert: scripted, steps: 50000, seed: 0}
schedule: {interactions: 1000, eval_every: 50, eval_episodes: 10}
sweep:
  seeds: 50
  grid:
    method: [ilpo, bco]
    demos.generate.noise: [0.0, 0.25]
  cases:
    - {env.name: CartPole-v1, ilpo.epochs: 5, ilpo.normalize: false, ilpo.remap_importance_weights: true}
    - {env.name: Acrobot-v1, ilpo.epochs: 60, ilpo.normalize: true, ilpo.step1_restarts: 3}
    - {env.name: MountainCar-v0, ilpo.epochs: 30, ilpo.normalize: true, ilpo.step1_restarts: 3}
