# A few minutes on 2 cores: 5 scenes at 100 x 100 cells, every method.
study: height-maps
seed: 2011
scenes: 5
grid:
  resolutions: [100]
gp:
  free_samples: 400
  occupied_samples: 300
