#!/usr/bin/env python3
"""An outside method for height-maps: SciPy's griddata, linear between the known cells' fused
heights (nearest known cell outside their convex hull), with a variance so that MSLL is scored:
the method models none, so it gives every cell the known heights' sample variance.

Reads units/<id>/map.csv (w, v, x_m, y_m, known, height_m, variance_m2 of every cell; height and
variance are nan where unknown); writes <id>/prediction.csv (height_m, variance_m2 of every cell,
in map.csv's order)."""
import os

import numpy as np
from scipy.interpolate import griddata

import common


def predict(unit):
    m = np.loadtxt(os.path.join(unit, "map.csv"), delimiter=",", skiprows=1, ndmin=2)
    xy, known, z = m[:, 2:4], m[:, 4] == 1, m[:, 5]
    height = griddata(xy[known], z[known], xy, method="linear")
    outside = np.isnan(height)
    height[outside] = griddata(xy[known], z[known], xy[outside], method="nearest")
    spread = max(float(np.var(z[known])), 1e-8)
    variance = np.full(len(height), spread)
    return {"prediction.csv": (("height_m", "variance_m2"), (height, variance))}


if __name__ == "__main__":
    common.main(predict)
