# The thesis's protocol (ch. 6.4, sec. 7.3.1) at full scale: every procedural object and the 10
# YCB scans (needs the data root), each in 8 orientations (0, 45, ..., 315 degrees), both
# symmetry searches, Poisson at depths 5 and 7 without and with plausibility, the Delaunay
# baseline. 152 views.
study: shape-completion
seed: 2011
