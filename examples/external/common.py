"""What every outside method here shares: the bundle's units, reading and writing PLY, and
writing a prediction file atomically (a method that stops half-way leaves no half-written file
for `tabletop score`)."""
import json
import os
import sys

import numpy as np

# PLY's scalar types as NumPy's (little-endian; a big-endian file swaps them).
_PLY_TYPES = {"char": "i1", "uchar": "u1", "int8": "i1", "uint8": "u1", "short": "i2",
              "ushort": "u2", "int16": "i2", "uint16": "u2", "int": "i4", "uint": "u4",
              "int32": "i4", "uint32": "u4", "float": "f4", "float32": "f4", "double": "f8",
              "float64": "f8"}


def units(bundle):
    """(unit id, unit folder, key) of every unit of a `tabletop export` bundle."""
    with open(os.path.join(bundle, "bundle.json"), encoding="utf-8") as f:
        manifest = json.load(f)
    for unit in manifest["units"]:
        yield unit["id"], os.path.join(bundle, "units", unit["id"]), unit["key"]


def write_columns(path, names, columns):
    """A CSV with a header and one row per value, each exact (repr round-trips a float)."""
    os.makedirs(os.path.dirname(path), exist_ok=True)
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(",".join(names) + "\n")
        for row in zip(*columns):
            f.write(",".join(repr(float(v)) for v in row) + "\n")
    os.replace(tmp, path)


def read_ply(path):
    """The vertex element of a binary PLY without list properties (what `tabletop export`
    writes: double x, y, z, nx, ny, nz) as a NumPy record array."""
    with open(path, "rb") as f:
        data = f.read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode("ascii").splitlines()
    order = "<" if "format binary_little_endian 1.0" in header else ">"
    fields, count, element = [], 0, None
    for line in header:
        words = line.split()
        if words[:1] == ["element"]:
            element = words[1]
            if element == "vertex":
                count = int(words[2])
        elif words[:1] == ["property"] and element == "vertex":
            fields.append((words[2], order + _PLY_TYPES[words[1]]))
    return np.frombuffer(data, dtype=np.dtype(fields), count=count, offset=end)


def ply_mesh(vertices, faces):
    """The bytes of a binary little-endian PLY mesh: double vertices, int triangles."""
    vertices = np.ascontiguousarray(vertices, dtype="<f8")
    faces = np.asarray(faces, dtype="<i4")
    header = ("ply\nformat binary_little_endian 1.0\n"
              f"element vertex {len(vertices)}\n"
              "property double x\nproperty double y\nproperty double z\n"
              f"element face {len(faces)}\n"
              "property list uchar int vertex_indices\nend_header\n")
    rows = np.empty(len(faces), dtype=[("n", "u1"), ("v", "<i4", (3,))])
    rows["n"], rows["v"] = 3, faces
    return header.encode("ascii") + vertices.tobytes() + rows.tobytes()


def write_bytes(path, content):
    """A file written atomically."""
    os.makedirs(os.path.dirname(path), exist_ok=True)
    tmp = path + ".tmp"
    with open(tmp, "wb") as f:
        f.write(content)
    os.replace(tmp, path)


def main(predict):
    """predict.py BUNDLE OUT: predict(unit_folder) -> {file name: (column, values)} per unit,
    {file name: ((column, ...), (values, ...))} for several columns, or {file name: bytes}. Every
    unit gets its folder, an empty one when predict returns nothing (a unit without input)."""
    if len(sys.argv) != 3:
        sys.exit(f"usage: {sys.argv[0]} BUNDLE OUT")
    bundle, out = sys.argv[1], sys.argv[2]
    n = 0
    for uid, folder, _ in units(bundle):
        os.makedirs(os.path.join(out, uid), exist_ok=True)
        for name, prediction in predict(folder).items():
            if isinstance(prediction, bytes):
                write_bytes(os.path.join(out, uid, name), prediction)
                continue
            columns, values = prediction
            if isinstance(columns, str):
                columns, values = (columns,), (values,)
            write_columns(os.path.join(out, uid, name), columns, values)
        n += 1
    print(f"{sys.argv[0]}: {n} units predicted into {out}")
