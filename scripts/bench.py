#!/usr/bin/python3
"""tabletop against its peers on identical inputs, one thread each, interleaved.

Usage::

    /usr/bin/python3 scripts/bench.py --build BUILD_DIR --out DIR [--repeat N]
                                      [--only NAME[,NAME...]]

Each comparison runs tabletop's Google Benchmark program and the peer's
script alternately, N times (default 3), every process with one BLAS/OpenMP
thread.  The time compared is the CPU time of the timed region that each
side reports itself (the benchmark's cpu_time; the peer's
time.process_time() around the same work), so that other work on a busy
machine does not count; wall times and the load average (before and after
each run) are recorded beside it.  Writes DIR/bench.json (every repetition)
and DIR/bench.md (medians, the ratio peer / tabletop, and whether the two
results agree).  A comparison whose peer is not installed is reported as
skipped with the reason.  Exit status 2 on bad arguments or a failed run.
"""
import argparse
import ctypes
import ctypes.util
import datetime
import json
import os
import platform
import re
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ONE_THREAD = {"OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1",
              "MKL_NUM_THREADS": "1"}


class BenchError(Exception):
    """A run that failed or printed no result."""


def run(cmd):
    """Runs cmd with one thread; returns (stdout, wall seconds, load before,
    load after)."""
    env = dict(os.environ, **ONE_THREAD)
    load0 = os.getloadavg()[0]
    start = datetime.datetime.now()
    proc = subprocess.run(cmd, env=env, capture_output=True, text=True,
                          check=False)
    wall = (datetime.datetime.now() - start).total_seconds()
    if proc.returncode != 0:
        tail = (proc.stderr or proc.stdout).strip().splitlines()[-1:]
        raise BenchError(f"{' '.join(cmd)}: exit {proc.returncode}: "
                         f"{tail[0] if tail else ''}")
    return proc.stdout, wall, load0, os.getloadavg()[0]


def google_benchmark(binary, name, work, extra=()):
    """One run of a Google Benchmark filter; returns the benchmark's JSON
    entry (cpu_time and real_time in seconds) and its process wall time."""
    out = os.path.join(work, "gb.json")
    _, wall, l0, l1 = run([binary, f"--benchmark_filter=^{name}$",
                           "--benchmark_format=json",
                           f"--benchmark_out={out}", *extra])
    with open(out, encoding="utf-8") as stream:
        entries = [b for b in json.load(stream)["benchmarks"]
                   if b.get("run_type", "iteration") == "iteration"]
    if not entries:
        raise BenchError(f"{binary}: no benchmark matches {name}")
    b = entries[0]
    scale = {"s": 1.0, "ms": 1e-3, "us": 1e-6, "ns": 1e-9}[b["time_unit"]]
    b["cpu_s"] = b["cpu_time"] * scale
    b["wall_s"] = b["real_time"] * scale
    return b, wall, (l0, l1)


def exported(binary, work, filename):
    """The benchmark's input as its --export-data writes it (once per run)."""
    path = os.path.join(work, filename)
    if not os.path.exists(path):
        run([binary, f"--export-data={path}", "--benchmark_filter=NONE"])
    return path


def peer_script(script, *args):
    """The command line of one of scripts/'s peer scripts."""
    return ["/usr/bin/python3", os.path.join(HERE, script), *args]


def ours_from(binary, name, work, result_keys, extra=()):
    """One run of tabletop's side: CPU and wall time of the benchmark, the
    counters named in result_keys as its result, and, where the benchmark
    reports where its time goes (cpu_<part>_s counters, rates), that
    breakdown with the time outside those parts."""
    b, wall, load = google_benchmark(binary, name, work, extra)
    breakdown = {k: v for k, v in b.items()
                 if k.startswith(("cpu_", "gflops_", "mentries"))
                 and k not in ("cpu_time", "cpu_s")}
    parts = [v for k, v in breakdown.items()
             if k.startswith("cpu_") and k.endswith("_s")]
    if parts:  # Ceres, the benchmark's own bookkeeping
        breakdown["cpu_outside_these_parts_s"] = b["cpu_s"] - sum(parts)
    return {"cpu_s": b["cpu_s"], "wall_s": b["wall_s"], "process_wall_s": wall,
            "load": load, "result": {k: b[k] for k in result_keys},
            "breakdown": breakdown}


