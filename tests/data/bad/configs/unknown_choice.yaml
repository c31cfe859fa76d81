# expect: ilpo.label_distance
ilpo:
  label_distance: manhattan
