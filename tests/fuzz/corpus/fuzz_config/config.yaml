study: x
seed: 7
flag: true
gp:
  noise: 0.5
  free_samples: [100, 300]
  kernels: [SE, NN]
sweep:
  shift_m: [0, 0.05]
source: recorded
recorded:
  dir: clouds
  max_scenes: 3