def peer_from(cmd, prefix, result_keys, cpu_key="cpu_s", wall_key="wall_s"):
    """One run of a peer script printing one JSON object: its CPU and wall
    time and the fields named in result_keys as its result."""
    out, wall, l0, l1 = run(cmd)
    s = json.loads(out)
    return {"cpu_s": s[cpu_key], "wall_s": s[wall_key], "process_wall_s": wall,
            "load": (l0, l1), "result": {k: s.get(k) for k in result_keys},
            "version": f"{prefix} {s['version']}"}


def gpc_comparison(build, work, fixed):
    """tabletop's Laplace GPC against scikit-learn's on the same 1000 cells,
    70 x 70 grid and start."""
    binary = os.path.join(build, "tabletop_bench_gpc")
    data = exported(binary, work, "gpc.csv")
    name = ("BM_GpcFitPredictLogisticFixed/iterations:5" if fixed
            else "BM_GpcFitPredictLogistic/iterations:3")
    predictions = os.path.join(work, "gpc-predictions.txt")
    peer_cmd = peer_script("bench_sklearn_gpc.py", data, "--compare",
                           predictions, *(["--fixed"] if fixed else []))

    def ours():
        return ours_from(binary, name, work,
                         ("auc", "ell", "sf", "lml", "evaluations", "factorizations",
                          "inverses"),
                         [f"--predictions-out={predictions}"])

    def peer():
        r = peer_from(peer_cmd, "scikit-learn",
                      ("auc", "lml", "learned", "max_abs_probability_difference",
                       "work"),
                      "total_cpu_s", "total_s")
        r["result"].update(r["result"].pop("learned"))  # ell, sf
        return r

    def agree(a, b):
        # The AUC to 1e-6, or where near-tied cells make the ranking depend on
        # rounding (at fixed hyperparameters 239 cells lie within 1e-6 of 0.5),
        # every probability to 1e-9; and the same optimum.
        auc = abs(a["auc"] - b["auc"]) <= 1e-6
        probs = b["max_abs_probability_difference"] <= 1e-9
        opt = all(abs(a[k] - b[k]) <= 1e-3 * abs(b[k]) for k in ("ell", "sf"))
        return (auc or probs) and opt, (f"AUC {a['auc']:.6f} / {b['auc']:.6f}, "
                             f"ell {a['ell']:.4f} / {b['ell']:.4f}, "
                             f"sf {a['sf']:.4f} / {b['sf']:.4f}, probabilities "
                             f"within {b['max_abs_probability_difference']:.1e}")

    def work_done(a, b):
        # The O(n^3) steps of each side's fit + predict (the last repetition):
        # what the ratio is made of, as both sides run them at OpenBLAS's rate.
        # Where the peer's steps could not be counted (its internals named
        # otherwise), its column says so.
        w = b.get("work") or {}
        theirs = {k: w.get(k, "not counted")
                  for k in ("evaluations", "factorizations", "solves_n_rhs")}
        rows = [("evaluations of the likelihood with its gradient",
                 f"{a['evaluations']:.0f}", f"{theirs['evaluations']}"),
                ("Cholesky factorisations of B = I + W^1/2 K W^1/2 (n x n)",
                 f"{a['factorizations']:.0f}", f"{theirs['factorizations']}")]
        if a["inverses"] or w.get("solves_n_rhs"):
            rows.append(("the gradients' O(n^3) step",
                         f"{a['inverses']:.0f} inverses of B (potri, 2n^3/3 flops each)",
                         f"{theirs['solves_n_rhs']} solves with n right-hand sides "
                         "(2n^3 flops each)"))
        return rows

    what = "fixed" if fixed else "learned"
    return {"name": f"gpc-{what}", "work": work_done,
            "task": f"GP classification, hyperparameters {what}: fit on 1000 "
                    "cells + predict 4,900 (SE, logistic)",
            "peer": "scikit-learn GaussianProcessClassifier",
            "target": 8.0 if fixed else 10.0,
            "ours": ours, "theirs": peer, "agree": agree,
            "needs": ["sklearn"]}


