#!/usr/bin/env python3
"""Reference values for tests/segment/graph_cut_test.cpp: maximum s-t flows of seeded random
directed graphs with integer capacities, by SciPy's csgraph.maximum_flow (run with
/usr/bin/python3 from the repository root)."""
import json
import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import maximum_flow

rng = np.random.default_rng(2011)
cases = []
for n, m in [(6, 12), (20, 70), (50, 250)]:
    seen = set()
    edges = []
    while len(edges) < m:
        a, b = rng.integers(0, n, size=2).tolist()
        if a == b or (a, b) in seen:
            continue
        seen.add((a, b))
        edges.append((a, b, int(rng.integers(1, 20))))
    g = csr_matrix(([e[2] for e in edges], ([e[0] for e in edges], [e[1] for e in edges])),
                   shape=(n, n), dtype=np.int32)
    value = int(maximum_flow(g, 0, n - 1).flow_value)
    cases.append({"nodes": n, "source": 0, "sink": n - 1,
                  "edges": [list(e) for e in edges], "max_flow": value})
with open("tests/data/maxflow_fixture.json", "w") as f:
    json.dump({"made_by": "tests/reference/make_maxflow_reference.py (SciPy csgraph.maximum_flow)",
               "cases": cases}, f, indent=1)
