# Under a minute on 2 cores; CI regenerates it and compares against tests/reference/.
study: occupancy-kernels
seed: 7
source: synthetic
scenes: 4
scene:
  cols: 40
  rows: 40
  objects: 6
gp:
  kernels: [SE, SEARD, Mat3, NN]
  free_samples: [100, 200]
  max_occupied_samples: 100
  max_iterations: 30
eval:
  example_kernel: SEARD
  example_free_samples: 200
  roc_points: 21
