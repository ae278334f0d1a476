#!/usr/bin/python3
"""Writes tiny self-made inputs in every format tabletop reads from a user's disk.

    /usr/bin/python3 examples/byod/make_data.py OUT_DIR

OUT_DIR/
  clouds/scene_a.pcd     organised 320 x 240 ascii PCD, sensor frame (x right, y down, z ahead),
                         VIEWPOINT 0 0 0 1 0 0 0, rays that miss everything stored as NaN
  clouds/scene_b.pcd     unorganised ascii PCD (HEIGHT 1, valid points only), in a table
                         ("world") frame, with the sensor position in VIEWPOINT
  meshes/mug.off         closed triangle mesh (cylinder body + half-torus handle), metres, z up
  meshes/carton.ply      closed box (ascii PLY), metres, z up
  jacquard/<obj>/<k>_<obj>_RGB.png, _mask.png, _grasps.txt   two objects, two views each
  cornell/pcd0001r.png, pcd0001cpos.txt                      one Cornell-style photograph

Everything is computed from fixed seeds and written with fixed number formats, so a rerun
writes byte-identical files. Needs numpy only (Debian's /usr/bin/python3 has it).
"""
import math
import os
import struct
import sys
import zlib

import numpy as np

# ----------------------------------------------------------------------------- PNG (8-bit)


def write_png(path, img):
    """8-bit PNG: img is (H, W) uint8 (grey, colour type 0) or (H, W, 3) uint8 (RGB, type 2)."""
    img = np.ascontiguousarray(img, dtype=np.uint8)
    if img.ndim == 2:
        h, w = img.shape
        colour_type, row_bytes = 0, w
    else:
        h, w, c = img.shape
        assert c == 3
        colour_type, row_bytes = 2, 3 * w
    raw = b"".join(b"\x00" + img[y].tobytes() for y in range(h))  # filter 0 on every row
    assert len(raw) == h * (row_bytes + 1)

    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    png = (b"\x89PNG\r\n\x1a\n" +
           chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, colour_type, 0, 0, 0)) +
           chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))
    with open(path, "wb") as f:
        f.write(png)


# ----------------------------------------------------------------------------- table-top clouds
#
# World frame: z up, the table top is z = 0, table centre at the origin, 0.8 m along x and
# 0.6 m along y. The sensor stands in front of the table (negative y), about 0.6 m above it,
# looking at the table's centre. Every pixel's ray is cast against the table rectangle and the
# objects; the nearest hit is the point, so whatever an object hides from the sensor is absent.

TABLE_HALF = (0.40, 0.30)
WIDTH, HEIGHT, FOCAL = 320, 240, 262.5  # a QVGA Kinect-like pinhole (525 px at 640 x 480)
TABLE_LABEL = 1                          # mOSD: 0 invalid, 1-9 table, 10 k + j part j of object k
TABLE_RGB = (176, 132, 88)               # wood


def camera_axes(sensor, target):
    """Columns x (right), y (down), z (ahead) of the optical frame, in world coordinates."""
    z = np.asarray(target, float) - np.asarray(sensor, float)
    z /= np.linalg.norm(z)
    x = np.cross(z, [0.0, 0.0, 1.0])
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    return np.stack([x, y, z], axis=1)  # R_world_from_camera


def quaternion_wxyz(r):
    """Unit quaternion (w, x, y, z) of a rotation matrix (r trace > -1 here)."""
    w = math.sqrt(max(0.0, 1.0 + r[0, 0] + r[1, 1] + r[2, 2])) / 2
    return (w, (r[2, 1] - r[1, 2]) / (4 * w), (r[0, 2] - r[2, 0]) / (4 * w),
            (r[1, 0] - r[0, 1]) / (4 * w))


def hit_table(o, d):
    t = np.full(len(d), np.inf)
    down = d[:, 2] < -1e-12
    tt = np.where(down, -o[2] / np.where(down, d[:, 2], -1.0), np.inf)
    p = o + tt[:, None] * d
    inside = down & (np.abs(p[:, 0]) <= TABLE_HALF[0]) & (np.abs(p[:, 1]) <= TABLE_HALF[1])
    t[inside] = tt[inside]
    n = np.tile([0.0, 0.0, 1.0], (len(d), 1))
    return t, n, np.zeros(len(d), int)


