# Jacquard to Jacquard: leave one object out over the objects of the sample under the data root
# (6 objects, 28 views): each trial trains the four models on the other objects' views and
# tests on the held-out object's. Positives: patches holding a grasp point (a rectangle's
# centre). Can grasp points be learned from Jacquard's own labels with these descriptors?
study: shape-context
seed: 2011
images:
  test: jacquard
jacquard:
  protocol: leave_one_object_out
