study: haptic-exploration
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
strategies: [stc, prm_u1, prm_u2, prm_u3]
models: [og, gp]
budget: 200
roadmap:
  samples: 100
  connect_radius_cells: 10
  neighbours: 6
  alpha: 0.5
  delta: 0.9
haptic:
  profile_readings: 2000
  false_alarm: 0.001
  p_contact_occupied: 0.9
  noise:
    baseline: 20
    bias_std: 2
    noise_std: 1.5
    correlation: 0.3
    edge_pressure: 30
    edge_width: 1
gp:
  kernels: [SE, SEARD]
  likelihood: probit
  free_samples: 400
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
  every: 10
  report_steps: [50, 100, 150, 200]
  example_scene: 0
  frames: 10
