# expect: YAML syntax error
method: ilpo
env: {name: CartPole-v1
seeds: 1
