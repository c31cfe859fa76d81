# expect: demos.generate.steps
demos:
  generate: {steps: -100}
