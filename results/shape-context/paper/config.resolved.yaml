study: shape-context
seed: 2011
training_sets: [pencils, mugs_cups, pencils_erasers_martini, pencils_mugs]
models: [SCOrigSVM, SCSVM, OrigSVM, OrigLog]
images:
  train_per_class: 120
  test: synthetic
  test_per_class: 60
patches:
  positive_fraction: 0.3
  object_fraction: 0.1
  negatives_per_positive: 1
  max_positives_per_image: 10
  size_px: 10
  window_radii: [0, 1, 2]
shape_context:
  samples: 300
  angle_bins: 12
  radius_bins: 5
svm:
  log2_c: [-1, 1, 3, 5]
  log2_gamma: [-9, -7, -5, -3]
  folds: 3
logistic:
  c: 1
repeat:
  images_per_class: 10
  points: 10
robust:
  levels: [dilated, ragged, box]
  dilate_px: 8
eval:
  map_images_per_class: 1
