# The template study in CI (a few seconds): 4 profiles of 60 cells, two camera heights, every
# method; compared against tests/reference/example/ci/.
study: example
seed: 7
scenes: 4
profile:
  cells: 60
camera_heights_m: [0.3, 0.6]
