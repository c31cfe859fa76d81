# expect: unknown environment 'CartPole-v9'
env:
  name: CartPole-v9
