# The thesis's protocol (ch. 4.1): 100 scenes, all seven covariance functions, four free-sample
# counts. Every key not listed takes its default; `tabletop describe occupancy-kernels` lists them.
study: occupancy-kernels
seed: 2011
source: synthetic
scenes: 100
gp:
  kernels: [SE, SEARD, Mat1, Mat3, Mat5, RQ, NN]
  free_samples: [200, 400, 600, 800]
  max_occupied_samples: 200
  likelihood: probit
