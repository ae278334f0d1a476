# The thesis's protocol (ch. 4.2): 50 scenes of a 1 x 1 m table with 10 boxes and cylinders,
# 250 x 250 and 500 x 500 cells, every predictor but the compact-support GP: its support is three
# learned length scales (about 45 cells at 500 x 500), so its kernel matrix has thousands of
# entries per observed cell and one scene takes longer than all the other methods together (see
# the README; quick.yaml runs it at 100 x 100). Full-resolution clouds (camera.cloud_stride
# defaults to 1, the protocol's dense stereo). About 56 min on 2 cores (the committed run at 5366d48).
study: height-maps
seed: 2011
scenes: 50
grid:
  resolutions: [250, 500]
gp:
  methods: [sod_confidence, sod_uniform, sr, fitc, fitc_grid, nearest, natural, trivial]
