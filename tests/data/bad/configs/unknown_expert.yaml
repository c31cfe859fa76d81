# expect: unknown expert 'oracle'
demos:
  generate: {expert: oracle}
