# The real views (needs the data root): every labelled object of the two YCB-Video frames (7
# RGB-D views with annotated poses), on the frame's table plane found by RANSAC, completed by the
# four searches (shift only and shift and orientation, unrestricted and kept to planes through
# the seen footprint), meshed by Delaunay and Poisson, and scored against YCB-Video's model
# points at the annotated pose (deviation in mm, centroid error). About a minute on 2 cores.
study: shape-completion
seed: 2011
source: recorded
symmetry:
  searches: [shift, shift_orientation, shift_footprint, shift_orientation_footprint]
mesh:
  poisson_depths: [5, 7]
