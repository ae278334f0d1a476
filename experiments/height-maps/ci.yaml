# Small and fast: 2 scenes at 60 x 60 cells, every method.
study: height-maps
seed: 7
scenes: 2
scene:
  objects: 6
grid:
  resolutions: [60]
camera:
  cloud_stride: 8
gp:
  free_samples: 150
  occupied_samples: 100
  max_iterations: 30
