# Recorded table tops: the 45 mOSD Kinect scenes (learn split) under the data root, projected to
# grids of 2 cm cells (the finger's width), explored by the simulated finger: the truth is the
# labelled objects' footprints, the contacts and tactile readings are simulated (the report
# says so). Every strategy on the grid and the GP map (SE, SEARD), 200 steps as paper.yaml.
study: haptic-exploration
seed: 2011
source: recorded
recorded:
  dir: mosd/learn
  cell_size_m: 0.02
budget: 200
eval:
  every: 10
  report_steps: [50, 100, 150, 200]
