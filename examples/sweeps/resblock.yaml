# The ResBlock family at max performance: 4 gammas x by-pass x 4 or 8 cores = 16 points.
# gap8sim sweep examples/sweeps/resblock.yaml -o sweeps/resblock
network: resblock
opp: max-performance
axes:
  gamma: [0.125, 0.25, 0.5, 1.0]
  bypass: [true, false]
  cores: [4, 8]
