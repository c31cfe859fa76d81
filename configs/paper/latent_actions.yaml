# Figure 4 of the paper: ILPO with |Z| in {1, 2, 3, 4} latent actions on CartPole-v1 (|A| = 2)
# and Acrobot-v1 (|A| = 3). |Z| = 1 cannot tell actions apart; too many latents can still work
# because step 2 learns which real action each one stands for.
# Each case's settings are classic_control.yaml's (Acrobot trains 3 step-1 restarts; CartPole's
# remap uses importance weights).
# Run:  scripts/reproduce_figure4.sh [--quick]
name: latent_actions
method: ilpo
demos:
  generate: {expert: scripted, steps: 50000, noise: 0.25, seed: 0}
schedule: {interactions: 1000, eval_every: 50, eval_episodes: 10}
sweep:
  seeds: 50
  grid:
    ilpo.latent_actions: [1, 2, 3, 4]
  cases:
    - {env.name: CartPole-v1, ilpo.epochs: 5, ilpo.normalize: false, ilpo.remap_importance_weights: true}
    - {env.name: Acrobot-v1, ilpo.epochs: 60, ilpo.normalize: true, ilpo.step1_restarts: 3}
