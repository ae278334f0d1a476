#!/usr/bin/python3
"""Benchmark scikit-learn's Laplace GP classifier on a tabletop data file.

Usage::

    /usr/bin/python3 scripts/bench_sklearn_gpc.py DATA.csv [--repeat N] [--fixed]
                                                  [--compare PREDICTIONS]

DATA.csv has the header ``set,w,v,label`` (``set`` is ``train`` or
``test``, ``w``/``v`` are coordinates, ``label`` is -1 or 1; for test rows
it is the ground-truth occupancy).  An optional first line
``# kernel=SE sf=1.0 ell=3.0 likelihood=logistic`` gives the start of the
hyperparameter search (``sf`` is the signal standard deviation, so
sklearn's ConstantKernel starts at sf**2; defaults sf=1, ell=1).  Only the
SE kernel and the logistic likelihood are available in sklearn.

The classifier ``ConstantKernel(sf**2) * RBF(ell)`` (bounds 1e-5..1e5) is
fitted with L-BFGS-B (no restarts), or with ``--fixed`` kept at the start
(``optimizer=None``), and evaluated with ROC AUC on the test rows.  Fit and
predict are timed separately, in wall time (``*_s``) and in the process's
CPU time (``*_cpu_s``); each time is the best of N repeats, ``total_s`` and
``total_cpu_s`` the fastest single repeat (fit + predict).  Set
OPENBLAS_NUM_THREADS=1 for one BLAS thread (scripts/bench does).  With
``--compare`` (a file of the test rows' probabilities, one per line, as
tabletop_bench_gpc --predictions-out writes), the result also gives the
largest absolute difference between those and scikit-learn's
(``max_abs_probability_difference``).  ``work`` counts the last repeat's
Cholesky factorisations, solves with n right-hand sides and evaluations
of the log marginal likelihood with a gradient (null where this
scikit-learn names its internals otherwise).  One
JSON object is printed to stdout (``warnings`` lists sklearn's warnings,
e.g. a hyperparameter stuck at a bound); on bad input one line goes to
stderr and the exit status is 2.
"""
import argparse
import contextlib
import csv
import sys
import time
import warnings
from unittest import mock

import numpy as np
import sklearn
import sklearn.gaussian_process._gpc as gpc_module
from sklearn.gaussian_process import GaussianProcessClassifier
from sklearn.gaussian_process.kernels import RBF, ConstantKernel
from sklearn.metrics import roc_auc_score

from peer_common import InputError, run_main

BOUNDS = (1e-5, 1e5)
DEFAULT_START = {"kernel": "SE", "sf": "1.0", "ell": "1.0",
                 "likelihood": "logistic"}
COLUMNS = ("set", "w", "v", "label")


def parse_comment(line):
    """The key=value pairs of a '# ...' header comment."""
    settings = {}
    for item in line.lstrip("#").split():
        key, separator, value = item.partition("=")
        if not separator:
            raise InputError(f"header comment: '{item}' is not key=value")
        settings[key] = value
    return settings


def kernel_start(settings):
    """Validated (sf, ell) starting values from the header settings."""
    start = {**DEFAULT_START, **settings}
    if start["kernel"] != "SE" or start["likelihood"] != "logistic":
        raise InputError("sklearn supports only kernel=SE likelihood=logistic")
    try:
        sf, ell = float(start["sf"]), float(start["ell"])
    except ValueError:
        raise InputError("header comment: sf and ell must be numbers") from None
    if not (sf > 0 and ell > 0):
        raise InputError("header comment: sf and ell must be positive")
    return sf, ell


def parse_row(row, line):
    """(set, [w, v], label) of one data row."""
    try:
        point = [float(row["w"]), float(row["v"])]
        label = float(row["label"])
    except (TypeError, ValueError):
        raise InputError(f"line {line}: w, v and label must be numbers") from None
    if row["set"] not in ("train", "test") or label not in (-1.0, 1.0):
        raise InputError(f"line {line}: set must be train/test, label -1/1")
    return row["set"], point, int(label)


