#!/usr/bin/python3
"""Write tests/data/wilcoxon_fixture.json: SciPy reference values for the
C++ Wilcoxon signed-rank test and Student-t quantiles.

    /usr/bin/python3 tests/reference/make_stats_reference.py

Content (deterministic, numpy RandomState(20111)):

* ``cases``: paired differences ``d`` with
  ``scipy.stats.wilcoxon(d, zero_method="wilcox", alternative="two-sided")``.
  ``method`` is "exact" when there are no ties and no zeros, otherwise
  "approx" with ``correction=False`` (zeros dropped, tie-corrected
  variance, normal approximation).  Each case stores ``n`` (all
  differences), ``n_nonzero``, ``statistic`` (min(W+, W-)), ``w_plus``
  (sum of positive ranks), ``pvalue`` and, for "approx", ``correction``
  and ``zstatistic``.
* ``t975``: ``scipy.stats.t.ppf(0.975, df)`` as a list of {"df", "q"}.
"""
import json
import pathlib

import numpy as np
import scipy
from scipy import stats

SEED = 20111
T_DFS = [1, 2, 3, 4, 5, 10, 30, 99]
DATA_DIR = pathlib.Path(__file__).resolve().parents[1] / "data"
OUTPUT = DATA_DIR / "wilcoxon_fixture.json"


def has_ties_or_zeros(d):
    """True if some |d| repeat or some d is zero."""
    magnitudes = np.abs(d)
    return len(np.unique(magnitudes)) < len(d) or bool(np.any(d == 0))


def continuous_differences(rng, n, shift):
    """n normal differences with mean shift (no ties, no zeros)."""
    d = rng.normal(shift, 1.0, size=n)
    assert not has_ties_or_zeros(d)
    return d


def tied_differences(rng):
    """15 differences on a 0.5 grid: several tied |d| and exactly one zero."""
    d = np.round(2.0 * rng.normal(0.4, 1.0, size=14)) / 2.0
    d[d == 0] = 1.5
    d = np.append(d, 0.0)
    assert has_ties_or_zeros(d) and np.sum(d == 0) == 1
    return d


def wilcoxon_case(name, d):
    """Run SciPy's two-sided Wilcoxon test on d with the fixture's rules."""
    method = "approx" if has_ties_or_zeros(d) else "exact"
    options = {"zero_method": "wilcox", "method": method}
    if method == "approx":
        options["correction"] = False
    two_sided = stats.wilcoxon(d, alternative="two-sided", **options)
    greater = stats.wilcoxon(d, alternative="greater", **options)
    case = {
        "name": name,
        "d": d.tolist(),
        "n": len(d),
        "n_nonzero": int(np.sum(d != 0)),
        "zero_method": "wilcox",
        "alternative": "two-sided",
        "method": method,
        "statistic": float(two_sided.statistic),
        "w_plus": float(greater.statistic),
        "pvalue": float(two_sided.pvalue),
    }
    if method == "approx":
        case["correction"] = False
        case["zstatistic"] = float(two_sided.zstatistic)
    return case


def build_fixture():
    """Assemble Wilcoxon cases and t quantiles."""
    rng = np.random.RandomState(SEED)
    cases = [
        wilcoxon_case("n12_exact", continuous_differences(rng, 12, 0.5)),
        wilcoxon_case("n30_exact", continuous_differences(rng, 30, 0.3)),
        wilcoxon_case("n15_ties_zero_approx", tied_differences(rng)),
    ]
    t975 = [{"df": df, "q": float(stats.t.ppf(0.975, df))} for df in T_DFS]
    return {"scipy_version": scipy.__version__, "cases": cases, "t975": t975}


def main():
    """Write the fixture file."""
    OUTPUT.parent.mkdir(parents=True, exist_ok=True)
    OUTPUT.write_text(json.dumps(build_fixture(), indent=1) + "\n")
    print(f"wrote {OUTPUT}")


if __name__ == "__main__":
    main()