def icp_comparison(build, work):
    """tabletop's plain ICP against Open3D's point-to-point ICP, the same
    1000 points to the same 2000-point model from the same pose."""
    binary = os.path.join(build, "tabletop_bench_registration")
    data = exported(binary, work, "icp.txt")
    pose_keys = [f"pose{r}{c}" for r in range(3) for c in range(4)]

    def ours():
        o = ours_from(binary, "BM_IcpIncludingIndex", work,
                      ["rmse_mm", "iterations", *pose_keys])
        flat = [o["result"].pop(k) for k in pose_keys]
        o["result"]["pose"] = [flat[4 * r:4 * r + 4] for r in range(3)]
        return o

    def peer():
        return peer_from(peer_script("bench_open3d.py", "icp", data), "Open3D",
                         ("rmse_mm", "pose"))

    def agree(a, b):
        rmse = abs(a["rmse_mm"] - b["rmse_mm"]) <= 1e-3 * b["rmse_mm"]
        shift = max(abs(a["pose"][r][3] - b["pose"][r][3]) for r in range(3))
        turn = max(abs(a["pose"][r][c] - b["pose"][r][c])
                   for r in range(3) for c in range(3))
        return rmse and shift < 1e-5 and turn < 1e-4, (
            f"RMSE {a['rmse_mm']:.5f} / {b['rmse_mm']:.5f} mm, poses within "
            f"{1000 * shift:.2g} mm and {turn:.2g} (rotation entries); "
            f"tabletop: {a['iterations']:.0f} iterations")

    return {"name": "icp", "peer": "Open3D registration_icp",
            "task": "point-to-point ICP, 1000 points to a 2000-point model "
                    "(k-d tree built inside)",
            "target": 1.0, "ours": ours, "theirs": peer, "agree": agree,
            "needs": ["open3d"]}


def poisson_comparison(build, work):
    """PCL's Poisson (tabletop's) against Open3D's, depth 7, the same oriented
    points (a completed tea box)."""
    binary = os.path.join(build, "tabletop_bench_shape")
    data = exported(binary, work, "poisson.txt")
    name = "BM_PoissonDepth7/object\\(0=box,1=mug\\):0/min_time:2.000"

    def ours():
        return ours_from(binary, name, work, ("faces", "points"))

    def peer():
        return peer_from(peer_script("bench_open3d.py", "poisson", data),
                         "Open3D", ("faces", "points"))

    def agree(a, b):
        # Two implementations of screened Poisson (PCL's of PoissonRecon 6,
        # Open3D's of a later one; PCL's B-splines of degree 2, the only one
        # it runs, Open3D's elements of degree 1): the same input, comparable
        # meshes, not the same bits.
        return a["points"] == b["points"], (
            f"same {a['points']:.0f} points; faces {a['faces']:.0f} / "
            f"{b['faces']:.0f} (different implementations)")

    return {"name": "poisson", "peer": "Open3D create_from_point_cloud_poisson",
            "task": "screened Poisson, depth 7, 11,908 oriented points",
            "target": 1.0, "ours": ours, "theirs": peer, "agree": agree,
            "needs": ["open3d"]}


def griddata_comparison(build, work, natural):
    """tabletop's nearest / natural-neighbour height map against scipy's
    griddata (nearest / linear) on the same 500 x 500 map."""
    binary = os.path.join(build, "tabletop_bench_height")
    data = exported(binary, work, "heights.txt")
    name = ("BM_InterpolateWholeMap500/natural:" + ("1" if natural else "0")
            + "/iterations:1")
    method = "linear" if natural else "nearest"

    def ours():
        return ours_from(binary, name, work, ("coverage", "value_sum"))

    def peer():
        return peer_from(peer_script("bench_scipy_griddata.py", data, method),
                         "scipy",
                         ("coverage", "value_sum", "tied_queries",
                          "value_sum_lowest_index"))

    def agree(a, b):
        detail = (f"coverage {a['coverage']:.4f} / {b['coverage']:.4f}, "
                  f"sum of heights {a['value_sum']:.6g} / {b['value_sum']:.6g}")
        if natural:
            return True, detail + " (natural neighbour vs linear: different methods)"
        # Equidistant sites are common on a lattice: scipy picks any of them,
        # tabletop the lowest site index. Under tabletop's rule the sums agree.
        lowest = b["value_sum_lowest_index"]
        same = abs(a["value_sum"] - lowest) <= 1e-9 * abs(lowest)
        return same and a["coverage"] == b["coverage"], (
            detail + f"; {b['tied_queries']} queries have tied nearest sites, "
            f"with ties to the lowest index scipy's sum is {lowest:.6g}")

    return {"name": "heightmap-" + ("natural" if natural else "nearest"),
            "peer": f"scipy griddata ({method})",
            "task": "the whole 500 x 500 map from its observed cells by "
                    + ("natural-neighbour" if natural else "nearest-neighbour")
                    + " interpolation",
            "target": 1.0, "ours": ours, "theirs": peer, "agree": agree,
            "needs": ["scipy"]}


