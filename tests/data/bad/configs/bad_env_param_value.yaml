# expect: max_episode_steps
env:
  name: CartPole-v1
  params: {max_episode_steps: -5}
