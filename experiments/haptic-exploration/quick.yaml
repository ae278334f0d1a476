# A few minutes on 2 cores: study 1's first 6 scenes (70 x 70 cells), every strategy, the grid
# and the GP map with SE and SEARD, 200 measurement steps.
study: haptic-exploration
seed: 2011
scenes: 6
budget: 200
eval:
  every: 10
  report_steps: [50, 100, 200]
