# Figure 3 under the authors' own protocol (ashedwards/ILPO: vector_ilpo.py, vector_policy.py,
# run_vector_*.sh), as closely as this project's keys reach it, on the same demonstrations as
# classic_control.yaml. What differs from classic_control.yaml, and why each key is here:
#   ilpo.share_step1          one step-1 model per environment (trained with the sweep's first
#                             seed) shared by every step-2 seed: their curves spread by step 2 only
#   ilpo.epochs 100           run_vector_ilpo_*.sh's --max_epochs (the paper says 1000)
#   ilpo.normalize false      their states and deltas go in raw
#   ilpo.init authors         TF-Slim's Glorot-uniform weights, zero biases
#   ilpo.state_action_layer   their G has a linear FC after concatenating z's embedding and E_p(s)
#   schedule.reset_at_eval    their evaluation plays in the training env and resets it after, so
#                             step 2's training episodes last at most 50 interactions
#   schedule.eval_episodes 1  one greedy episode per evaluation (the paper says 10)
# Kept as in classic_control.yaml because the authors' code agrees: |Z| = |A|, batch 32, Adam
# 2e-4 / beta1 0.5, remap batch 32 and lr 2e-3, epsilon 0.2, an evaluation every 50
# interactions, 1000 interactions. Their code has no MountainCar script: it gets the same keys.
# The demonstrations are this project's scripted experts with 25% random actions (theirs were
# trained agents' trajectories).
# Run:  scripts/reproduce_figure.sh classic_control_original     (also --quick)
name: classic_control_original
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
    method: [ilpo, bco, bc, random, expert]
  cases:
    - {env.name: CartPole-v1}
    - {env.name: Acrobot-v1}
    - {env.name: MountainCar-v0}
