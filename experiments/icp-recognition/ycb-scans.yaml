# The 10 YCB scans alone as the database (needs the data root): each seen by study 5's synthetic
# stereo camera in 8 orientations (80 views) and registered to the original, completed and
# weighted clouds by every scan from the true pose and +-45 degrees.
study: icp-recognition
seed: 2011
objects: [YcbBanana, YcbCrackerBox, YcbFoamBrick, YcbGelatinBox, YcbMasterChefCan,
          YcbMustardBottle, YcbPottedMeatCan, YcbPowerDrill, YcbScissors, YcbTomatoSoupCan]
orientations_deg: [0, 45, 90, 135, 180, 225, 270, 315]