def hit_box(o, d, box):
    """Box standing on the table: centre (cx, cy), yaw, half sides (hx, hy), height h."""
    c, s = math.cos(box["yaw"]), math.sin(box["yaw"])
    rot = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])  # box -> world
    ob = rot.T @ (o - np.array([box["cx"], box["cy"], 0.0]))
    db = d @ rot  # rows: rot.T @ d_i
    lo = np.array([-box["hx"], -box["hy"], 0.0])
    hi = np.array([box["hx"], box["hy"], box["h"]])
    with np.errstate(divide="ignore", invalid="ignore"):
        t1 = (lo - ob) / db
        t2 = (hi - ob) / db
    tmin = np.where(np.isnan(t1), -np.inf, np.minimum(t1, t2))
    tmax = np.where(np.isnan(t1), np.inf, np.maximum(t1, t2))
    # A ray parallel to a slab is inside it (or not) for every t.
    par = db == 0
    outside_par = par & ((ob < lo) | (ob > hi))
    tmin = np.where(par, -np.inf, tmin)
    tmax = np.where(par, np.where(outside_par, -np.inf, np.inf), tmax)
    t_enter = tmin.max(axis=1)
    t_exit = tmax.min(axis=1)
    ok = (t_enter <= t_exit) & (t_enter > 1e-6)
    t = np.where(ok, t_enter, np.inf)
    axis = tmin.argmax(axis=1)
    nb = np.zeros_like(db)
    rows = np.arange(len(d))
    nb[rows, axis] = -np.sign(db[rows, axis])
    part = np.where(axis == 2, 2, 1)  # part 2: the top, part 1: the sides
    return t, nb @ rot.T, part


def hit_cylinder(o, d, cyl):
    """Vertical cylinder standing on the table: centre (cx, cy), radius r, height h."""
    oc = o[:2] - np.array([cyl["cx"], cyl["cy"]])
    dxy = d[:, :2]
    a = (dxy ** 2).sum(axis=1)
    b = 2 * dxy @ oc
    cc = oc @ oc - cyl["r"] ** 2
    disc = b * b - 4 * a * cc
    t = np.full(len(d), np.inf)
    part = np.ones(len(d), int)
    with np.errstate(invalid="ignore", divide="ignore"):
        ts = (-b - np.sqrt(disc)) / (2 * a)
    zs = o[2] + ts * d[:, 2]
    side = (disc >= 0) & (ts > 1e-6) & (zs >= 0) & (zs <= cyl["h"])
    t[side] = ts[side]
    with np.errstate(divide="ignore", invalid="ignore"):
        tt = (cyl["h"] - o[2]) / d[:, 2]
    pt = o[:2] + tt[:, None] * dxy
    top = (d[:, 2] < 0) & (tt > 1e-6) & (((pt - [cyl["cx"], cyl["cy"]]) ** 2).sum(axis=1) <= cyl["r"] ** 2)
    better = top & (tt < t)
    t[better] = tt[better]
    part[better] = 2
    p = o + np.where(np.isfinite(t), t, 0)[:, None] * d
    n = np.zeros_like(d)
    n[:, :2] = (p[:, :2] - [cyl["cx"], cyl["cy"]]) / cyl["r"]
    n[better] = [0.0, 0.0, 1.0]
    return t, n, part


