#!/usr/bin/env python3
"""An outside method for shape-completion: the convex hull (SciPy's Qhull) of the seen points
and their drop onto the table (z = 0: the object stands on it), a completion that assumes the
object is convex and fills it down to the table.

Reads units/<id>/view.ply (the seen points in the table frame, with normals); writes
<id>/mesh.ply (the hull's triangles). A unit without a view (status.json) gets no mesh."""
import os

import numpy as np
from scipy.spatial import ConvexHull

import common


def predict(unit):
    if os.path.exists(os.path.join(unit, "status.json")):
        return {}
    v = common.read_ply(os.path.join(unit, "view.ply"))
    seen = np.column_stack([v["x"], v["y"], v["z"]])
    dropped = seen.copy()
    dropped[:, 2] = 0.0
    points = np.vstack([seen, dropped])
    hull = ConvexHull(points)
    used = np.unique(hull.simplices)  # only the hull's vertices, renumbered
    index = np.full(len(points), -1)
    index[used] = np.arange(len(used))
    return {"mesh.ply": common.ply_mesh(points[used], index[hull.simplices])}


if __name__ == "__main__":
    common.main(predict)
