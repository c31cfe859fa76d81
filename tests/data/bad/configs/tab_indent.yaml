# expect: YAML syntax error
env:
	name: CartPole-v1
