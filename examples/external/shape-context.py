#!/usr/bin/env python3
"""An outside method for shape-context: a baseline that looks at the object's mask alone. Each
patch is described by how much of it is object and where its centre lies in the mask's own
frame (along and across its principal axis, over the mask's extent there, and their squares),
and scikit-learn's logistic regression, trained on the exported training patches' labels, gives
p(grasp).

Reads grid.json (patch size), train/<image>_mask.png with train/labels.csv (image, w, v, label),
test/<image>_mask.png with test/patches.csv (image, w, v: every patch of every test image), and
the shared repeatability images' masks shared/repeat/<image>_mask[_<level>].png with
shared/repeat/patches.csv (image, mask, w, v); writes <id>/test.csv and <id>/repeat.csv
(p_grasp, one per row of the patches files, in their order)."""
import csv
import json
import os

import numpy as np
from PIL import Image
from sklearn.linear_model import LogisticRegression

import common


def mask(path):
    return np.asarray(Image.open(path).convert("L")) > 0


def describe(m, patch, cells):
    """Features of the patches (w, v) of mask m (an array of rows): object fraction, and the
    centre's position along and across the mask's principal axis over its extent there, with
    their squares."""
    ys, xs = np.nonzero(m)
    centre = np.array([xs.mean(), ys.mean()]) if len(xs) else np.zeros(2)
    axes = np.eye(2)
    if len(xs) > 2:
        _, axes = np.linalg.eigh(np.cov(np.vstack([xs, ys])))
        axes = axes[:, ::-1]  # major axis first
    extent = np.ones(2)
    if len(xs):
        along = (np.column_stack([xs, ys]) - centre) @ axes
        extent = np.maximum(np.abs(along).max(axis=0), 1.0)
    rows_, cols_ = m.shape[0] // patch, m.shape[1] // patch
    fraction = m[:rows_ * patch, :cols_ * patch].reshape(rows_, patch, cols_, patch).mean(axis=(1, 3))
    at = ((cells + 0.5) * patch - centre) @ axes / extent
    return np.column_stack([fraction[cells[:, 1], cells[:, 0]], at, at ** 2])


def rows(path):
    with open(path, encoding="utf-8") as f:
        return list(csv.DictReader(f))


def features(folder, table, patch, suffix):
    """The features of every row of a patches table, one mask at a time."""
    names = [r["image"] + suffix(r) for r in table]
    cells = np.array([(int(r["w"]), int(r["v"])) for r in table]).reshape(-1, 2)
    out = np.zeros((len(table), 5))
    for name in dict.fromkeys(names):
        at = np.array([n == name for n in names])
        out[at] = describe(mask(os.path.join(folder, name + ".png")), patch, cells[at])
    return out


def main():
    def predict(unit):
        bundle = os.path.dirname(os.path.dirname(unit))
        with open(os.path.join(unit, "grid.json"), encoding="utf-8") as f:
            patch = json.load(f)["patch_px"]
        train = rows(os.path.join(unit, "train", "labels.csv"))
        x = features(os.path.join(unit, "train"), train, patch, lambda r: "_mask")
        y = np.array([int(r["label"]) for r in train])
        model = LogisticRegression(max_iter=1000).fit(x, y)
        test = rows(os.path.join(unit, "test", "patches.csv"))
        out = {"test.csv": ("p_grasp", model.predict_proba(
            features(os.path.join(unit, "test"), test, patch, lambda r: "_mask"))[:, 1])}
        repeat_table = os.path.join(bundle, "shared", "repeat", "patches.csv")
        if os.path.exists(repeat_table):
            repeat = rows(repeat_table)
            level = lambda r: "_mask" if r["mask"] == "true" else "_mask_" + r["mask"]
            out["repeat.csv"] = ("p_grasp", model.predict_proba(
                features(os.path.join(bundle, "shared", "repeat"), repeat, patch, level))[:, 1])
        return out

    common.main(predict)


if __name__ == "__main__":
    main()
