# expect: ilpo.remap_fitting_rows: needs ilpo.outcome_memory
method: ilpo
ilpo:
  remap_fitting_rows: true
