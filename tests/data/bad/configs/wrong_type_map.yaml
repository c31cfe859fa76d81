# expect: key 'env'
env: CartPole-v1
