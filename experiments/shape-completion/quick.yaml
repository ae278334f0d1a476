# A few minutes on 2 cores: four procedural objects (a box, a lying can, a bottle, a mug) in four
# orientations; no recorded data needed (paper.yaml adds the YCB scans).
study: shape-completion
seed: 2011
objects: [box_tea, can_lying, bottle, mug]
orientations_deg: [0, 45, 90, 135]
eval:
  samples: 10000
