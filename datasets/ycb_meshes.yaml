# Dataset manifest. The data itself is never copied into this repository: it is read from the data
# root (default ../shared/data beside the checkout; see datasets/README.md). Check a copy with
#   scripts/verify-data --data-root DIR datasets/ycb_meshes.yaml
name: ycb_meshes
title: YCB object meshes (10 household objects, simplified)
description: >
  Ten laser-scanned household objects of the YCB Object and Model Set as simplified meshes of
  about 7.9k vertices each (7678-7866), as repackaged for PyBullet: Banana, CrackerBox, FoamBrick,
  GelatinBox, MasterChefCan, MustardBottle, PottedMeatCan, PowerDrill, Scissors, TomatoSoupCan.
  Their object frame is NOT the YCB-Video pose frame (they are reoriented, rotated about z), so
  YCB-Video poses cannot be applied to them directly.
published:
  upstream: YCB Object and Model Set (Yale, CMU and UC Berkeley); meshes as repackaged by the pybullet-object-models project
  reference: 'B. Calli, A. Walsman, A. Singh, S. Srinivasa, P. Abbeel, A. M. Dollar, "Benchmarking in manipulation research: the YCB object and model set and benchmarking protocols", IEEE Robotics & Automation Magazine 2015'
  sources:
    - repository: eleramp/pybullet-object-models
      path: pybullet_object_models/ycb_objects/<Name>/textured_simple_reoriented.obj (saved as ycb_meshes/<Name>/mesh.obj)
      commit: 57cc4007607f6bcbb0a5364ccab7636faf7a91e4
    - repository: RobotLocomotion/models
      path: ycb/meshes/LICENSE.txt (saved as ycb_meshes/LICENSE-YCB.txt)
      commit: 4723170e1c8ee8bc59c342bb5c491ab8f263f1fb
licence:
  name: CC BY 4.0 (Creative Commons Attribution 4.0 International); attribute the YCB Object and Model Set
  file: ycb_meshes/LICENSE-YCB.txt
layout:
  folder: ycb_meshes/
  entries:
    - path: ycb_meshes/<Name>/mesh.obj
      pattern: Name is one of YcbBanana, YcbCrackerBox, YcbFoamBrick, YcbGelatinBox, YcbMasterChefCan, YcbMustardBottle, YcbPottedMeatCan, YcbPowerDrill, YcbScissors, YcbTomatoSoupCan
      format: Wavefront OBJ, one object (o), triangles only (f v/vt/vn); v positions [m] in the object frame, vn normals, vt texture coordinates. The mtllib it names (textured_simple_reoriented.mtl) and the texture are absent; use the geometry only.
    - path: ycb_meshes/LICENSE-YCB.txt
      format: text; the CC BY 4.0 licence text
used_by:
  studies: []
  tests: []
  planned: ground truth for shape completion and mesh deviation; model meshes for ICP
files:
  - {path: ycb_meshes/LICENSE-YCB.txt, sha256: 3f3608d39151c587abfe92c2b8eda50eaa5958997d1f3dd8ad812c8af379cd83}
  - {path: ycb_meshes/YcbBanana/mesh.obj, sha256: ee31f11cd1d5b07d84e50761873abe7fbc53de76b5b01fa286935198ad0d49cb}
  - {path: ycb_meshes/YcbCrackerBox/mesh.obj, sha256: ed49124153fc37d69346c29a36484515b49b2a3c37656a385f19876a416ca368}
  - {path: ycb_meshes/YcbFoamBrick/mesh.obj, sha256: 24d8251f095bdab60a241683c22c435f3c9918be63d0722b6732ad5bd712fd6c}
  - {path: ycb_meshes/YcbGelatinBox/mesh.obj, sha256: e26da25744d5efeb78ffa0af2aa0726596e1b410786f6d939e02ab2d23063494}
  - {path: ycb_meshes/YcbMasterChefCan/mesh.obj, sha256: b38427850c6bda3953041e0430378f4bbb856eff2c898382b9b9f5bcba2d1257}
  - {path: ycb_meshes/YcbMustardBottle/mesh.obj, sha256: f495746e5638ce392f865058970d99ad8b0bb1842d70d0825e5a9b2e933bebd1}
  - {path: ycb_meshes/YcbPottedMeatCan/mesh.obj, sha256: b957322daa655f4f70c8d25c758a6ce6a4c0037dd8e2e9fa08c191e553888e47}
  - {path: ycb_meshes/YcbPowerDrill/mesh.obj, sha256: a9e73486499d98c9fd15921254338ab9eccfc35ab40b8f1e04c4b151cce7690f}
  - {path: ycb_meshes/YcbScissors/mesh.obj, sha256: c908f454bbc837f101ea06b147e82cb07dd86e27bc2c4cc25ca00505eb181e01}
  - {path: ycb_meshes/YcbTomatoSoupCan/mesh.obj, sha256: 563caec7edab869d95f860f4459b816e362fc61e1b745ea89695ce830733d486}
