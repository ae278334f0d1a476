# Study 4 on recorded scenes: the 45 mOSD clouds (learn split; label 10 k + j = object k) and
# the YCB-Video frames (label images back-projected with the depth), every second pixel; the
# detector's training segments for the dialog come from synthetic scenes (repair.training_scenes).
study: segment-entropy
seed: 2011
sources: [mosd, ycb_video]
recorded:
  dir: mosd/learn
  ycb_video_dir: ycb_video
  stride: 2
detection:
  train_per_class: 25
  splits: 5
repair:
  training_scenes: 12
