# expect: ilpo.outcome_memory: needs validation
method: ilpo
demos:
  validation_fraction: 0
ilpo:
  outcome_memory: true
