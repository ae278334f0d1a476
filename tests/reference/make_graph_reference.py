#!/usr/bin/env python3
"""Reference values for tests/explore/graphs_test.cpp: minimum spanning trees and shortest
paths of seeded random weighted graphs, by SciPy's csgraph (run with /usr/bin/python3)."""
import json
import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import minimum_spanning_tree, shortest_path, connected_components

rng = np.random.default_rng(2011)
cases = []
for n, m in [(8, 14), (30, 80), (60, 90)]:
    edges = []
    seen = set()
    while len(edges) < m:
        a, b = sorted(rng.integers(0, n, size=2).tolist())
        if a == b or (a, b) in seen:
            continue
        seen.add((a, b))
        edges.append((a, b, float(np.round(rng.uniform(0.1, 5.0), 6))))
    rows = [e[0] for e in edges]
    cols = [e[1] for e in edges]
    w = [e[2] for e in edges]
    g = coo_matrix((w, (rows, cols)), shape=(n, n)).tocsr()
    sym = g + g.T
    # The MST of the component of vertex 0 (csgraph's spans every component: restrict first).
    _, labels = connected_components(sym, directed=False)
    comp = np.flatnonzero(labels == labels[0])
    sub = sym[comp][:, comp]
    mst_weight = float(minimum_spanning_tree(sub).sum())
    dist = shortest_path(sym, method="D", directed=False, indices=0)
    cases.append({"vertices": n, "edges": [[a, b, wt] for a, b, wt in edges],
                  "mst_weight_from_0": mst_weight, "mst_vertices_from_0": int(comp.size),
                  "distance_from_0": [None if not np.isfinite(d) else float(d) for d in dist]})
with open("tests/data/graph_fixture.json", "w") as f:
    json.dump({"made_by": "tests/reference/make_graph_reference.py (SciPy csgraph)", "cases": cases}, f, indent=1)
