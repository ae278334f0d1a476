study: segment-entropy
seed: 2011
sources: [synthetic]
scenes: 60
alone_orientations: 8
scene:
  min_objects: 2
  max_objects: 4
  placements: [next_to, in_front_of, on_top_of]
  max_gap_m: 0.004
  similar_colours: false
  similar_hue_deg: 20
  texture_deg: 10
  hue_noise_deg: 3
camera:
  width: 320
  height: 240
  disparity_noise_px: 0.3
segmentation:
  plane_inlier_m: 0.02
  min_height_m: 0.02
  max_height_m: 0.6
  cluster_tolerance_m: 0.02
  cluster_min_points: 100
  touch_distance_m: 0.02
purity:
  min_share: 0.05
  min_object_points: 30
  min_coverage: 0.8
features:
  hue_bins: 30
  bb_bins: 10
  grid_cell_m: 0.01
  grid_size_m: 0.4
detection:
  train_per_class: 25
  splits: 5
  min_test_per_class: 5
  svm:
    log2_c: [-1, 1, 3, 5, 7, 9, 11]
    log2_gamma: [-7, -5, -3, -1, 1, 3]
    folds: 5
repair:
  methods: [none, clicks, dialog]
  training_scenes: 12
  click_radius_m: 0.02
  dialog:
    max_questions: 12
    min_part_points: 30
  resegment:
    neighbours: 10
    colour_components: 3
    smoothness: 2
    position_weight: 1
    max_iterations: 6
  oracle:
    wrong_rate: 0
    vague_rate: 0
recorded:
  dir: mosd/learn
  files: []
  every: 1
  max_scenes: 0
  ycb_video_dir: ycb_video
  stride: 2
example_scene: 0
