# Study 4 at a small scale (about a minute): 12 synthetic scenes at 320 x 240, every object also
# alone in 4 orientations, 10 + 10 training segments in 3 splits (12 scenes give about 23 touching
# pairs: too few for the protocol's 25 + 25), every repair.
study: segment-entropy
seed: 2011
scenes: 12
alone_orientations: 4
detection:
  train_per_class: 10
  splits: 3
repair:
  training_scenes: 8
