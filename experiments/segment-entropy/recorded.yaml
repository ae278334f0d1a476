# Study 4 on recorded scenes: the 45 mOSD clouds (learn split; label 10 k + j = object k) and
# the YCB-Video frames (label images back-projected with the depth), every second pixel, beside
# 30 synthetic scenes. Recorded objects touch when their points come within the clustering
# tolerance (2 cm); mOSD has too few such pairs (13) for the protocol's 25 + 25 training
# segments, so the recorded segments are scored by the classifier trained on the synthetic ones
# (5 draws of 25 + 25), as are every source's bottom-up clusters. The dialog's ranking classifier
# is trained on synthetic scenes too (repair.training_scenes).
study: segment-entropy
seed: 2011
sources: [synthetic, mosd, ycb_video]
scenes: 30
alone_orientations: 8
recorded:
  dir: mosd/learn
  ycb_video_dir: ycb_video
  stride: 2
segmentation:
  touch_distance_m: 0.02
detection:
  train_per_class: 25
  splits: 5
repair:
  training_scenes: 12
