# expect: unknown key 'ilpo.epoch'
ilpo:
  epochs: 2
  epoch: 3
