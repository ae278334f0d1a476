# The thesis's protocol (ch. 4.2): 50 scenes of a 1 x 1 m table with 10 boxes and cylinders,
# 250 x 250 and 500 x 500 cells, every predictor.
study: height-maps
seed: 2011
scenes: 50
grid:
  resolutions: [250, 500]
