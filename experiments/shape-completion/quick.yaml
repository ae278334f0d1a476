# A few minutes on 2 cores: three procedural objects and one YCB scan (needs the data root) in
# four orientations.
study: shape-completion
seed: 2011
objects: [box_tea, bottle, mug, YcbMustardBottle]
orientations_deg: [0, 45, 90, 135]
eval:
  samples: 10000
