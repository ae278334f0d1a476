#!/usr/bin/python3
"""scipy's griddata as the peer of tabletop's height-map interpolators.

Usage::

    /usr/bin/python3 scripts/bench_scipy_griddata.py DATA METHOD [--repeat N]

DATA is tabletop_bench_height --export-data ("site x y z" lines, the
observed cells of a 500 x 500 fused height map, then "query x y" lines,
every cell). METHOD is nearest (against tabletop's nearest neighbour) or
linear (Delaunay-linear, against tabletop's natural neighbour: the closest
method scipy offers). Prints one JSON object: the best CPU time
(time.process_time()) and wall time of N repetitions of griddata, the
coverage (finite values / queries) and the sum of the finite values (a
checksum against tabletop's). For nearest, also (outside the timed region)
the number of queries with several nearest sites at exactly the same
distance and the sum under tabletop's rule for them (the lowest site index),
which must equal tabletop's sum. Bad input: one line on stderr, exit status 2.
"""
import argparse
import sys

import numpy as np
import scipy
from scipy.interpolate import griddata

from peer_common import InputError, run_main, timed


def read(path):
    """(sites n x 2, values n, queries q x 2)."""
    sites, values, queries = [], [], []
    with open(path, encoding="utf-8") as stream:
        for number, line in enumerate(stream, start=1):
            fields = line.split()
            try:
                if fields[0] == "site" and len(fields) == 4:
                    sites.append((float(fields[1]), float(fields[2])))
                    values.append(float(fields[3]))
                elif fields[0] == "query" and len(fields) == 3:
                    queries.append((float(fields[1]), float(fields[2])))
                else:
                    raise ValueError
            except (ValueError, IndexError):
                raise InputError(f"line {number}: expected 'site x y z' or "
                                 "'query x y'") from None
    if len(sites) < 3 or not queries:
        raise InputError("needs at least 3 sites and one query")
    return np.array(sites), np.array(values), np.array(queries)


def main(argv):
    """Entry point; returns the exit status."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("data")
    parser.add_argument("method", choices=("nearest", "linear"))
    parser.add_argument("--repeat", type=int, default=1)
    args = parser.parse_args(argv)
    if args.repeat < 1:
        parser.error("--repeat must be at least 1")
    return run_main("bench_scipy_griddata.py", args.data,
                    lambda: interpolate(args.data, args.method, args.repeat))


def interpolate(path, method, repeat):
    """griddata on the exported map, timed, with its checksums."""
    sites, values, queries = read(path)
    out, cpu, wall = timed(
        lambda: griddata(sites, values, queries, method=method), repeat)
    finite = np.isfinite(out)
    result = {"impl": "scipy", "version": scipy.__version__, "method": method,
              "cpu_s": cpu, "wall_s": wall, "sites": len(sites),
              "coverage": float(finite.mean()),
              "value_sum": float(out[finite].sum())}
    if method == "nearest":
        result.update(ties_lowest_index(sites, values, queries))
    return result


def ties_lowest_index(sites, values, queries):
    """Queries with tied nearest sites, and the sum of the nearest values
    when ties go to the lowest site index."""
    from scipy.spatial import cKDTree
    dist, index = cKDTree(sites).query(queries, k=8)
    # Exact squared distances, as tabletop compares them.
    d2 = ((sites[index] - queries[:, None, :]) ** 2).sum(axis=2)
    best = d2.min(axis=1, keepdims=True)
    tied = d2 == best
    chosen = np.where(tied, index, len(sites)).min(axis=1)
    return {"tied_queries": int((tied.sum(axis=1) > 1).sum()),
            "value_sum_lowest_index": float(values[chosen].sum())}


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
