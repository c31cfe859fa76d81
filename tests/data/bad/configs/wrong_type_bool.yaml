# expect: ilpo.normalize
ilpo:
  normalize: maybe
