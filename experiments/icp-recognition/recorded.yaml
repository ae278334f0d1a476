# The recorded YCB-Video frames (needs the data root): every labelled object of the two frames
# (7 real RGB-D views with ground-truth poses) completed by symmetry on the frame's table plane
# and registered by each of YCB-Video's 21 models (2621-point samples) from the true pose and
# +-45 degrees, and the true model from the 12-angle sweep.
# The symmetry search keeps to planes through the seen footprint: YCB-Video's close camera
# (f = 1067 px) lets an unrestricted plane mirror the seen half out of the image (README).
study: icp-recognition
seed: 2011
source: recorded
symmetry:
  within_footprint: true
sweep:
  run: true
  shift_m: [0, 0.02]
