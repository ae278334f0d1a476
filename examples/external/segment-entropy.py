#!/usr/bin/env python3
"""An outside method for segment-entropy: bottom-up segmentation by colour and position, with
scikit-learn's DBSCAN on the points above the table in a joint space (x, y, z in metres, and the
colour scaled so that a full swing of one channel counts as COLOUR_M metres): touching objects
of different colours come apart where the built-in Euclidean clustering joins them.

Reads units/<id>/points.csv (u, v, x_m, y_m, z_m, r, g, b, above, cluster of every point of the
scene; cluster is the built-in bottom-up clustering the repair methods start from); writes
<id>/segments.csv (segment: one per point, -1 for none)."""
import os

import numpy as np
from sklearn.cluster import DBSCAN

import common

EPS_M = 0.012      # DBSCAN's neighbourhood radius in the joint space
MIN_POINTS = 8
COLOUR_M = 0.05    # metres per full swing of a colour channel


def predict(unit):
    p = np.loadtxt(os.path.join(unit, "points.csv"), delimiter=",", skiprows=1, ndmin=2)
    segment = np.full(len(p), -1.0)
    above = p[:, 8] == 1
    if above.sum() >= MIN_POINTS:
        joint = np.column_stack([p[above, 2:5], p[above, 5:8] / 255.0 * COLOUR_M])
        segment[above] = DBSCAN(eps=EPS_M, min_samples=MIN_POINTS).fit(joint).labels_
    return {"segments.csv": ("segment", segment)}


if __name__ == "__main__":
    common.main(predict)
