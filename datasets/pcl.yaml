# Dataset manifest. The data itself is never copied into this repository: it is read from the data
# root (default ../shared/data beside the checkout; see datasets/README.md). Check a copy with
#   scripts/verify-data --data-root DIR datasets/pcl.yaml
name: pcl
title: Point Cloud Library test clouds
description: >
  Six real point clouds shipped with the Point Cloud Library's test suite.
  table_scene_mug_stereo_textured.pcd: a textured-light stereo capture of a mug on a table.
  milk_cartoon_all_small_clorox.pcd: a Kinect table-top scene; milk.pcd and milk_color.pcd are the
  milk carton cut out of that scene, so their ground-truth pose in the scene is the identity.
  bun0.pcd and bun4.pcd: two partial laser scans of the Stanford bunny (PCL's ICP test pair).
published:
  upstream: Point Cloud Library (PCL), test data of its source repository; the bunny scans come from the Stanford 3D Scanning Repository
  repository: PointCloudLibrary/pcl
  path: test/ (the six .pcd files) and LICENSE.txt (repository root)
  commit: 1fdb03883eab28f642e938d9bf4d317903212cb4
licence:
  name: BSD-3-Clause (PCL's licence)
  file: pcl/LICENSE.txt
layout:
  folder: pcl/
  entries:
    - path: pcl/table_scene_mug_stereo_textured.pcd
      format: PCD v0.7, DATA binary_compressed, organised 640 x 480 (307200 points)
      fields: {x: "float32 [m], sensor frame", y: "float32 [m]", z: "float32 [m]", rgba: "uint32 packed colour"}
      viewpoint: VIEWPOINT 0 0 0 0 1 0 0 (origin at 0 0 0; the orientation is not applied by tabletop's reader)
    - path: pcl/milk_cartoon_all_small_clorox.pcd
      format: PCD v0.7, DATA binary_compressed, organised 640 x 480 (307200 points)
      fields: {x: "float32 [m], sensor frame", y: "float32 [m]", z: "float32 [m]", rgba: "uint32 packed colour"}
      viewpoint: VIEWPOINT 0 0 0 1 0 0 0
    - path: pcl/milk.pcd
      format: PCD v0.7, DATA binary_compressed, unorganised (13704 points)
      fields: {x: "float32 [m], frame of milk_cartoon_all_small_clorox.pcd", y: "float32 [m]", z: "float32 [m]"}
    - path: pcl/milk_color.pcd
      format: PCD v0.7, DATA binary_compressed, unorganised (13704 points)
      fields: {x: "float32 [m], frame of milk_cartoon_all_small_clorox.pcd", y: "float32 [m]", z: "float32 [m]", rgba: "uint32 packed colour"}
    - path: pcl/bun0.pcd
      format: PCD v0.7, DATA ascii, unorganised (397 points)
      fields: {x: "float32 [m]", y: "float32 [m]", z: "float32 [m]", normal_x: float32, normal_y: float32, normal_z: float32, curvature: float32}
    - path: pcl/bun4.pcd
      format: PCD v.5 (no VIEWPOINT line), DATA ascii, unorganised (361 points)
      fields: {x: "float32 [m]", y: "float32 [m]", z: "float32 [m]"}
    - path: pcl/LICENSE.txt
      format: text; PCL's BSD licence
used_by:
  studies: []
  tests:
    - tests/io/pcd_test.cpp (reads table_scene_mug_stereo_textured.pcd: a cloud without a label field)
  planned: height map from the stereo scene; ICP and recognition smoke tests (milk in the Kinect scene, the bunny pair)
files:
  - {path: pcl/LICENSE.txt, sha256: 303429f6701ee55a5f53106ea337e9ce4653f1dcda66d190054643bf94e947ae}
  - {path: pcl/bun0.pcd, sha256: d714de14c068adad5577db8129dbfd9455b0bda78ad4c03d68d988e693a2c04d}
  - {path: pcl/bun4.pcd, sha256: 11c29f96e049e88f650cf215eb38a84ef9f9478a8c470f2605c72dde751da81c}
  - {path: pcl/milk.pcd, sha256: a9eb086e321f7dcf03c43da8148b3d25e09119d83aaaeafa9cb23d835e64b766}
  - {path: pcl/milk_cartoon_all_small_clorox.pcd, sha256: 16ad30dde1d667c55b091c7548f779bdadf02636285d36770d16e64e41639cf8}
  - {path: pcl/milk_color.pcd, sha256: 78023d6dd8d61265d66438d6324e697db41f19b5d3f5d20245e9ce4f4428e903}
  - {path: pcl/table_scene_mug_stereo_textured.pcd, sha256: 18bfaf82308e3c1a662486138d8309c957c2b73e61f58f71371e478eb8711464}
