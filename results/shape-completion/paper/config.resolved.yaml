study: shape-completion
seed: 2011
source: synthetic
objects: [box_cereal, box_cereal_lying, box_tea, can, can_lying, bottle, bottle_lying, cup, mug, YcbBanana, YcbCrackerBox, YcbFoamBrick, YcbGelatinBox, YcbMasterChefCan, YcbMustardBottle, YcbPottedMeatCan, YcbPowerDrill, YcbScissors, YcbTomatoSoupCan]
orientations_deg: [0, 45, 90, 135, 180, 225, 270, 315]
view:
  distance_m: 0.8
  elevation_deg: 35
  baseline_m: 0.09
  disparity_noise_px: 0.3
  outlier_fraction: 0.01
  outlier_disparity_px: 8
  cloud_stride: 1
eval:
  samples: 20000
  example_orientation_deg: 0
  example_object: ""
symmetry:
  searches: [shift, shift_orientation]
  orientations: 9
  max_orientation_deg: 20
  shifts: 33
  max_shift_m: 0.08
  within_footprint: false
  plaus_max: 0.9
  delta_max_m: 0.02
mesh:
  outlier_k: 16
  outlier_std: 2
  normal_k: 16
  poisson_depths: [5, 7]
  plausibility: [without, with]
  poisson_samples_per_node: 1
delaunay:
  samples: 500
  back: contour_cap
  edge_factor: 3
output:
  write_meshes: false