def render_scene(scene, rng):
    """Ray-casts one scene: per pixel (row-major) the world point, label and colour, or NaN."""
    sensor = np.array(scene["sensor"], float)
    r_wc = camera_axes(sensor, scene["target"])
    u, v = np.meshgrid(np.arange(WIDTH), np.arange(HEIGHT))
    dc = np.stack([(u.ravel() - (WIDTH - 1) / 2) / FOCAL, (v.ravel() - (HEIGHT - 1) / 2) / FOCAL,
                   np.ones(WIDTH * HEIGHT)], axis=1)
    dc /= np.linalg.norm(dc, axis=1, keepdims=True)
    dw = dc @ r_wc.T
    best_t, best_n, _ = hit_table(sensor, dw)
    label = np.where(np.isfinite(best_t), TABLE_LABEL, 0)
    base = np.tile(np.array(TABLE_RGB, float), (len(dw), 1))
    for k, obj in enumerate(scene["objects"], start=2):  # mOSD objects are numbered from 2
        t, n, part = (hit_box if obj["kind"] == "box" else hit_cylinder)(sensor, dw, obj)
        closer = t < best_t
        best_t[closer] = t[closer]
        best_n[closer] = n[closer]
        label[closer] = 10 * k + part[closer]
        base[closer] = obj["rgb"]
    valid = np.isfinite(best_t)
    # Kinect-like depth noise along the ray: std 1.5 mm at 1 m, growing with the square of range.
    noisy_t = best_t + rng.normal(0.0, 1.0, len(dw)) * 0.0015 * np.where(valid, best_t, 0) ** 2
    pts = sensor + np.where(valid, noisy_t, np.nan)[:, None] * dw
    light = np.array([0.3, -0.5, 0.8])
    light /= np.linalg.norm(light)
    shade = 0.45 + 0.55 * np.clip(best_n @ light, 0.0, 1.0)
    rgb = np.clip(base * shade[:, None] + rng.normal(0.0, 4.0, (len(dw), 3)), 0, 255)
    rgb = np.where(valid[:, None], np.round(rgb), 0).astype(np.int64)
    return pts, label, rgb, valid, r_wc


def write_pcd(path, pts, label, rgb, width, height, viewpoint):
    """ASCII PCD v0.7: x y z (F4), rgba (U4, packed 0xAARRGGBB), label (U4)."""
    packed = (255 << 24) | (rgb[:, 0] << 16) | (rgb[:, 1] << 8) | rgb[:, 2]
    lines = [
        "# .PCD v0.7 - Point Cloud Data file format (written by examples/byod/make_data.py)",
        "VERSION 0.7", "FIELDS x y z rgba label", "SIZE 4 4 4 4 4", "TYPE F F F U U",
        "COUNT 1 1 1 1 1", f"WIDTH {width}", f"HEIGHT {height}",
        "VIEWPOINT " + " ".join(f"{x:.6f}" for x in viewpoint), f"POINTS {len(pts)}", "DATA ascii"]
    for p, c, l in zip(pts, packed, label):
        if np.isfinite(p).all():
            lines.append(f"{p[0]:.5f} {p[1]:.5f} {p[2]:.5f} {c} {l}")
        else:
            lines.append(f"nan nan nan {c} {l}")
    with open(path, "w", newline="\n") as f:
        f.write("\n".join(lines) + "\n")


SCENES = {
    # A tall box hides the middle of a low, wide box behind it (the low box's two ends are seen),
    # and a can stands to the right.
    "scene_a": {
        "sensor": (0.0, -0.70, 0.60), "target": (0.0, 0.02, 0.0),
        "objects": [
            {"kind": "box", "cx": -0.06, "cy": -0.06, "yaw": 0.25, "hx": 0.05, "hy": 0.035,
             "h": 0.25, "rgb": (200, 40, 40)},
            {"kind": "box", "cx": -0.06, "cy": 0.15, "yaw": 0.0, "hx": 0.13, "hy": 0.04,
             "h": 0.05, "rgb": (40, 80, 200)},
            {"kind": "cylinder", "cx": 0.20, "cy": -0.02, "r": 0.035, "h": 0.12,
             "rgb": (40, 170, 60)},
        ],
    },
    # A tall can in front of a flat box (hidden in part), and a cube turned by 45 degrees standing
    # 9 mm beside the can (a pair that a 2 cm clustering tolerance merges).
    "scene_b": {
        "sensor": (0.08, -0.72, 0.62), "target": (0.0, 0.0, 0.0),
        "objects": [
            {"kind": "cylinder", "cx": 0.02, "cy": -0.04, "r": 0.045, "h": 0.20,
             "rgb": (220, 190, 40)},
            {"kind": "box", "cx": 0.0, "cy": 0.16, "yaw": -0.15, "hx": 0.12, "hy": 0.06,
             "h": 0.035, "rgb": (150, 60, 170)},
            {"kind": "box", "cx": -0.105, "cy": -0.04, "yaw": math.pi / 4, "hx": 0.05,
             "hy": 0.05, "h": 0.10, "rgb": (30, 150, 160)},
        ],
    },
}


