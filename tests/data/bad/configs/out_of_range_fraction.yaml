# expect: demos.validation_fraction
demos:
  validation_fraction: 1.5
