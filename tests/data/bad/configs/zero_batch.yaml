# expect: ilpo.batch_size
ilpo:
  batch_size: 0
