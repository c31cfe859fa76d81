# expect: reset_on_misfit needs outcome_memory
method: ilpo
ilpo:
  reset_on_misfit: true
