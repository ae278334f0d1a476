# The protocol's scale: study 1's 100 scenes (70 x 70 cells), every strategy, the grid and the GP
# map with SE and SEARD, 250 measurement steps (the most that keeps the run under 45 minutes on
# 2 cores: the GP trials cost about 10 s each at this length).
study: haptic-exploration
seed: 2011
scenes: 100
budget: 250
eval:
  every: 10
  report_steps: [50, 100, 150, 250]
