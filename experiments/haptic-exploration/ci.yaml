# Small and fast: 2 scenes of 30 x 30 cells, every strategy, the grid and the GP map with SE, 60
# steps; compared in CI against tests/reference/haptic-exploration/ci/.
study: haptic-exploration
seed: 7
scenes: 2
scene:
  cols: 30
  rows: 30
  objects: 4
models: [og, gp]
gp:
  kernels: [SE]
  free_samples: 100
  max_occupied_samples: 50
  max_iterations: 30
budget: 60
roadmap:
  samples: 40
haptic:
  profile_readings: 400
eval:
  every: 10
  report_steps: [30, 60]
  frames: 4
