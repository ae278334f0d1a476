#!/usr/bin/env python3
"""An outside method for occupancy-kernels: k-nearest-neighbour classification (scikit-learn,
k = 5, distance-weighted) of the training cells, p(occupied) for every cell of the grid.

Reads units/<id>/training.csv (w, v, label: +1 occupied, -1 free) and cells.csv (w, v, observed,
p_sensor of every cell); writes <id>/p_occupied.csv (one probability per cell, in cells.csv's
order)."""
import os

import numpy as np
from sklearn.neighbors import KNeighborsClassifier

import common


def predict(unit):
    train = np.loadtxt(os.path.join(unit, "training.csv"), delimiter=",", skiprows=1, ndmin=2)
    cells = np.loadtxt(os.path.join(unit, "cells.csv"), delimiter=",", skiprows=1, ndmin=2)
    knn = KNeighborsClassifier(n_neighbors=min(5, len(train)), weights="distance")
    knn.fit(train[:, :2], train[:, 2])
    if 1.0 not in knn.classes_ or -1.0 not in knn.classes_:  # one class only: that everywhere
        p = np.full(len(cells), 1.0 if 1.0 in knn.classes_ else 0.0)
    else:
        p = knn.predict_proba(cells[:, :2])[:, list(knn.classes_).index(1.0)]
    return {"p_occupied.csv": ("p_occupied", p)}


if __name__ == "__main__":
    common.main(predict)
