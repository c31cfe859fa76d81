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
    # Per-environment step-1 settings, as in configs/<env>_ilpo.yaml (see FINDINGS in README).
    - {env.name: CartPole-v1, ilpo.epochs: 5}
    - {env.name: Acrobot-v1, ilpo.epochs: 60, ilpo.normalize: true}
    - {env.name: MountainCar-v0, ilpo.epochs: 30, ilpo.normalize: true}
