# Dataset manifest. The data itself is never copied into this repository: it is read from the data
# root (default ../shared/data beside the checkout; see datasets/README.md). Check a copy with
#   scripts/verify-data --data-root DIR datasets/ycb_video.yaml
name: ycb_video
title: YCB-Video, two RGB-D frames and the 21 object models
description: >
  Two real RGB-D frames of the YCB-Video dataset with ground-truth 6-DoF object poses, per-pixel
  class labels and 2D boxes, and the 21 YCB-Video object models as 2,621-point surface samples in
  the same object frame as the poses. Frame 000001 shows 009_gelatin_box, 025_mug and
  061_foam_brick; frame 000002 shows 002_master_chef_can, 004_sugar_box, 010_potted_meat_can and
  019_pitcher_base.
published:
  upstream: YCB-Video dataset (introduced with PoseCNN)
  reference: 'Y. Xiang, T. Schmidt, V. Narayanan, D. Fox, "PoseCNN: A convolutional neural network for 6D object pose estimation in cluttered scenes", RSS 2018'
  repository: xbliuhnu/6DoF-Pose-Visualization
  path: data/0000NN-{box.txt,color.png,depth.png,label.png,meta.mat} and models/<class>/points.xyz
  commit: f1ac3a0740e1f9d5547356dd74a2d7aee3ca57f4
  derived: frames/0000NN-meta.json are not upstream files; they hold the same content as the -meta.mat, converted to JSON for readers without a MAT v5 parser
licence:
  name: YCB-Video dataset terms (research use); no licence file is included in this copy
  file: null
layout:
  folder: ycb_video/
  entries:
    - path: ycb_video/frames/NNNNNN-color.png
      pattern: NNNNNN in 000001, 000002
      format: PNG 640 x 480, 8-bit RGB
    - path: ycb_video/frames/NNNNNN-depth.png
      format: PNG 640 x 480, 16-bit grey; depth [m] = value / factor_depth (factor_depth = 10000); 0 = no depth
    - path: ycb_video/frames/NNNNNN-label.png
      format: PNG 640 x 480, 8-bit grey; pixel = class index (as in cls_indexes), 0 = background
    - path: ycb_video/frames/NNNNNN-box.txt
      format: text, one line per object "<class name> x1 y1 x2 y2" (2D box corners [pixels])
    - path: ycb_video/frames/NNNNNN-meta.mat
      format: MATLAB MAT v5
    - path: ycb_video/frames/NNNNNN-meta.json
      format: JSON with keys cls_indexes, factor_depth, intrinsic_matrix, poses
      fields:
        cls_indexes: "[k] class of object k: 1-based index into the sorted list of ycb_video/models/ folder names (1 = 002_master_chef_can ... 21 = 061_foam_brick)"
        poses: "[k] 3 x 4 [R | t] object-to-camera transform of object cls_indexes[k]; t [m]"
        intrinsic_matrix: 3 x 3 camera matrix K [pixels] (fx 1066.778, fy 1067.487, cx 312.9869, cy 241.3109 in both frames)
        factor_depth: "[10000]: depth.png value per metre"
    - path: ycb_video/models/<class>/points.xyz
      pattern: class is one of the 21 YCB-Video objects, 002_master_chef_can ... 061_foam_brick
      format: text, 2621 lines "x y z" [m], object frame (the frame of poses)
used_by:
  studies: []
  tests: []
  planned: ICP recognition and pose estimation on real partial views (models as the ICP database); segment entropy
