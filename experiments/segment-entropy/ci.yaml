# Study 4 in CI (seconds): 8 small synthetic scenes at 160 x 120, objects alone in 2
# orientations, 2 splits of 4 + 4 training segments, a small SVM grid, every repair (3 GrabCut
# rounds); compared
# against tests/reference/segment-entropy/ci/.
study: segment-entropy
seed: 4
scenes: 8
alone_orientations: 2
camera:
  width: 160
  height: 120
detection:
  train_per_class: 4
  splits: 2
  svm:
    log2_c: [1, 5]
    log2_gamma: [-3, 1]
    folds: 3
repair:
  training_scenes: 3
  resegment:
    max_iterations: 3
