# Height maps over exploration time: 10 of the prediction study's scenes at 100 x 100 cells from
# the dense stereo clouds, with and without recognition, 300 haptic measurements chosen by the
# roadmap with U3 (study 2's planner), every method re-predicting the whole map every 50
# measurements (7 predictions per trial). Every predictor but the compact GP, as paper.yaml: it
# alone would triple the run (about 7 s per prediction at 100 x 100). 10 scenes, not the
# prediction study's 50: a trial takes about 2 minutes on one core (7 rounds of 8 predictors),
# so the 50 would take well over an hour on 2 cores.
study: height-maps
seed: 2011
mode: exploration
scenes: 10
grid:
  resolutions: [100]
gp:
  methods: [sod_confidence, sod_uniform, sr, fitc, fitc_grid, nearest, natural, trivial]
exploration:
  budget: 300
  every: 50
