study: icp-recognition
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
model:
  points: 2000
symmetry:
  search: shift_orientation
  orientations: 9
  max_orientation_deg: 20
  shifts: 33
  max_shift_m: 0.08
  within_footprint: false
  plaus_max: 0.9
  delta_max_m: 0.02
completion:
  outlier_k: 16
  outlier_std: 2
  normal_k: 16
targets: [original, completed, weighted]
icp:
  data_points: 1000
  max_iterations: 100
  relative_tolerance: 1e-06
init:
  yaw_deg: [0, 45, -45]
recognition: true
sweep:
  run: true
  yaw_deg: [-180, -150, -120, -90, -60, -30, 30, 60, 90, 120, 150, 180]
  shift_m: [0, 0.02, 0.05]
output:
  write_clouds: false
eval:
  success_adds: 0.1