COMPARISONS = {
    "gpc-learned": lambda build, work: gpc_comparison(build, work, False),
    "gpc-fixed": lambda build, work: gpc_comparison(build, work, True),
    "icp": icp_comparison,
    "poisson": poisson_comparison,
    "heightmap-nearest": lambda build, work: griddata_comparison(build, work, False),
    "heightmap-natural": lambda build, work: griddata_comparison(build, work, True),
}


def missing_modules(names):
    """The Python modules among names that /usr/bin/python3 cannot import."""
    missing = []
    for name in names:
        proc = subprocess.run(["/usr/bin/python3", "-c", f"import {name}"],
                              capture_output=True, check=False)
        if proc.returncode != 0:
            missing.append(name)
    return missing


def measure(comparison, repeat):
    """Interleaved repetitions: ours, theirs, ours, theirs, ..."""
    rows = {"ours": [], "theirs": []}
    for _ in range(repeat):
        rows["ours"].append(comparison["ours"]())
        rows["theirs"].append(comparison["theirs"]())
    return rows


def summarise(comparison, rows):
    """Medians, the ratio and agreement of one comparison."""
    ours = statistics.median(r["cpu_s"] for r in rows["ours"])
    theirs = statistics.median(r["cpu_s"] for r in rows["theirs"])
    ok, detail = comparison["agree"](rows["ours"][-1]["result"],
                                     rows["theirs"][-1]["result"])
    loads = [x for side in rows.values() for r in side for x in r["load"]]
    return {"name": comparison["name"], "task": comparison["task"],
            "peer": rows["theirs"][-1].get("version", comparison["peer"]),
            "ours_cpu_s": ours, "theirs_cpu_s": theirs,
            "ours_wall_s": statistics.median(r["wall_s"] for r in rows["ours"]),
            "theirs_wall_s": statistics.median(r["wall_s"]
                                               for r in rows["theirs"]),
            "ratio": theirs / ours, "target": comparison.get("target"),
            "agree": ok, "agreement": detail,
            "load_min": min(loads), "load_max": max(loads),
            "work": comparison.get("work", lambda a, b: None)(
                rows["ours"][-1]["result"], rows["theirs"][-1]["result"])}


def cpu_description():
    """The processor as /proc/cpuinfo names it, with its family and model
    (virtual machines often hide the model name) and its vector extensions:
    the same program's time differs between machines by these."""
    fields = {}
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as stream:
            for line in stream:
                if not line.strip():
                    break  # the first processor only
                key, _, value = line.partition(":")
                fields[key.strip()] = value.strip()
    except OSError:
        pass
    flags = fields.get("flags", "").split()
    return {"model_name": fields.get("model name", platform.processor()),
            "family": fields.get("cpu family", ""),
            "model": fields.get("model", ""),
            "vector_extensions": [f for f in ("avx", "avx2", "fma", "avx512f")
                                  if f in flags]}


CORENAME = ("import ctypes, ctypes.util, sys\n"
            "lib = ctypes.CDLL(sys.argv[1])\n"
            "lib.openblas_get_corename.restype = ctypes.c_char_p\n"
            "print(lib.openblas_get_corename().decode())")


def openblas_description():
    """OpenBLAS's version and the kernels it chooses for this processor (as
    loaded here; blas_libraries says which library each side loads). Where
    OPENBLAS_CORETYPE sets them, also the kernels OpenBLAS would choose
    itself (asked in a process without the variable)."""
    name = ctypes.util.find_library("openblas") or "libopenblas.so.0"
    try:
        lib = ctypes.CDLL(name)
        lib.openblas_get_config.restype = ctypes.c_char_p
        lib.openblas_get_corename.restype = ctypes.c_char_p
        d = {"config": lib.openblas_get_config().decode(),
             "core": lib.openblas_get_corename().decode()}
    except (OSError, AttributeError):
        return {"config": f"not found ({name})", "core": ""}
    forced = os.environ.get("OPENBLAS_CORETYPE")
    if forced is not None:
        env = {k: v for k, v in os.environ.items() if k != "OPENBLAS_CORETYPE"}
        detected = subprocess.run([sys.executable, "-c", CORENAME, name], env=env,
                                  capture_output=True, text=True, check=False)
        d["coretype_env"] = forced
        d["core_detected"] = detected.stdout.strip() or "unknown"
    return d


