#!/usr/bin/python3
"""Open3D as the peer of tabletop's ICP and Poisson benchmarks (scripts/bench).

Usage::

    /usr/bin/python3 scripts/bench_open3d.py icp DATA [--repeat N]
    /usr/bin/python3 scripts/bench_open3d.py poisson DATA [--repeat N]

icp: DATA is tabletop_bench_registration --export-data (lines "model x y
z", "target x y z", "initial" + 16 numbers, the model -> data pose).
Point-to-point ICP of the target points (source) to the model (Open3D's
KD-tree side), from the inverse of the initial pose, every point paired
(correspondence distance 10 m, as tabletop pairs every point), at most 100
iterations, stopping when the RMSE changes by less than 1e-9 m (tabletop:
the MSE by less than 1e-6 of itself, about 1e-9 m of a 2 mm RMSE).

poisson: DATA is tabletop_bench_shape --export-data ("x y z nx ny nz"
lines). Screened Poisson at depth 7 (scale 1.1, one thread).

Prints one JSON object: the best CPU time (time.process_time()) and wall
time of N repetitions of the timed call, and its result (icp: the RMSE and
the model -> data pose; poisson: vertices and faces). Bad input: one line on
stderr, exit status 2. Set OMP_NUM_THREADS=1 for one thread (scripts/bench
does).
"""
import argparse
import sys

import numpy as np
import open3d as o3d

from peer_common import InputError, run_main, timed


def read_icp(path):
    """(model points, target points, 4 x 4 initial pose) of an ICP export."""
    model, target, initial = [], [], None
    with open(path, encoding="utf-8") as stream:
        for number, line in enumerate(stream, start=1):
            fields = line.split()
            if not fields:
                continue
            try:
                values = [float(v) for v in fields[1:]]
            except ValueError:
                raise InputError(f"line {number}: not a number") from None
            if fields[0] in ("model", "target") and len(values) == 3:
                (model if fields[0] == "model" else target).append(values)
            elif fields[0] == "initial" and len(values) == 16:
                initial = np.array(values).reshape(4, 4)
            else:
                raise InputError(f"line {number}: expected 'model|target x y z' "
                                 "or 'initial' and 16 numbers")
    if not model or not target or initial is None:
        raise InputError("needs model and target points and an initial pose")
    return np.array(model), np.array(target), initial


def cloud(points, normals=None):
    """An Open3D point cloud."""
    pcd = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(points))
    if normals is not None:
        pcd.normals = o3d.utility.Vector3dVector(normals)
    return pcd


def icp(path, repeat):
    """Open3D point-to-point ICP on the exported problem."""
    model, target, initial = read_icp(path)
    source, dest = cloud(target), cloud(model)
    criteria = o3d.pipelines.registration.ICPConvergenceCriteria(
        relative_fitness=1e-9, relative_rmse=1e-9, max_iteration=100)
    estimation = o3d.pipelines.registration.TransformationEstimationPointToPoint()

    def call():
        return o3d.pipelines.registration.registration_icp(
            source, dest, 10.0, np.linalg.inv(initial), estimation, criteria)

    result, cpu, wall = timed(call, repeat)
    pose = np.linalg.inv(np.asarray(result.transformation))  # model -> data
    return {"impl": "Open3D", "version": o3d.__version__, "cpu_s": cpu,
            "wall_s": wall, "rmse_mm": 1000 * result.inlier_rmse,
            "fitness": result.fitness, "pose": pose.tolist()}


def poisson(path, repeat):
    """Open3D screened Poisson (depth 7) on the exported oriented points."""
    try:
        data = np.loadtxt(path, ndmin=2)
    except ValueError as error:
        raise InputError(str(error)) from None
    if data.shape[1] != 6 or len(data) == 0:
        raise InputError("expected lines 'x y z nx ny nz'")
    pcd = cloud(data[:, :3], data[:, 3:])

    def call():
        return o3d.geometry.TriangleMesh.create_from_point_cloud_poisson(
            pcd, depth=7, scale=1.1, linear_fit=False, n_threads=1)

    (mesh, _), cpu, wall = timed(call, repeat)
    return {"impl": "Open3D", "version": o3d.__version__, "cpu_s": cpu,
            "wall_s": wall, "points": len(data),
            "vertices": len(mesh.vertices), "faces": len(mesh.triangles)}


def main(argv):
    """Entry point; returns the exit status."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("task", choices=("icp", "poisson"))
    parser.add_argument("data")
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args(argv)
    if args.repeat < 1:
        parser.error("--repeat must be at least 1")
    task = icp if args.task == "icp" else poisson
    return run_main("bench_open3d.py", args.data,
                    lambda: task(args.data, args.repeat))


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
