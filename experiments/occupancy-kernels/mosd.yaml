# Recorded data: the 45 mOSD table-top scenes (Kinect, learn split) under the data root.
# There is no ground truth behind real occluders, so it is scored on the observed cells in the
# shadows of three virtual cameras on the far side of the table (recorded.shadow.*, the
# headline), and on random held-out observed cells (5-fold: interpolation).
study: occupancy-kernels
seed: 2011
source: recorded
recorded:
  dir: mosd/learn
  cell_size_m: 0.01
  folds: 5
gp:
  kernels: [SE, SEARD, Mat1, Mat3, Mat5, RQ, NN]
  free_samples: [400]
