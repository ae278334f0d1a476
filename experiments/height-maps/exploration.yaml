# Height maps over exploration time at the protocol's scale: 100 x 100 cells from the dense stereo
# clouds, with and without recognition, 300 haptic measurements chosen by the roadmap with U3
# (study 2's planner), every method re-predicting the whole map every 50 measurements. 20 scenes
# (of the prediction study's 50): each trial predicts the map 7 times with every method.
study: height-maps
seed: 2011
mode: exploration
scenes: 20
grid:
  resolutions: [100]
exploration:
  budget: 300
  every: 50
