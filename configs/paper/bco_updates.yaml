# BCO with the paper's code's update counts (10,000 inverse-model and 10,000 policy updates per
# iteration) against this project's default (500 each; see configs/paper/classic_control.yaml),
# on the two environments where BCO needs the interactions. The README compares the two.
# Run:  build/ilpo sweep configs/paper/bco_updates.yaml --set seeds=3 --out runs/paper/bco_updates
name: bco_updates
method: bco
bco: {inverse_updates: 10000, policy_updates: 10000}
demos:
  generate: {expert: scripted, steps: 50000, noise: 0.25, seed: 0}
schedule: {interactions: 1000, eval_every: 50, eval_episodes: 10}
sweep:
  seeds: 3
  cases:
    - {env.name: Acrobot-v1}
    - {env.name: MountainCar-v0}
