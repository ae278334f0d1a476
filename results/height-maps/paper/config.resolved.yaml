study: height-maps
seed: 2011
source: synthetic
mode: prediction
scenes: 50
scene:
  table_size_m: 1
  objects: 10
  p_cylinder: 0.5
grid:
  resolutions: [250, 500]
camera:
  observations: 3
  baseline_m: 0.09
  disparity_noise_px: 0.3
  cloud_stride: 1
votes:
  l_free: -0.4
  l_occ: 0.85
  max_height_m: 0.4
  backend: dense
fusion:
  sigma1_m: 0.01
  recognition: [without, with]
  sigma2_m: 0.01
  footprint_sigma_m: 0.005
  occupied_height_m: 0.01
gp:
  methods: [sod_confidence, sod_uniform, sr, fitc, fitc_grid, nearest, natural, trivial]
  free_samples: 600
  occupied_samples: 400
  init:
    length_scale_m: 0.05
    signal_std_m: 0.1
    noise_std_m: 0.01
  max_iterations: 50
  compact_support_factor: 3
  grid_spacing: 1
  grid_max_per_axis: 50
  compact_variance: true
eval:
  example_scene: 0
