# expect: unknown parameter 'gravity_strength'
env:
  name: CartPole-v1
  params: {gravity_strength: 3}
