# The thesis's protocol (sec. 7.2.4) at full scale: every procedural object and the 10 YCB scans
# (needs the data root) in 8 orientations - study 5's 152 views - each registered to the original,
# completed and plausibility-weighted clouds by every one of the 19 models from the true pose
# and from +-45 degrees about the vertical (the thesis's conditions), and the true model from a
# sweep of 12 yaw offsets at shifts of 0, 2 and 5 cm (the convergence basin).
study: icp-recognition
seed: 2011
objects: [box_cereal, box_cereal_lying, box_tea, can, can_lying, bottle, bottle_lying, cup, mug,
          YcbBanana, YcbCrackerBox, YcbFoamBrick, YcbGelatinBox, YcbMasterChefCan,
          YcbMustardBottle, YcbPottedMeatCan, YcbPowerDrill, YcbScissors, YcbTomatoSoupCan]
orientations_deg: [0, 45, 90, 135, 180, 225, 270, 315]
sweep:
  run: true  # 12 yaw offsets (every 30 degrees) at shifts of 0, 2 and 5 cm: the defaults