def read_data(path):
    """Kernel start and the train/test inputs and labels of DATA.csv."""
    with open(path, newline="", encoding="utf-8") as stream:
        lines = stream.read().splitlines()
    settings = {}
    first_data_line = 1
    if lines and lines[0].startswith("#"):
        settings = parse_comment(lines[0])
        lines, first_data_line = lines[1:], 2
    reader = csv.DictReader(lines)
    if reader.fieldnames is None or not set(COLUMNS) <= set(reader.fieldnames):
        raise InputError(f"header must contain {','.join(COLUMNS)}")
    data = {"train": ([], []), "test": ([], [])}
    for offset, row in enumerate(reader, start=1):
        subset, point, label = parse_row(row, first_data_line + offset)
        data[subset][0].append(point)
        data[subset][1].append(label)
    for subset, (points, labels) in data.items():
        if len(set(labels)) < 2:
            raise InputError(f"the {subset} set needs both labels -1 and 1")
    arrays = {k: (np.array(p), np.array(y)) for k, (p, y) in data.items()}
    return kernel_start(settings), arrays["train"], arrays["test"]


class WorkCounter:
    """Counts, while active, the O(n^3) steps scikit-learn's Laplace GPC takes
    (the Cholesky factorisations of B = I + W^1/2 K W^1/2, and the solves with
    n right-hand sides its gradient makes for R) and its evaluations of the
    log marginal likelihood with a gradient (the optimiser's). It wraps the
    names sklearn.gaussian_process._gpc calls them by (unittest.mock restores
    them on leaving); where a scikit-learn release names them otherwise,
    nothing is counted. A wrapper's cost, one Python call per counted step
    (about 160 in a learned fit), is far below the timer's resolution."""

    def __init__(self):
        self.counts = {"factorizations": 0, "solves_n_rhs": 0, "evaluations": 0}
        self._laplace = getattr(gpc_module, "_BinaryGaussianProcessClassifierLaplace", None)
        self.available = all(hasattr(gpc_module, n) for n in ("cholesky", "cho_solve")) \
            and hasattr(self._laplace, "log_marginal_likelihood")
        self._patches = contextlib.ExitStack()

    def __enter__(self):
        if not self.available:
            return self
        counts = self.counts
        cholesky, cho_solve = gpc_module.cholesky, gpc_module.cho_solve
        lml = self._laplace.log_marginal_likelihood

        def counted_cholesky(*args, **kwargs):
            counts["factorizations"] += 1
            return cholesky(*args, **kwargs)

        def counted_cho_solve(factor, rhs, *args, **kwargs):
            if np.ndim(rhs) == 2 and np.shape(rhs)[1] > 1:
                counts["solves_n_rhs"] += 1
            return cho_solve(factor, rhs, *args, **kwargs)

        def counted_lml(model, theta=None, eval_gradient=False, *args, **kwargs):
            if eval_gradient:
                counts["evaluations"] += 1
            return lml(model, theta, eval_gradient, *args, **kwargs)

        for owner, name, wrapper in ((gpc_module, "cholesky", counted_cholesky),
                                     (gpc_module, "cho_solve", counted_cho_solve),
                                     (self._laplace, "log_marginal_likelihood", counted_lml)):
            self._patches.enter_context(mock.patch.object(owner, name, wrapper))
        return self

    def __exit__(self, *exc):
        return self._patches.__exit__(*exc)

    def result(self):
        """The counts, or None where they could not be taken (the names are
        missing, or a fit that factorised nothing through them: a release
        whose internals go another way)."""
        if not self.available or self.counts["factorizations"] == 0:
            return None
        return dict(self.counts)


