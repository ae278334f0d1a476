# A few minutes on 2 cores: six procedural objects (standing and lying variants of a box, a can
# and a bottle among them) in four orientations, the thesis's three initial poses, and an
# eight-angle sweep of the true model at two shifts; no recorded data needed (paper.yaml adds the
# YCB scans).
study: icp-recognition
seed: 2011
objects: [box_cereal, box_cereal_lying, box_tea, can, can_lying, mug]
orientations_deg: [0, 45, 90, 135]
sweep:
  run: true
  yaw_deg: [-180, -135, -90, -45, 45, 90, 135, 180]
  shift_m: [0, 0.03]