files:
  - {path: ycb_video/frames/000001-box.txt, sha256: 2e45ae31a7b55c2af9511b1e627f96de678abd7f3fc8a8c1c563aa460683d2ef}
  - {path: ycb_video/frames/000001-color.png, sha256: 00bf935bdd4e53f76d41589b69d89a1dece35f991cdb87728ce2bdf768a116a4}
  - {path: ycb_video/frames/000001-depth.png, sha256: a28c5d00486edd1e4697819a932262fc3cdf9640f9c9ddb5608513d138872a6c}
  - {path: ycb_video/frames/000001-label.png, sha256: aaf6377e05234d4e81fa1650550b1fedb95af3ba070a834f601bc71c79f95808}
  - {path: ycb_video/frames/000001-meta.json, sha256: 38484394d383e2376263a5d2eb64e25ba859407152dbd29c4baaafcdef282e41}
  - {path: ycb_video/frames/000001-meta.mat, sha256: 187e6e998acee7663672fd192a0096b51a3169352944a782937bc848b6aaf2ae}
  - {path: ycb_video/frames/000002-box.txt, sha256: 815a8adfead8602299deeb7da71a6645cebec8cbdff64ef047c3744530b6575d}
  - {path: ycb_video/frames/000002-color.png, sha256: 36315d7101f4787c8592bee70f617078782dcc6f72e3b57359be323706266680}
  - {path: ycb_video/frames/000002-depth.png, sha256: b2c5022b6020fe2ab0bfd0eca1485b6f5694e676a5e692ce16f99f7aab91bb79}
  - {path: ycb_video/frames/000002-label.png, sha256: bab308b4dbe5344db7c07927422021c478847cd11481d152be810a85678575e3}
  - {path: ycb_video/frames/000002-meta.json, sha256: f0023ec35aedeb35c1aa55a3279c8bdd07fc013af7001e3bead5468e3827bf66}
  - {path: ycb_video/frames/000002-meta.mat, sha256: f4822fc6011c20ce95abb50bf6e905a29db85cca7cbb04ff2e745d28242d3be2}
  - {path: ycb_video/models/002_master_chef_can/points.xyz, sha256: 52c1c9573000bb387c25dd7a7ddfbb7b4c143cfc70d44dbc118400ee3c9d7eec}
  - {path: ycb_video/models/003_cracker_box/points.xyz, sha256: 8234f654661e9e36af313adc7a34e3224ec77afa6b54516883f5a07de2362ded}
  - {path: ycb_video/models/004_sugar_box/points.xyz, sha256: 5f697abf6b7fbe1261250f4e5b302d2b5648f9fb68f655ac8d0bce026c6702ac}
  - {path: ycb_video/models/005_tomato_soup_can/points.xyz, sha256: ab3930d5ccbca56046e51c425154741e83e8b89a5aea6af62d6ca7e82c5be24b}
  - {path: ycb_video/models/006_mustard_bottle/points.xyz, sha256: 162944dc72f0ef81f19f81834f949821792effcde2aaf72668feef04677b7098}
  - {path: ycb_video/models/007_tuna_fish_can/points.xyz, sha256: 61a6e78a2909ab47e84a98663e4897f7ab2d7b8ad481b8a86d2d0965edf628aa}
  - {path: ycb_video/models/008_pudding_box/points.xyz, sha256: c219a2da8637afa0154e937084b800e496b1ba1187d2a9dd965e0659d40dec20}
  - {path: ycb_video/models/009_gelatin_box/points.xyz, sha256: 3d2bdf979f1679435d8ec5be811668106d68dc4ad0d7303a2c093778405ab265}
  - {path: ycb_video/models/010_potted_meat_can/points.xyz, sha256: 0d52d221b4f371d4fc4e44332e16b312027c8dd775af6c89316f5bb0c6e72ba7}
  - {path: ycb_video/models/011_banana/points.xyz, sha256: 97324b060147aeebbb62a16f9ad1464a0e4bdcb0a1ac9357058320cb52c69758}
  - {path: ycb_video/models/019_pitcher_base/points.xyz, sha256: 129d63ee8630106e01de946b94e3d146c5f5a5e3c65cc7ecad739a09e52c06e6}
  - {path: ycb_video/models/021_bleach_cleanser/points.xyz, sha256: 0a8ada8dc4de0b414e4f85794c1317404cd60472609ab927cd933f8c78bd6e73}
  - {path: ycb_video/models/024_bowl/points.xyz, sha256: cef0d5f83d61b8f84fd5413e471ee764030aff401352f956ae274a9ed5d6bd3c}
  - {path: ycb_video/models/025_mug/points.xyz, sha256: 4ef9c00524bc9ba2faf0307de2619644279f837821f34a3bc7aea2bbc736f1c2}
  - {path: ycb_video/models/035_power_drill/points.xyz, sha256: b922048375401d8b6db21011c482077a85fe8ac4835a8f4052b39a9fc4ada6e5}
  - {path: ycb_video/models/036_wood_block/points.xyz, sha256: 2dacd48b9a91a5f821e96ed54d63786f116bcb3a5ca05b9f9849bb30b3715a9f}
  - {path: ycb_video/models/037_scissors/points.xyz, sha256: b3264b4d2b3299832549f96976e499450cba3a83478c6b0607c27e7b42627d45}
  - {path: ycb_video/models/040_large_marker/points.xyz, sha256: 0fe32228ec8dd0fc518a264f742db2faa4d87a833566991e56c7d8e8bc82824d}
  - {path: ycb_video/models/051_large_clamp/points.xyz, sha256: 1066ed13af7f892fac273b6f6e3edd2e018f83bce605925b914335115727f358}
  - {path: ycb_video/models/052_extra_large_clamp/points.xyz, sha256: 67a293f793b628cdab4e4e1914f815ad18425fb17cb23cc255d60796d707a18c}
  - {path: ycb_video/models/061_foam_brick/points.xyz, sha256: 323598673961ec992050a86bae2ad7da119827f4a08d4276c27aeb9ddf27dab9}
