# Dataset manifest. The data itself is never copied into this repository: it is read from the data
# root (default ../shared/data beside the checkout; see datasets/README.md). Check a copy with
#   scripts/verify-data --data-root DIR datasets/mosd.yaml
name: mosd
title: Modified Object Segmentation Database (mOSD), learn split
description: >
  45 real Kinect RGB-D table-top scenes (learn0-learn44) of the Object Segmentation Database (OSD)
  of Richtsfeld et al. (ACIN, TU Wien), as relabelled by S. Alexandrov for the evaluation of
  model-free geometric segmentation: disjoint parts of one object carry different labels, labels
  are rectified along object edges, the floor, walls and the far end of the table are cropped
  away, and invalid points have z = NaN. Scene groups: learn0-16 boxes, learn17-24 stacked boxes,
  learn25-32 occluded objects, learn33-44 cylindric objects. The table is the dominant plane of
  every scene.
published:
  upstream: Object Segmentation Database (OSD), A. Richtsfeld et al., Automation and Control Institute (ACIN), TU Wien; modified version (mOSD) by S. Alexandrov, Hochschule Bonn-Rhein-Sieg
  reference: 'A. Richtsfeld, T. Mörwald, J. Prankl, M. Zillich, M. Vincze, "Segmentation of unknown objects in indoor environments", IROS 2012'
  repository: PointCloudLibrary/data
  path: segmentation/mOSD
  commit: 5c26bdd0591ba150b91858b5c9fe5e91cb39ae86
  files_taken: segmentation/mOSD/README.md and segmentation/mOSD/learn/learn0.pcd ... learn44.pcd
  note: the upstream folder holds further files (e.g. the test split); only the files listed under files are part of this manifest.
licence:
  name: OSD terms (research use); the modified version is distributed with permission from A. Richtsfeld under the same licence as the original dataset
  file: mosd/README.md (section "License")
layout:
  folder: mosd/
  entries:
    - path: mosd/README.md
      format: Markdown; the upstream description of mOSD (label scheme, modifications, authors, licence)
    - path: mosd/learn/learnN.pcd
      pattern: learn0.pcd ... learn44.pcd (45 files; tabletop lists them in natural order, learn2 before learn10)
      format: PCD v0.7, DATA binary_compressed, organised 640 x 480 (WIDTH 640, HEIGHT 480, 307200 points)
      fields:
        label: uint32 (TYPE U, SIZE 4); 0 = invalid (NaN) point, 1-9 = parts of the supporting table, 20-29 = parts of the 1st object, 30-39 = parts of the 2nd object, ...; per-object labels are floor(label / 10) for label >= 10 (table parts 2-9 merge into 1)
        x: float32 [m], camera frame
        y: float32 [m], camera frame
        z: float32 [m], camera frame; NaN for a pixel without depth
        rgba: uint32, packed colour (PCL convention)
      viewpoint: VIEWPOINT 0 0 0 1 0 0 0 (sensor at the origin of the camera frame)
used_by:
  studies:
    - study: occupancy-kernels
      config: "experiments/occupancy-kernels/mosd.yaml (source: recorded, recorded.dir: mosd/learn)"
      use: each scene's table plane (segment::fit_support_plane) and evidence grid (maps::project_cloud_to_grid); GP occupancy scored on held-out observed cells
  tests:
    - tests/io/pcd_test.cpp (reads learn0.pcd with its labels; lists mosd/learn/ in natural order)
    - tests/segment/support_plane_test.cpp (finds the table in learn0.pcd)
  planned: occupancy and height maps from real clouds; segment-entropy ROC on real segments
