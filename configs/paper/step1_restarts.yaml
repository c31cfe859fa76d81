# ILPO with and without step-1 restarts (ilpo.step1_restarts) on the three classic-control tasks,
# the same seeds and demonstrations as configs/paper/classic_control.yaml: each seed trains step 1
# K times from different initial weights and keeps the model with the lowest validation
# L_min + L_exp. Restart 0 is the single run's model, so K = 1 reproduces classic_control's ILPO.
# Run:  build/ilpo sweep configs/paper/step1_restarts.yaml --jobs 2 --out runs/paper/step1_restarts
name: step1_restarts
method: ilpo
demos:
  generate: {expert: scripted, steps: 50000, noise: 0.25, seed: 0}
schedule: {interactions: 1000, eval_every: 50, eval_episodes: 10}
sweep:
  seeds: 50
  grid:
    ilpo.step1_restarts: [1, 3]
  cases:
    - {env.name: CartPole-v1, ilpo.epochs: 5, ilpo.normalize: false}
    - {env.name: Acrobot-v1, ilpo.epochs: 60, ilpo.normalize: true}
    - {env.name: MountainCar-v0, ilpo.epochs: 30, ilpo.normalize: true}
