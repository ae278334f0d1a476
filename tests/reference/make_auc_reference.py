#!/usr/bin/python3
"""Write tests/data/auc_fixture.json: ROC AUC reference values from
scikit-learn's roc_auc_score, for checking the C++ AUC (ties count 1/2).

    /usr/bin/python3 tests/reference/make_auc_reference.py

The fixture is ``{"sklearn_version": ..., "cases": [{"name", "labels",
"scores", "auc"}, ...]}`` with labels 0/1.  It is deterministic
(numpy RandomState(20111)).
"""
import json
import pathlib

import numpy as np
import sklearn
from sklearn.metrics import roc_auc_score

SEED = 20111
DATA_DIR = pathlib.Path(__file__).resolve().parents[1] / "data"
OUTPUT = DATA_DIR / "auc_fixture.json"


def many_ties_case():
    """Small hand-made case whose scores take only three values."""
    labels = [0, 0, 1, 1, 0, 1, 0, 1, 1, 0, 0, 1]
    scores = [0.0, 0.5, 0.5, 1.0, 0.0, 1.0, 0.5, 0.0, 1.0, 1.0, 0.5, 0.5]
    return "many_ties", labels, scores


def rounded_random_case(rng):
    """200 noisy scores rounded to integers, so ties are frequent."""
    labels = rng.randint(0, 2, size=200)
    scores = np.round(2.0 * labels + rng.normal(0.0, 2.0, size=200))
    return "random_rounded_200", labels.tolist(), scores.tolist()


def no_ties_case(rng):
    """60 continuous scores (checked to be distinct)."""
    labels = rng.randint(0, 2, size=60)
    scores = labels + rng.normal(0.0, 1.0, size=60)
    assert len(np.unique(scores)) == len(scores)
    return "no_ties_60", labels.tolist(), scores.tolist()


def build_fixture():
    """Compute the AUC of every case with scikit-learn."""
    rng = np.random.RandomState(SEED)
    cases = [many_ties_case(), rounded_random_case(rng), no_ties_case(rng)]
    return {
        "sklearn_version": sklearn.__version__,
        "cases": [
            {
                "name": name,
                "labels": labels,
                "scores": scores,
                "auc": float(roc_auc_score(labels, scores)),
            }
            for name, labels, scores in cases
        ],
    }


def main():
    """Write the fixture file."""
    OUTPUT.parent.mkdir(parents=True, exist_ok=True)
    OUTPUT.write_text(json.dumps(build_fixture()) + "\n")
    print(f"wrote {OUTPUT}")


if __name__ == "__main__":
    main()