BLAS_LIBRARY = re.compile(r"/lib[^ ]*/lib(open)?(blas|lapack)[^/ ]*\.so[^/ ]*$")
PEER_BLAS = ("import numpy\ntry:\n    import scipy.linalg\nexcept ImportError:\n"
             "    pass\nfor line in open('/proc/self/maps'):\n"
             "    print(line.split()[-1])")


def blas_libraries(build):
    """The BLAS and LAPACK libraries each side loads, resolved through
    Debian's alternatives: tabletop's (ldd of its benchmark) and NumPy's and
    SciPy's (mapped into a Python process that imports them)."""
    def system_libraries(cmd, paths_of):
        try:
            out = subprocess.run(cmd, capture_output=True, text=True,
                                 check=False).stdout
        except OSError:
            return []
        return sorted({os.path.realpath(p) for p in paths_of(out)
                       if BLAS_LIBRARY.search(p)})
    return {"tabletop": system_libraries(
                ["ldd", os.path.join(build, "tabletop_bench_gpc")],
                lambda out: (line.split("=>")[-1].split("(")[0].strip()
                             for line in out.splitlines() if "=>" in line)),
            "peers": system_libraries(["/usr/bin/python3", "-c", PEER_BLAS],
                                      str.split)}


def machine_line(meta):
    """bench.md's description of the machine."""
    cpu, blas = meta["cpu"], meta["openblas"]
    extensions = " ".join(cpu["vector_extensions"]) or "none of avx, avx2, fma"
    if "avx512f" not in cpu["vector_extensions"]:
        extensions += " (no avx512f)"
    return (f"Machine: {cpu['model_name']} (family {cpu['family']}, model "
            f"{cpu['model']}), {meta['machine']}, {meta['cpus']} CPUs, "
            f"vector extensions {extensions}; {blas['config']}, kernels "
            f"'{blas['core']}'{coretype_note(blas)}.")


def coretype_note(blas):
    """Where OPENBLAS_CORETYPE chose the kernels: what it says, and what
    OpenBLAS would have chosen (both sides run with the same environment)."""
    if "coretype_env" not in blas:
        return ""
    return (f" (set by OPENBLAS_CORETYPE={blas['coretype_env']} in the "
            f"environment, for both sides; OpenBLAS's own choice here: "
            f"'{blas['core_detected']}')")


def libraries_line(meta):
    """bench.md's BLAS and LAPACK libraries of both sides."""
    libs = meta["blas_libraries"]
    if not (libs["tabletop"] and libs["peers"]):
        same = "unknown: a side's libraries were not found"
    elif libs["tabletop"] == libs["peers"]:
        same = "the same"
    else:
        same = "NOT the same: the comparison is not like for like"
    return (f"BLAS and LAPACK ({same}): tabletop "
            f"{', '.join(libs['tabletop']) or 'none found'}; NumPy and SciPy "
            f"{', '.join(libs['peers']) or 'none found'}.")


def build_state(build):
    """The commit the benchmark programs were built from, as the build recorded it
    (generated/git_state.h, written by cmake/git_state.cmake at every build)."""
    path = os.path.join(build, "generated", "git_state.h")
    try:
        with open(path, encoding="utf-8") as stream:
            text = stream.read()
    except OSError:
        return {"commit": "", "dirty": None}
    commit = re.search(r'TABLETOP_GIT_COMMIT "([0-9a-f]*)"', text)
    dirty = re.search(r"TABLETOP_GIT_DIRTY (true|false)", text)
    return {"commit": commit.group(1) if commit else "",
            "dirty": dirty.group(1) == "true" if dirty else None}


def build_line(meta):
    """bench.md's line naming the commit of the programs measured."""
    b = meta["build"]
    if not b["commit"]:
        return "Built from: unknown (no git state in the build directory)."
    return (f"Built from: commit {b['commit'][:12]}"
            f"{' with uncommitted changes' if b['dirty'] else ''}.")