def make_clouds(out):
    os.makedirs(os.path.join(out, "clouds"), exist_ok=True)
    # scene_a: organised, in the sensor's optical frame, sensor at the origin.
    rng = np.random.default_rng(11)  # deliberate-seed: the example files are fixed
    pts_w, label, rgb, valid, r_wc = render_scene(SCENES["scene_a"], rng)
    sensor = np.array(SCENES["scene_a"]["sensor"])
    pts_c = (pts_w - sensor) @ r_wc  # rows: R_cw (p - c)
    write_pcd(os.path.join(out, "clouds", "scene_a.pcd"), pts_c, label, rgb, WIDTH, HEIGHT,
              (0, 0, 0, 1, 0, 0, 0))
    # scene_b: unorganised (valid points only), in the world frame; VIEWPOINT holds the sensor's
    # position (read) and orientation (written for completeness; tabletop does not apply it).
    rng = np.random.default_rng(12)  # deliberate-seed: the example files are fixed
    pts_w, label, rgb, valid, r_wc = render_scene(SCENES["scene_b"], rng)
    sensor = SCENES["scene_b"]["sensor"]
    write_pcd(os.path.join(out, "clouds", "scene_b.pcd"), pts_w[valid], label[valid],
              rgb[valid], int(valid.sum()), 1, tuple(sensor) + quaternion_wxyz(r_wc))


# ----------------------------------------------------------------------------- meshes


def cylinder_mesh(radius, height, segments):
    """Closed cylinder on z = 0, faces counter-clockwise seen from outside."""
    v = [(0.0, 0.0, 0.0), (0.0, 0.0, height)]
    for i in range(segments):
        a = 2 * math.pi * i / segments
        v.append((radius * math.cos(a), radius * math.sin(a), 0.0))
        v.append((radius * math.cos(a), radius * math.sin(a), height))
    f = []
    for i in range(segments):
        j = (i + 1) % segments
        b0, t0, b1, t1 = 2 + 2 * i, 3 + 2 * i, 2 + 2 * j, 3 + 2 * j
        f += [(b0, b1, t1), (b0, t1, t0), (0, b1, b0), (1, t0, t1)]
    return v, f


def half_torus_mesh(centre, major, minor, sweep_steps, tube_steps):
    """The outer half (x >= centre x) of a torus in the xz plane, both ends capped: closed."""
    cx, cy, cz = centre
    v, f = [], []
    for i in range(sweep_steps + 1):
        phi = -math.pi / 2 + math.pi * i / sweep_steps  # -90 .. 90 deg about the y axis
        for k in range(tube_steps):
            th = 2 * math.pi * k / tube_steps
            rr = major + minor * math.cos(th)
            v.append((cx + rr * math.cos(phi), cy + minor * math.sin(th), cz + rr * math.sin(phi)))
    ring = lambda i, k: i * tube_steps + (k % tube_steps)
    for i in range(sweep_steps):
        for k in range(tube_steps):
            a, b, c, d = ring(i, k), ring(i + 1, k), ring(i + 1, k + 1), ring(i, k + 1)
            f += [(a, c, b), (a, d, c)]
    for i, outward in ((0, -1), (sweep_steps, 1)):  # end caps: a fan around the tube's centre
        phi = -math.pi / 2 + math.pi * i / sweep_steps
        v.append((cx + major * math.cos(phi), cy, cz + major * math.sin(phi)))
        centre_idx = len(v) - 1
        for k in range(tube_steps):
            a, b = ring(i, k), ring(i, k + 1)
            f.append((centre_idx, a, b) if outward > 0 else (centre_idx, b, a))
    return v, f


def merge(*parts):
    v, f = [], []
    for pv, pf in parts:
        base = len(v)
        v += pv
        f += [tuple(base + i for i in tri) for tri in pf]
    return v, f


def check_closed(v, f, name):
    """Every edge in exactly two faces, once in each direction; positive enclosed volume."""
    directed = {}
    for tri in f:
        for a, b in ((tri[0], tri[1]), (tri[1], tri[2]), (tri[2], tri[0])):
            directed[(a, b)] = directed.get((a, b), 0) + 1
    for (a, b), n in directed.items():
        assert n == 1 and directed.get((b, a)) == 1, f"{name}: edge {a}-{b} is not closed"
    p = np.array(v)
    vol = sum(np.dot(p[a], np.cross(p[b], p[c])) for a, b, c in f) / 6
    assert vol > 0, f"{name}: faces are not outward"
    return vol


