# expect: ilpo.lr
ilpo:
  lr: .nan
