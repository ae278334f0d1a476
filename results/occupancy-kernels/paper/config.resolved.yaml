study: occupancy-kernels
seed: 2011
source: synthetic
scenes: 100
scene:
  cols: 70
  rows: 70
  objects: 10
  min_size_cells: 2
  max_size_cells: 8
  max_aspect: 3
camera:
  observations: 3
  offset_cells: 10
  max_heading_deg: 30
  fov_deg: 45
  beam_spacing_deg: 0.5
  range_noise_cells: 1
  max_range_cells: 120
  p_hit: 0.9
  p_free: 0.35
  angular_sigma_deg: 0.25
gp:
  kernels: [SE, SEARD, Mat1, Mat3, Mat5, RQ, NN]
  likelihood: probit
  free_samples: [200, 400, 600, 800]
  max_occupied_samples: 200
  sampling: confidence
  optimise: true
  max_iterations: 50
  init:
    length_scale_cells: 3
    signal_std: 1
    rq_alpha: 1
    nn_sigma0: 1
    nn_sigma_per_cell: 0.05
eval:
  roc_points: 101
  example_scene: 0
  example_kernel: SEARD
  example_free_samples: 400
