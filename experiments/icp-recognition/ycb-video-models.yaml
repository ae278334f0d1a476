# A database a robot would face (needs the data root): YCB-Video's cans, boxes and bottles of
# similar size - 11 models meshed from their 2,621-point samples (objects key: ycb_video/<model>)
# - each seen by study 5's synthetic stereo camera in 8 orientations (88 views) and registered
# to the original, completed and weighted clouds by every model from the true pose and +-45
# degrees. Compare with paper.yaml's procedural-plus-scans database, which ICP saturates.
study: icp-recognition
seed: 2011
objects: [ycb_video/002_master_chef_can, ycb_video/003_cracker_box, ycb_video/004_sugar_box,
          ycb_video/005_tomato_soup_can, ycb_video/006_mustard_bottle,
          ycb_video/007_tuna_fish_can, ycb_video/008_pudding_box, ycb_video/009_gelatin_box,
          ycb_video/010_potted_meat_can, ycb_video/021_bleach_cleanser,
          ycb_video/061_foam_brick]
orientations_deg: [0, 45, 90, 135, 180, 225, 270, 315]
