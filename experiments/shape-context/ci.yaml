# Small and fast: every training set and model on 4 training and 3 test images per class, a
# small SVM grid.
study: shape-context
seed: 7
images:
  train_per_class: 4
  test_per_class: 3
svm:
  log2_c: [-1, 3]
  log2_gamma: [-9, -5]
  folds: 3
repeat:
  images_per_class: 2