files:
  - {path: mosd/README.md, sha256: 1e17612f57a9736ee3fcfa9faee05726148e2b9ce764812eac4ec97d44ed767d}
  - {path: mosd/learn/learn0.pcd, sha256: e103378b01afaa96bc6f40760074e578f9f65da0c1f8db2b8e078cfa880e0f51}
  - {path: mosd/learn/learn1.pcd, sha256: 06d66e51160967205b4098b759676ce94d825260337c60456ee2e801b2b9f483}
  - {path: mosd/learn/learn10.pcd, sha256: 612b333615178dbe301cebda601e5f0178d3e087d42bf7ba75adda80740f380e}
  - {path: mosd/learn/learn11.pcd, sha256: e9f9e244dccc881776feefb950c5f7175660dac91ddf759a49a09ef0353e02fc}
  - {path: mosd/learn/learn12.pcd, sha256: a62f5672139f2510c008e63ac3a1ce6d864a4cc7fc617089f4e1329c60574783}
  - {path: mosd/learn/learn13.pcd, sha256: 63abf457383d9a75c6cb350f5db20eaa8fd79e91a887caeb5868624dc2c8eddc}
  - {path: mosd/learn/learn14.pcd, sha256: 32b152a90ae950b41a688eeea286d26374b6b0262b20c3111acd78ebc038d5e2}
  - {path: mosd/learn/learn15.pcd, sha256: 007ad2598fea95e9e17987615e0a5e2665fa7a9afdea3c25c03f07852941cc86}
  - {path: mosd/learn/learn16.pcd, sha256: 5033ce3ce616c11f74d0945e9a55b780105e8d519691dca2350019115dd6fce1}
  - {path: mosd/learn/learn17.pcd, sha256: d5b28c139cb81b0a8d7b05c6519062a75f04f4d7adbab119f454f6134bfe705d}
  - {path: mosd/learn/learn18.pcd, sha256: 3bf0c08a0e6aff087388714d322fe0104e2fceca64c56b7a3b67c9bd646f8130}
  - {path: mosd/learn/learn19.pcd, sha256: fd311737cafdc37102c6c4d98501ab621732603e972650989414d25ec4b6efbf}
  - {path: mosd/learn/learn2.pcd, sha256: 3b78d9fc340e91128484a2e547dd4a73d38254d31e53871142d1be9eb1f2cc9b}
  - {path: mosd/learn/learn20.pcd, sha256: b59b805293571b4949e401d1a8f30941da3020027322c570afc02cd5dfcc70f8}
  - {path: mosd/learn/learn21.pcd, sha256: 10ff1af4749f76de80480c4f93693ae1fc82615be69af032f370591384bc1d24}
  - {path: mosd/learn/learn22.pcd, sha256: 7a02ee6e622379ebcf91237a444d1c2ada9282fe3b7e8db05749af7c55602322}
  - {path: mosd/learn/learn23.pcd, sha256: a51fef059c02f5aba0f474dafaa995b7bf51d2bc909b3e7a1bd780294050f861}
  - {path: mosd/learn/learn24.pcd, sha256: 1102e4e330f10e5147e1190d62c48b25f75c3ac78eee26997d10ae1f4134fd05}
  - {path: mosd/learn/learn25.pcd, sha256: 34f2a141bbe2ddf423ebfdb989b8d06aa591039b3e3ebcb9bd5790427eb063c7}
  - {path: mosd/learn/learn26.pcd, sha256: c99e033d80903c00fd86463ebdfb442944b6b525ea7f8b8c832c190901744421}
  - {path: mosd/learn/learn27.pcd, sha256: dada105911a50a472938221e58f1f81aeedf74e731f4bb78cb826b8d1f13c116}
  - {path: mosd/learn/learn28.pcd, sha256: 4efa599b815ba6a446f57385b245e34bc5a13e828d20906bef1b0bd75ead8396}
  - {path: mosd/learn/learn29.pcd, sha256: 3ec3e6e3b2c4a0c311d3b5291422adc90d7a580569ec28c55eaf7f7b9a133d30}
  - {path: mosd/learn/learn3.pcd, sha256: 698c80f4a2e16322c03d1d4962007148b8e4663d8b57be363f423a6cd5edb65a}
  - {path: mosd/learn/learn30.pcd, sha256: 5e394f23ee3551f5906da3a4f51bbc61dd4dfc11b1ce0b2d7f2b0c31e674cc41}
  - {path: mosd/learn/learn31.pcd, sha256: 4b8bbbce37295d8b6fb3ab48f811467251cb69386d2dc03cfcb8ca83e73e6d90}
  - {path: mosd/learn/learn32.pcd, sha256: 9e8dfeed683917445eabdb786b885fba9ec7e7e1a09f8a3758c13675dc3eb7f1}
  - {path: mosd/learn/learn33.pcd, sha256: 89b95c3bee2bb01244bf98e96bc7a396f80595f85909448ab107781dd36f6fdc}
  - {path: mosd/learn/learn34.pcd, sha256: 7a1bfed36334b68353df53566367e69fbe1ccda7428e1bdba45e179ed6ed4035}
  - {path: mosd/learn/learn35.pcd, sha256: 1c63fb77709b32cddbdce10b2424be5510b6f4ebc4bf716d8f252ddc5804075c}
  - {path: mosd/learn/learn36.pcd, sha256: b4e7a4657dc06bbaf93fa74f9e0a8d0cc466b3b2a55d70d2f3e0feee4bac04ad}
  - {path: mosd/learn/learn37.pcd, sha256: e811cea0f88b8ec54842ec7e6fc582d22e0d63cb72cc2402236343a599fb85c2}
  - {path: mosd/learn/learn38.pcd, sha256: 34e207c65d45b28f28af65f17a1ed71bd645d40be0ee498fa442a5a72d000ab7}
  - {path: mosd/learn/learn39.pcd, sha256: 3810bfff7d5268913799c3d7bfe17cd91b1b67add8b2acd30a34897c68739e01}
  - {path: mosd/learn/learn4.pcd, sha256: 12e2eb874b6e213a3deda6cac0c14865762bb45a53110279453034a9ca447b47}
  - {path: mosd/learn/learn40.pcd, sha256: 73cd796b667aab94f516948da519a9bc8829081364125cbc08fcafa6cee7a4b8}
  - {path: mosd/learn/learn41.pcd, sha256: 87706b1b4efca8187f7b8546e156f1d30d1f4cd2488d9b1ae8fb1705ecb56859}
  - {path: mosd/learn/learn42.pcd, sha256: 76e0e9c6402e41fabf6574050c7b11ba882530cc7c8c742328c41f9da4b4f308}
  - {path: mosd/learn/learn43.pcd, sha256: 4251cc6a882e53491ee968be4e4e00055b3eae7f8fe20803ab644667beb06204}
  - {path: mosd/learn/learn44.pcd, sha256: 2cd48b980317ce50c80625eaec328526a2779760ebe5a2e87568b005e7015aff}
  - {path: mosd/learn/learn5.pcd, sha256: 168bcdc60eddb18035d3d1392cfbd7294f96a243ed1df852bc4d0058c52674dd}
  - {path: mosd/learn/learn6.pcd, sha256: 72810cd820a93dd1eec3d293159ab969266f7859309600d3e08f1e28b4293f26}
  - {path: mosd/learn/learn7.pcd, sha256: d44143100d664abce427aef339d378e2fdc70eef5ed0c3164198ff2d59d27619}
  - {path: mosd/learn/learn8.pcd, sha256: 9e2b6cd6ea1df9ff8611fc4739c6e75f591c0d07b01cf23c3498aa59ca7206a8}
  - {path: mosd/learn/learn9.pcd, sha256: e7409070b35f2f6b7ae4058b19197e463936eead8fab357ba3a2eeef7a4558e6}
