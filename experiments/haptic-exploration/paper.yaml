# The protocol's scale: study 1's 100 scenes (70 x 70 cells), every strategy, the grid and the GP
# map with SE and SEARD, 200 measurement steps. The protocol fixes no step count; 200 keeps the
# run under 45 minutes on 2 cores (a GP trial costs about 5 s at this length: the whole-map
# prediction at every replan and every score dominates) and 250 did not.
study: haptic-exploration
seed: 2011
scenes: 100
budget: 200
eval:
  every: 10
  report_steps: [50, 100, 150, 200]
