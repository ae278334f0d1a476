# The quick-scale models (20 synthetic training images per class) tested on the Jacquard sample
# (rendered ShapeNet objects of other kinds; needs the data root): does a model of where these
# 8 classes are grasped transfer? Positives: patches holding a grasp point (a rectangle's centre;
# jacquard.label: rectangles for patches inside the rectangles).
study: shape-context
seed: 2011
images:
  test: jacquard