def run_once(start, train, test, fixed):
    """Fit and predict once; returns (model, probabilities, (fit_s, predict_s),
    (fit_cpu_s, predict_cpu_s), warning messages, work counts or None)."""
    sf, ell = start
    kernel = ConstantKernel(sf**2, BOUNDS) * RBF(ell, BOUNDS)
    gpc = GaussianProcessClassifier(
        kernel,
        optimizer=None if fixed else "fmin_l_bfgs_b",
        n_restarts_optimizer=0,
        max_iter_predict=100,
    )
    with warnings.catch_warnings(record=True) as caught, WorkCounter() as counter:
        warnings.simplefilter("always")
        t0, c0 = time.perf_counter(), time.process_time()
        gpc.fit(train[0], (train[1] > 0).astype(int))
        t1, c1 = time.perf_counter(), time.process_time()
        probabilities = gpc.predict_proba(test[0])[:, 1]
        t2, c2 = time.perf_counter(), time.process_time()
    messages = sorted({str(w.message) for w in caught})
    return (gpc, probabilities, (t1 - t0, t2 - t1), (c1 - c0, c2 - c1), messages,
            counter.result())


def blas_info():
    """Short description of the native thread pools, or None."""
    try:
        from threadpoolctl import threadpool_info
    except ImportError:
        return None
    return "; ".join(
        f"{pool.get('internal_api')} {pool.get('version')} "
        f"({pool.get('threading_layer', 'n/a')}, {pool.get('num_threads')} threads)"
        for pool in threadpool_info()
    )


def benchmark(path, repeat, fixed):
    """The benchmark result as a dict."""
    start, train, test = read_data(path)
    runs = [run_once(start, train, test, fixed) for _ in range(repeat)]
    gpc, probabilities = runs[-1][0], runs[-1][1]
    learned = gpc.kernel_
    return {
        "impl": "scikit-learn",
        "version": sklearn.__version__,
        "hyperparameters": "fixed" if fixed else "learned",
        "n_train": len(train[1]),
        "n_test": len(test[1]),
        "repeat": repeat,
        "fit_s": min(r[2][0] for r in runs),
        "predict_s": min(r[2][1] for r in runs),
        "total_s": min(sum(r[2]) for r in runs),
        "fit_cpu_s": min(r[3][0] for r in runs),
        "predict_cpu_s": min(r[3][1] for r in runs),
        "total_cpu_s": min(sum(r[3]) for r in runs),
        "auc": float(roc_auc_score(test[1] > 0, probabilities)),
        "learned": {
            "sf": float(np.sqrt(learned.k1.constant_value)),
            "ell": float(learned.k2.length_scale),
        },
        "lml": float(gpc.log_marginal_likelihood_value_),
        "blas": blas_info(),
        "warnings": runs[-1][4],
        "work": runs[-1][5],
        "probabilities": probabilities,
    }


def compare(path, probabilities):
    """The largest |p - q| between probabilities and those in the file."""
    try:
        other = np.loadtxt(path, ndmin=1)
    except OSError:  # numpy's own message repeats the path
        raise InputError("cannot read it", path) from None
    except ValueError as error:
        raise InputError(str(error), path) from None
    if other.shape != probabilities.shape:
        raise InputError(f"{other.size} probabilities, the test set has "
                         f"{probabilities.size}", path)
    return float(np.max(np.abs(other - probabilities)))


def parse_args(argv):
    """Command-line arguments."""
    parser = argparse.ArgumentParser(
        description="Time scikit-learn's GP classifier on DATA.csv."
    )
    parser.add_argument("data", help="CSV with header set,w,v,label")
    parser.add_argument("--repeat", type=int, default=1,
                        help="take the best time of N runs (default 1)")
    parser.add_argument("--fixed", action="store_true",
                        help="keep the start's hyperparameters (no search)")
    parser.add_argument("--compare", metavar="PREDICTIONS",
                        help="probabilities to compare with, one per line")
    args = parser.parse_args(argv)
    if args.repeat < 1:
        parser.error("--repeat must be at least 1")
    return args


def main(argv):
    """Entry point; returns the exit status."""
    args = parse_args(argv)

    def work():
        result = benchmark(args.data, args.repeat, args.fixed)
        probabilities = result.pop("probabilities")
        if args.compare:
            result["max_abs_probability_difference"] = compare(args.compare,
                                                               probabilities)
        return result

    return run_main("bench_sklearn_gpc.py", args.data, work)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
