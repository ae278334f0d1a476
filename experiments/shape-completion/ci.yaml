# Small and fast (well under a minute on 2 cores): three procedural objects in two orientations,
# Poisson at depth 5 only.
study: shape-completion
seed: 7
objects: [box_tea, can, mug]
orientations_deg: [0, 90]
mesh:
  poisson_depths: [5]
eval:
  samples: 5000
