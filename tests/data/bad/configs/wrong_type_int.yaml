# expect: expected an integer
ilpo:
  epochs: five