def box_mesh(sx, sy, sz):
    v = [(x, y, z) for z in (0.0, sz) for y in (-sy / 2, sy / 2) for x in (-sx / 2, sx / 2)]
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    f = []
    for a, b, c, d in quads:
        f += [(a, b, c), (a, c, d)]
    return v, f


def make_meshes(out):
    os.makedirs(os.path.join(out, "meshes"), exist_ok=True)
    # A mug: a closed body (r 4 cm, 9.5 cm tall) and a closed handle whose capped ends sit
    # inside the body wall (two closed shells; only triangles, no other checks apply).
    body = cylinder_mesh(0.04, 0.095, 48)
    handle = half_torus_mesh((0.030, 0.0, 0.05), 0.028, 0.007, 16, 12)
    check_closed(*body, "mug body")
    check_closed(*handle, "mug handle")
    v, f = merge(body, handle)
    with open(os.path.join(out, "meshes", "mug.off"), "w", newline="\n") as fh:
        fh.write(f"OFF\n{len(v)} {len(f)} 0\n")
        for p in v:
            fh.write(f"{p[0]:.6f} {p[1]:.6f} {p[2]:.6f}\n")
        for a, b, c in f:
            fh.write(f"3 {a} {b} {c}\n")
    # A carton: a closed box 7 x 5 x 12 cm as ASCII PLY.
    v, f = box_mesh(0.07, 0.05, 0.12)
    check_closed(v, f, "carton")
    with open(os.path.join(out, "meshes", "carton.ply"), "w", newline="\n") as fh:
        fh.write("ply\nformat ascii 1.0\ncomment a 7 x 5 x 12 cm carton [m], z up, on z = 0\n"
                 f"element vertex {len(v)}\nproperty float x\nproperty float y\nproperty float z\n"
                 f"element face {len(f)}\nproperty list uchar int vertex_indices\nend_header\n")
        for p in v:
            fh.write(f"{p[0]:.6f} {p[1]:.6f} {p[2]:.6f}\n")
        for a, b, c in f:
            fh.write(f"3 {a} {b} {c}\n")


# ----------------------------------------------------------------------------- grasp images


def rounded_rect(x, y, hx, hy, r):
    """Inside test of a rectangle of half sides hx, hy with corners rounded by r (object coords)."""
    qx = np.maximum(np.abs(x) - (hx - r), 0)
    qy = np.maximum(np.abs(y) - (hy - r), 0)
    return (qx ** 2 + qy ** 2 <= r ** 2) & (np.abs(x) <= hx) & (np.abs(y) <= hy)


def to_object(xs, ys, cx, cy, phi):
    """Pixel coordinates (y down) to object coordinates of a drawing turned by phi about (cx, cy)."""
    c, s = math.cos(phi), math.sin(phi)
    dx, dy = xs - cx, ys - cy
    return c * dx + s * dy, -s * dx + c * dy


def to_image(ox, oy, cx, cy, phi):
    c, s = math.cos(phi), math.sin(phi)
    return cx + c * ox - s * oy, cy + s * ox + c * oy


# Object shapes in object coordinates [px], and grasps as (x, y, angle_deg, opening, jaw) with the
# angle of the opening direction in the same coordinates (y down, so clockwise as displayed).
JACQUARD_OBJECTS = {
    "mug01": {
        "rgb": (200, 70, 50),
        "inside": lambda x, y: rounded_rect(x, y, 45, 60, 10) |
        ((np.hypot(x - 45, y) <= 32) & (np.hypot(x - 45, y) >= 18) & (x >= 45)),
        "grasps": [(0, -35, 0, 110, 20), (0, 0, 0, 110, 24), (0, 35, 0, 110, 20),
                   (62, 0, 0, 36, 16), (62, 0, 10, 36, 24)],
    },
    "bottle02": {
        "rgb": (60, 120, 190),
        "inside": lambda x, y: rounded_rect(x, y, 28, 85, 14) |
        rounded_rect(x, y + 100, 11, 25, 5),
        "grasps": [(0, -20, 0, 76, 20), (0, 20, 0, 76, 20), (0, 50, 0, 76, 24),
                   (0, -105, 0, 36, 14)],
    },
}
JACQUARD_VIEWS = [(160, 165, 0.35), (150, 160, -0.9)]  # centre x, y [px], turn [rad]
JACQUARD_SIZE = 320


