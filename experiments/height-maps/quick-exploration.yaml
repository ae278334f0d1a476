# Height maps over exploration time, under a minute on 2 cores: 3 scenes at 100 x 100 cells
# (every 4th pixel, as quick.yaml), 150 haptic measurements chosen by the roadmap with U3, every
# method but the compact GP (as exploration.yaml) re-predicting the map every 50.
study: height-maps
seed: 2011
mode: exploration
scenes: 3
grid:
  resolutions: [100]
camera:
  cloud_stride: 4  # every 4th pixel, for speed (the default, 1, is the protocol's dense stereo)
gp:
  methods: [sod_confidence, sod_uniform, sr, fitc, fitc_grid, nearest, natural, trivial]
  free_samples: 400
  occupied_samples: 300
exploration:
  budget: 150
  every: 50
