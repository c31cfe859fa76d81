# expect: key 'base': cannot open config file
base: no_such_base.yaml
method: ilpo
