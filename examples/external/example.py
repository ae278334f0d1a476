#!/usr/bin/env python3
"""An outside method for the template study (`example`): a shape-preserving piecewise-cubic
(PCHIP, SciPy) through the seen heights, held constant beyond the first and last seen cell.

Reads units/<id>/observed.csv (x_m, height_m of the seen cells) and query.csv (x_m of every
cell); writes <id>/prediction.csv (height_m of every query cell, in query.csv's order)."""
import os

import numpy as np
from scipy.interpolate import PchipInterpolator

import common


def predict(unit):
    seen = np.loadtxt(os.path.join(unit, "observed.csv"), delimiter=",", skiprows=1, ndmin=2)
    query = np.loadtxt(os.path.join(unit, "query.csv"), delimiter=",", skiprows=1, ndmin=1)
    x, y = seen[:, 0], seen[:, 1]
    if len(x) < 2:  # nothing to interpolate: the one height (or the table) everywhere
        return {"prediction.csv": ("height_m", np.full(len(query), y[0] if len(y) else 0.0))}
    heights = PchipInterpolator(x, y, extrapolate=False)(query)
    heights = np.where(query < x[0], y[0], np.where(query > x[-1], y[-1], heights))
    return {"prediction.csv": ("height_m", heights)}


if __name__ == "__main__":
    common.main(predict)
