# Recorded data: height maps of the first 3 mOSD Kinect scenes under the data root (boxes),
# scored on the observed cells in three virtual cameras' shadows (recorded.shadow.*) and on
# random held-out observed cells (3-fold). Spread over mOSD's categories:
#   --set recorded.max_scenes=0 --set recorded.every=5
# For PCL's stereo mug scene:
#   --set recorded.dir=pcl --set recorded.file=table_scene_mug_stereo_textured.pcd
study: height-maps
seed: 2011
source: recorded
recorded:
  dir: mosd/learn
  max_scenes: 3
  cell_size_m: 0.005
  folds: 3
votes:
  # One recorded view gives a voxel at most one hit, log-odds 0.847 under OctoMap's hit
  # probability 0.7: the protocol's l_occ = 0.85 (meant for three views) could never vote
  # occupied. 0.8 lets one hit count; l_free stays at the protocol's -0.4.
  l_occ: 0.8
