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
    # Per-environment step-1 settings, as in configs/<env>_ilpo.yaml. ilpo.step1_restarts: 3
    # trains three step-1 models per seed and keeps the one with the lowest validation
    # L_min + L_exp: one seed in five collapsed its latent policy with a single model
    # (docs/seed_failures.md). The same runs as configs/paper/step1_restarts.yaml's restarts 3.
    - {env.name: CartPole-v1, ilpo.epochs: 5, ilpo.normalize: false, ilpo.step1_restarts: 3}
    - {env.name: Acrobot-v1, ilpo.epochs: 60, ilpo.normalize: true, ilpo.step1_restarts: 3}
    - {env.name: MountainCar-v0, ilpo.epochs: 30, ilpo.normalize: true, ilpo.step1_restarts: 3}
