# A few minutes on 2 cores: 5 scenes at 100 x 100 cells, every method.
study: height-maps
seed: 2011
scenes: 5
grid:
  resolutions: [100]
camera:
  cloud_stride: 4  # every 4th pixel, for speed (the default, 1, is the protocol's dense stereo)
gp:
  free_samples: 400
  occupied_samples: 300
