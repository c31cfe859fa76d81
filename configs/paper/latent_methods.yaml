# Two latent-action methods side by side: ILPO (Edwards et al., ICML 2019) and LAPO (Schmidt and
# Jiang, ICLR 2024), with BCO as the action-inferring baseline, on the demonstrations, budget and
# evaluation of Figure 3 (configs/paper/classic_control.yaml), 10 seeds each. ILPO and BCO use
# Figure 3's per-environment settings; LAPO keeps every default (ilpo methods list).
# Run:  build/ilpo sweep configs/paper/latent_methods.yaml --jobs 2 --out runs/latent_methods
name: latent_methods
demos:
  generate: {expert: scripted, steps: 50000, noise: 0.25, seed: 0}
schedule: {interactions: 1000, eval_every: 50, eval_episodes: 10}
sweep:
  seeds: 10
  grid:
    method: [ilpo, lapo, bco]
  cases:
    - {env.name: CartPole-v1, ilpo.epochs: 5, ilpo.normalize: false, ilpo.remap_importance_weights: true}
    - {env.name: Acrobot-v1, ilpo.epochs: 60, ilpo.normalize: true, ilpo.step1_restarts: 3}
    - {env.name: MountainCar-v0, ilpo.epochs: 30, ilpo.normalize: true, ilpo.step1_restarts: 3}
