# Study 4 at the protocol's scale: 60 synthetic scenes of 2-4 objects in the hard placements
# (next to, in front of, on top of), every object also alone in 8 orientations, 25 + 25 training
# segments and 5 random splits, every repair (the dialog with a scripted person who never errs;
# see the README for the error-rate runs).
study: segment-entropy
seed: 2011
scenes: 60
alone_orientations: 8
detection:
  train_per_class: 25
  splits: 5
repair:
  training_scenes: 12
