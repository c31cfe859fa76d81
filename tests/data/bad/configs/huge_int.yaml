# expect: ilpo.epochs
ilpo:
  epochs: 99999999999999999999
