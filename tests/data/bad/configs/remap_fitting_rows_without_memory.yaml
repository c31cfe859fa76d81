# expect: remap_fitting_rows needs outcome_memory
method: ilpo
ilpo:
  remap_fitting_rows: true
