# A few minutes on 2 cores: every kernel at one sample count on 10 scenes.
study: occupancy-kernels
seed: 2011
source: synthetic
scenes: 10
gp:
  kernels: [SE, SEARD, Mat1, Mat3, Mat5, RQ, NN]
  free_samples: [200, 400]
eval:
  example_free_samples: 400
