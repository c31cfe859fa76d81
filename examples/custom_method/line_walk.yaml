# The lookahead method (this example's) on LineWalk-v0 (this example's), from 2000 demonstrated
# transitions of the scripted expert with 25% random actions. Run with my_ilpo (README.md).
# 20 neighbours average the random actions away; with 1, the method copies them and can walk
# back and forth between two states until the time limit (mean return about -44 instead of -15).
name: line_walk_lookahead
method: lookahead
seeds: 2
env:
  name: LineWalk-v0
  params: {step_size: 0.1}
demos:
  generate: {expert: scripted, steps: 2000, noise: 0.25, seed: 0}
schedule: {interactions: 100, eval_every: 50, eval_episodes: 10}
lookahead:
  neighbours: 20
  distance: euclidean