def markdown(summary, meta):
    """bench.md."""
    lines = [f"# tabletop against its peers ({meta['date']})", "",
             machine_line(meta), "", build_line(meta), "", libraries_line(meta), "",
             f"One thread per process; {meta['repeat']} interleaved "
             "repetitions; median "
             "CPU time of the timed region (wall time beside it); ratio = "
             "peer CPU / tabletop CPU (above 1: tabletop is faster).", "",
             "| comparison | peer | tabletop CPU [s] | peer CPU [s] | ratio "
             "| target | tabletop wall [s] | peer wall [s] | same result | "
             "load (1 min) |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for s in summary:
        if "skipped" in s:
            lines.append(f"| {s['name']} | {s['peer']} | | | | | | | "
                         f"skipped: {s['skipped']} | |")
            continue
        target = f">= {s['target']:g}x" if s.get("target") else ""
        met = "" if not s.get("target") else (
            " (met)" if s["ratio"] >= s["target"] else " (not met)")
        lines.append(
            f"| {s['name']} | {s['peer']} | {s['ours_cpu_s']:.3f} | "
            f"{s['theirs_cpu_s']:.3f} | {s['ratio']:.2f}x{met} | {target} | "
            f"{s['ours_wall_s']:.3f} | {s['theirs_wall_s']:.3f} | "
            f"{'yes' if s['agree'] else 'NO'}: {s['agreement']} | "
            f"{s['load_min']:.1f}-{s['load_max']:.1f} |")
    lines.append("")
    for s in summary:
        if s.get("breakdown"):
            lines += [f"## {s['name']}: where tabletop's time goes (last "
                      "repetition, thread CPU seconds and rates)", "",
                      "| part | value |", "|---|---|"]
            lines += [f"| {k} | {v:.4g} |" for k, v in s["breakdown"].items()]
            lines.append("")
        if s.get("work"):
            lines += [f"## {s['name']}: the work each side does (last repetition, "
                      "fit and predict)", "",
                      f"| step | tabletop | {s['peer']} |", "|---|---|---|"]
            lines += [f"| {step} | {ours} | {theirs} |" for step, ours, theirs in s["work"]]
            lines.append("")
    return "\n".join(lines)


def parse_args(argv):
    """Command-line arguments."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", required=True, help="tabletop build folder")
    parser.add_argument("--out", required=True, help="output folder")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--only", default="",
                        help="comma-separated comparisons (default: all of "
                        + ", ".join(COMPARISONS) + ")")
    args = parser.parse_args(argv)
    if args.repeat < 1:
        parser.error(f"--repeat must be at least 1, got {args.repeat}")
    names = [n for n in args.only.split(",") if n] or list(COMPARISONS)
    unknown = [n for n in names if n not in COMPARISONS]
    if unknown:
        parser.error(f"--only: unknown comparison '{unknown[0]}' (one of: "
                     + ", ".join(COMPARISONS) + ")")
    args.names = names
    return args


def write_atomic(path, text):
    """Writes text to path through a temporary file and a rename."""
    tmp = os.path.join(os.path.dirname(path), "." + os.path.basename(path) + ".tmp")
    with open(tmp, "w", encoding="utf-8") as stream:
        stream.write(text)
    os.replace(tmp, path)


def main(argv):
    """Entry point; returns the exit status."""
    args = parse_args(argv)
    meta = {"date": datetime.datetime.now().isoformat(timespec="seconds"),
            "machine": platform.machine(), "cpus": os.cpu_count(),
            "cpu": cpu_description(), "openblas": openblas_description(),
            "blas_libraries": blas_libraries(args.build),
            "build": build_state(args.build),
            "repeat": args.repeat}
    summary, raw = [], {}
    with tempfile.TemporaryDirectory() as work:
        for name in args.names:
            comparison = COMPARISONS[name](args.build, work)
            missing = missing_modules(comparison.get("needs", []))
            if missing:
                summary.append({"name": name, "peer": comparison["peer"],
                                "skipped": "Python module " + missing[0]
                                + " is not installed (scripts/setup "
                                "--bench installs it)"})
                continue
            print(f"bench: {name} ({args.repeat} x tabletop and "
                  f"{comparison['peer']}, interleaved)", flush=True)
            try:
                rows = measure(comparison, args.repeat)
            except BenchError as error:
                print(f"bench: {name}: {error}", file=sys.stderr)
                return 2
            s = summarise(comparison, rows)
            s["breakdown"] = rows["ours"][-1]["breakdown"]
            summary.append(s)
            raw[name] = rows
            print(f"bench: {name}: tabletop {s['ours_cpu_s']:.3f} s, peer "
                  f"{s['theirs_cpu_s']:.3f} s CPU: {s['ratio']:.2f}x",
                  flush=True)
    os.makedirs(args.out, exist_ok=True)
    write_atomic(os.path.join(args.out, "bench.json"),
                 json.dumps({"meta": meta, "summary": summary, "runs": raw},
                            indent=2, default=list))
    write_atomic(os.path.join(args.out, "bench.md"),
                 markdown(summary, meta) + "\n")
    print(f"bench: wrote {args.out}/bench.md and bench.json")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
