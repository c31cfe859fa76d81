# The spread over step-1 models of the authors' protocol (classic_control_original.yaml, whose
# header says why each key is here): there one model per environment, trained with the sweep's
# first seed, serves all 50 step-2 seeds, so one lucky or unlucky model moves every curve. This
# sweep is ILPO alone, one model per environment and ten step-2 seeds; run it once per model K
# with the seeds K..K+9 (the first trains the model):
#   build/ilpo sweep configs/paper/classic_control_original_models.yaml \
#     --set seeds=[K,...,K+9] --out runs/paper/classic_control_original_models/model_K
# Model 0 with seeds 0-9 is classic_control_original.yaml's own model and runs.
name: classic_control_original_models
method: ilpo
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
  seeds: 10
  cases:
    - {env.name: CartPole-v1}
    - {env.name: Acrobot-v1}
    - {env.name: MountainCar-v0}
