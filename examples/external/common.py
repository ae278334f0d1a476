"""What every outside method here shares: the bundle's units, and writing a prediction file
atomically (a method that stops half-way leaves no half-written file for `tabletop score`)."""
import json
import os
import sys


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


def main(predict):
    """predict.py BUNDLE OUT: predict(unit_folder) -> {file name: (column, values)} per unit, or
    {file name: ((column, ...), (values, ...))} for several columns."""
    if len(sys.argv) != 3:
        sys.exit(f"usage: {sys.argv[0]} BUNDLE OUT")
    bundle, out = sys.argv[1], sys.argv[2]
    n = 0
    for uid, folder, _ in units(bundle):
        for name, (columns, values) in predict(folder).items():
            if isinstance(columns, str):
                columns, values = (columns,), (values,)
            write_columns(os.path.join(out, uid, name), columns, values)
        n += 1
    print(f"{sys.argv[0]}: {n} units predicted into {out}")
