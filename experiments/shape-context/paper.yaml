# The protocol at the largest scale that fits the 20-minute budget on 2 cores: every training
# set and model, 120 training and 60 test images per class (the thesis's ~12,000 rendered images
# of Saxena's set are not available and would not fit the budget), 10 positive patches per
# training image, a 4 x 4 grid of C and gamma with 3-fold cross-validation, repeatability and
# robustness on 10 images of each of the 8 classes.
study: shape-context
seed: 2011
images:
  train_per_class: 120
  test_per_class: 60
patches:
  max_positives_per_image: 10
svm:
  log2_c: [-1, 1, 3, 5]
  log2_gamma: [-9, -7, -5, -3]
  folds: 3