def make_jacquard(out):
    rng = np.random.default_rng(21)  # deliberate-seed: the example files are fixed
    ys, xs = np.mgrid[0:JACQUARD_SIZE, 0:JACQUARD_SIZE].astype(float)
    for name, obj in JACQUARD_OBJECTS.items():
        d = os.path.join(out, "jacquard", name)
        os.makedirs(d, exist_ok=True)
        for k, (cx, cy, phi) in enumerate(JACQUARD_VIEWS):
            ox, oy = to_object(xs, ys, cx, cy, phi)
            mask = obj["inside"](ox, oy)
            sx, sy = to_object(xs - 6, ys - 6, cx, cy, phi)  # a soft shadow down and right
            shadow = obj["inside"](sx, sy) & ~mask
            img = np.full((JACQUARD_SIZE, JACQUARD_SIZE, 3), 205.0)
            img[shadow] = 165.0
            shade = 0.8 + 0.2 * (ox - oy) / 150.0  # a lighting gradient across the object
            img[mask] = np.clip(np.array(obj["rgb"])[None, :] * shade[mask][:, None], 0, 255)
            img += rng.normal(0.0, 3.0, img.shape)
            write_png(os.path.join(d, f"{k}_{name}_RGB.png"), np.clip(np.round(img), 0, 255))
            write_png(os.path.join(d, f"{k}_{name}_mask.png"), mask.astype(np.uint8) * 255)
            lines = []
            for gx, gy, ang, opening, jaw in obj["grasps"]:
                x, y = to_image(gx, gy, cx, cy, phi)
                theta = ang + math.degrees(phi)  # clockwise as displayed, as Jacquard's theta
                lines.append(f"{x:.3f};{y:.3f};{theta:.3f};{opening:.1f};{jaw:.1f}")
            with open(os.path.join(d, f"{k}_{name}_grasps.txt"), "w", newline="\n") as fh:
                fh.write("\n".join(lines) + "\n")


def make_cornell(out):
    """A dark remote control on a white board, a darker floor around the board (640 x 480)."""
    rng = np.random.default_rng(31)  # deliberate-seed: the example files are fixed
    d = os.path.join(out, "cornell")
    os.makedirs(d, exist_ok=True)
    w, h = 640, 480
    ys, xs = np.mgrid[0:h, 0:w].astype(float)
    img = np.full((h, w, 3), 0.0)
    img[:] = (95, 85, 75)  # floor
    board = (xs >= 50) & (xs < 600) & (ys >= 30) & (ys < 450)
    img[board] = (232, 232, 226)
    cx, cy, phi = 320.0, 250.0, math.radians(-20)
    ox, oy = to_object(xs, ys, cx, cy, phi)
    remote = rounded_rect(ox, oy, 120, 32, 14)
    img[remote] = (45, 45, 50)
    for bx in (-80, -50, -20, 10, 40):  # buttons, mid grey: still darker than the board
        img[remote & (np.hypot(ox - bx, oy) <= 7)] = (110, 110, 115)
    img += rng.normal(0.0, 3.0, img.shape)
    write_png(os.path.join(d, "pcd0001r.png"), np.clip(np.round(img), 0, 255))
    # Each rectangle: four "x y" corner lines; corners 0-1 and 2-3 are the jaw plates, 1-2 spans
    # the opening (across the remote here). The last one is NaN: such rectangles are skipped.
    lines = []
    for gx, opening, jaw in ((-60, 90, 24), (0, 90, 30), (70, 90, 24)):
        corners = [(gx - jaw / 2, -opening / 2), (gx + jaw / 2, -opening / 2),
                   (gx + jaw / 2, opening / 2), (gx - jaw / 2, opening / 2)]
        for qx, qy in corners:
            x, y = to_image(qx, qy, cx, cy, phi)
            lines.append(f"{x:.2f} {y:.2f}")
    lines += ["NaN NaN"] * 4
    with open(os.path.join(d, "pcd0001cpos.txt"), "w", newline="\n") as fh:
        fh.write("\n".join(lines) + "\n")


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: /usr/bin/python3 examples/byod/make_data.py OUT_DIR")
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    make_clouds(out)
    make_meshes(out)
    make_jacquard(out)
    make_cornell(out)
    print(f"wrote {out}/clouds, meshes, jacquard and cornell")


if __name__ == "__main__":
    main()
