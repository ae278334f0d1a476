# Synthetic -> Cornell (needs the data root): the four models trained on synthetic images of
# each training set and tested on the Cornell image(s) under the data root (one real photograph
# of a remote control on a white board, 4 grasp rectangles). The dataset has no masks: the object
# is the largest dark region the white backdrop encloses. Positives: patches holding a
# rectangle's centre. With 4 grasp points the AUC is anecdotal; the probability map shows what
# each model finds on a real photograph.
study: shape-context
seed: 2011
images:
  test: cornell
