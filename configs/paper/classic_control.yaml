# Figure 3 of the paper: ILPO, BCO, BC, random and the expert on CartPole-v1, Acrobot-v1 and
# MountainCar-v0, 50 seeds each, on one x-axis (environment interactions).
# Run:  scripts/reproduce_figure3.sh           (the paper's 50 seeds)
#       scripts/reproduce_figure3.sh --quick   (5 seeds: build/ilpo sweep ... --set seeds=5)
name: classic_control
demos:
  generate: {expert: scripted, steps: 50000, noise: 0.25, seed: 0}
schedule: {interactions: 1000, eval_every: 50, eval_episodes: 10}
sweep:
  seeds: 50
  grid:
    method: [ilpo, bco, bc, random, expert]
  cases:
    # Per-environment settings, as in configs/<env>_ilpo.yaml (docs/seed_failures.md says why):
    # ilpo.step1_restarts: 3 trains three step-1 models per seed and keeps the one with the
    # lowest validation L_min + L_exp (a single model collapsed its latent policy in 11 of 50
    # MountainCar seeds); CartPole's step 1 never failed, but in 3 of 50 seeds step 2's first
    # 50 interactions taught the remap one action only, which ilpo.remap_importance_weights
    # corrects. The ILPO runs are those of configs/paper/step1_restarts.yaml (restarts 3).
    - {env.name: CartPole-v1, ilpo.epochs: 5, ilpo.normalize: false, ilpo.remap_importance_weights: true}
    - {env.name: Acrobot-v1, ilpo.epochs: 60, ilpo.normalize: true, ilpo.step1_restarts: 3}
    - {env.name: MountainCar-v0, ilpo.epochs: 30, ilpo.normalize: true, ilpo.step1_restarts: 3}
