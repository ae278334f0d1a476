# Small and fast (well under a minute on 2 cores): four procedural objects in two orientations,
# the thesis's three initial poses, a four-pose sweep of the true model.
study: icp-recognition
seed: 7
objects: [box_tea, can, can_lying, mug]
orientations_deg: [0, 90]
view:
  cloud_stride: 2
model:
  points: 1000
icp:
  data_points: 500
sweep:
  run: true
  yaw_deg: [-90, 90]
  shift_m: [0, 0.03]
