#!/usr/bin/env python3
"""An outside method for icp-recognition: point-to-point ICP written with NumPy and SciPy's
k-d tree (nearest model point of every seen point, then the rigid motion of those pairs by
Kabsch's SVD), from each of starts.csv's initial poses. Its fitness is the final mean squared
distance of the seen points to the model, so the model of lowest fitness is the one recognised.

Reads shared/models/<name>.ply (the model database, object frame), units/<id>/view.ply (the seen
points, table frame) and units/<id>/starts.csv (model, init and the 3 x 4 initial pose
table_from_model of every registration); writes <id>/poses.csv (fitness and the final pose, one
row per starts.csv row, in its order). A unit without a view (status.json) gets no poses."""
import csv
import glob
import os

import numpy as np
from scipy.spatial import cKDTree

import common

MAX_POINTS = 500      # seen points per registration (a seeded subset)
ITERATIONS = 50
TOLERANCE_M = 1e-7    # stop when no point moves more than this


def models(bundle):
    out = {}
    for path in sorted(glob.glob(os.path.join(bundle, "shared", "models", "*.ply"))):
        v = common.read_ply(path)
        points = np.column_stack([v["x"], v["y"], v["z"]])
        out[os.path.basename(path)[:-4]] = (points, cKDTree(points))
    return out


def icp(points, tree, model_points, pose):
    """Registers the model (tree over its points) to the seen points from pose (4 x 4, model ->
    table); returns the final pose and the mean squared distance."""
    for _ in range(ITERATIONS):
        inverse = np.linalg.inv(pose)
        in_model = points @ inverse[:3, :3].T + inverse[:3, 3]
        _, nearest = tree.query(in_model)
        matched = model_points[nearest] @ pose[:3, :3].T + pose[:3, 3]
        # Kabsch: the rotation and shift that best move the matched model points onto the seen.
        mp, sp = matched.mean(axis=0), points.mean(axis=0)
        u, _, vt = np.linalg.svd((matched - mp).T @ (points - sp))
        d = np.sign(np.linalg.det(vt.T @ u.T))
        r = vt.T @ np.diag([1.0, 1.0, d]) @ u.T
        step = np.eye(4)
        step[:3, :3], step[:3, 3] = r, sp - r @ mp
        pose = step @ pose
        if np.abs(matched @ r.T + step[:3, 3] - matched).max() < TOLERANCE_M:
            break
    inverse = np.linalg.inv(pose)
    distance, _ = tree.query(points @ inverse[:3, :3].T + inverse[:3, 3])
    return pose, float(np.mean(distance ** 2))


def main():
    database = {}

    def predict(unit):
        if os.path.exists(os.path.join(unit, "status.json")):
            return {}
        if not database:
            database.update(models(os.path.dirname(os.path.dirname(unit))))
        v = common.read_ply(os.path.join(unit, "view.ply"))
        points = np.column_stack([v["x"], v["y"], v["z"]])
        if len(points) > MAX_POINTS:
            keep = np.random.default_rng(1).choice(  # deliberate-seed: the same subset each run
                len(points), MAX_POINTS, replace=False)
            points = points[np.sort(keep)]
        with open(os.path.join(unit, "starts.csv"), encoding="utf-8") as f:
            starts = list(csv.DictReader(f))
        names = ["m%d%d" % (r, c) for r in range(3) for c in range(4)]
        columns = [[] for _ in range(13)]
        for start in starts:
            model_points, tree = database[start["model"]]
            pose = np.eye(4)
            pose[:3, :] = np.array([float(start[n]) for n in names]).reshape(3, 4)
            pose, fitness = icp(points, tree, model_points, pose)
            for k, value in enumerate([fitness] + list(pose[:3, :].ravel())):
                columns[k].append(value)
        return {"poses.csv": (["fitness"] + names, columns)}

    common.main(predict)


if __name__ == "__main__":
    main()
