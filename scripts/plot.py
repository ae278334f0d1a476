#!/usr/bin/python3
"""Make the figures of a tabletop run from its CSV tables.

Usage::

    /usr/bin/python3 scripts/plot.py RUN_DIR

Reads ``RUN_DIR/figures.json`` and writes every figure it lists as
``RUN_DIR/figures/<name>.png`` (150 dpi) and ``RUN_DIR/figures/<name>.svg``.
Figures show only what is in the named CSV tables: rows are filtered and
grouped, never re-aggregated.  Exit status 0 on success; on a bad spec or
a missing/malformed file one line ``plot.py: <file>: <problem>`` goes to
stderr and the exit status is 2.

Spec format::

    {"figures": [{"name": "roc_kernels", "kind": "roc", ...}, ...]}

``name`` (letters, digits, ``_ . -``) and ``kind`` are required for every
figure; other keys depend on the kind.  Unknown keys are an error.  Table
paths are relative to RUN_DIR.  CSV cells are text; an empty cell is a
missing value and numeric columns must parse as float.

Keys shared by several kinds:

``filter`` (optional)
    Object column -> value; keep rows whose cell text equals ``str(value)``
    (so ``1`` matches ``1`` but not ``1.0``); a list of values keeps rows
    matching any of them.
``series`` / ``group`` / ``hue`` / ``facet``
    Column names; each distinct cell text gives one line / x category /
    side-by-side colour / subplot, in order of first appearance.
``label_format`` (optional, ``roc`` and ``scatter``)
    ``str.format`` string over the columns of the first row of a series,
    e.g. ``"{kernel} (AUC {auc:.3f})"``; numeric cells are floats, empty
    cells ``None``.  Default label: the series cell text.

Kinds (keys required unless marked optional):

``roc``: ``table`` (columns ``fpr``, ``tpr``), ``series``, ``title``;
    optional ``filter``, ``label_format``, ``facet`` (one subplot per value,
    side by side, shared axes).  TPR against FPR per series (points sorted
    by fpr, then tpr) with the dashed chance diagonal.
``box``: ``table`` (one row per trial), ``value``, ``group``, ``title``,
    ``ylabel``; optional ``hue``, ``filter``.  Box plots (whiskers at
    1.5 IQR, outliers shown); rows with an empty value are skipped; without
    ``hue`` each category label shows its n.
``bar_ci``: ``table`` (aggregated, columns ``mean``, ``ci95_low``,
    ``ci95_high``), ``group``, ``title``, ``ylabel``; optional ``hue``,
    ``filter``.  Bars at ``mean`` with error bars to the CI bounds; at most
    one row per group/hue (filter the rest away).
``occupancy_map``: ``table`` (columns ``w``, ``v`` cell indices, ``evidence``
    free / occupied / occluded / unknown, ``gp_p`` 0..1, ``train_label`` empty,
    1 or -1), ``title``.  A recorded scene: (a) what the sensor gave each
    cell, (b) the GP probability of occupancy with the training cells.
``occupancy_example``: ``table`` (columns ``w``, ``v`` integer cell indices,
    w = x/column, v = y/row; ``truth`` 0/1; ``camera_p`` 0..1, empty =
    unobserved = 0.5; ``gp_p`` 0..1; ``gp_mean``, ``gp_std`` latent
    predictive mean/std; ``train_label`` empty, 1 or -1), ``row`` (a v
    index), ``title``.  Panels: (a) ground truth, (b) grid after the camera
    with the training points, (c) GP probability of occupancy, (d) the chosen
    row: GP P(occupied), ground truth (1 occupied / 0 free) and the training
    points on that row, with the latent mean +/- 2 std on a second axis.  Cells without a value are drawn orange.
``height_example``: ``table`` (columns ``w``, ``v``, ``truth``, ``fused``,
    ``fused_variance`` and one ``pred_<method>`` per predictor; empty =
    unknown or not predicted), ``title``.  One panel per map, heights on a
    shared colour scale from 0 to the tallest true object.
``scatter``: ``table``, ``x``, ``y``, ``title``, ``xlabel``, ``ylabel``;
    optional ``series``, ``filter``, ``label_format``, ``logx``, ``logy``
    (booleans), ``fit`` (a table with columns ``x``, ``mean``, ``low``,
    ``high``, and the ``series`` column when there is one: a fitted line and
    its band drawn over each series).  Rows missing x or y are skipped.
``completion_example``: ``points`` (CSV, columns ``x``, ``y``, ``z``,
    ``kind`` = original or mirrored, ``plausibility``), ``meshes`` (JSON
    ``{"meshes": {name: {"vertices": [[x, y, z], ...], "faces": [[i, j, k],
    ...]}}}``), ``title``.  Panels: the original points, the original and the
    mirrored points (grey, dark = plausible), one panel per mesh.
``grasp_maps``: ``maps`` (JSON ``{"images": {name: {"class", "image" (a
    binary PPM path), "cols", "rows", "patch_px", "models": {model: {"p":
    [cols x rows values, null = not scored], "top": [[x, y], ...]}}; optional
    "truth": [[x, y], ...]}}}``), ``title``.  One row per image, one column per
    model: the image, the probabilities as a translucent colour map, the best
    points as crosses, the labelled grasp points ("truth") as orange dots. One axes per
    image, its panels composited into one picture.
``curves``: ``table``, ``x``, ``y``, ``series``, ``title``, ``xlabel``,
    ``ylabel``; optional ``low`` and ``high`` (columns of a band drawn around
    each line), ``facet`` (one panel per value, side by side, shared axes),
    ``filter``.  One line per series over x (points sorted by x).
``exploration_plan``: ``plan`` (JSON: ``{"kind": "stc", "coarse_cols",
    "coarse_rows", "tree_edges": [[a, b], ...] coarse-cell indices,
    "entry", "path": [cell, ...]}`` or ``{"kind": "prm", "nodes": [cell, ...],
    "edges": [[i, j], ...] node indices, "utility": [number or null, ...],
    "route": [node, ...], "path": [cell, ...]}``), ``frames`` (the frames
    JSON below; its first frame is the map the plan was made on), ``title``.
    The map with the spanning tree and its circumnavigation, or the roadmap,
    its nodes coloured by utility and the chosen path.
``exploration_frames``: ``frames`` (JSON ``{"cols", "rows", "truth": [0/1
    per cell], "camera_unknown": [0/1], "frames": [{"step", "p": [p(occ) per
    cell], "visited": [cell, ...], "plan": [cell, ...]}, ...]}``, cell index =
    row * cols + column), ``title``; optional ``gif`` (boolean: also write
    ``<name>.gif``, one frame per step).  A strip of the maps with the
    touched cells and the plan ahead, and the ground truth.
``segmentation_example``: ``dir`` (a folder with one CSV per method,
    ``<method>.csv``, columns ``u``, ``v`` (image pixel), ``x``, ``y``,
    ``object`` (true object, -1 none) and ``hypothesis`` (-1 none)),
    ``methods`` (a list of method names), ``title``.  One panel for the truth
    and one per method: the points in the image plane, coloured by label.
``confusion``: ``table`` (columns ``true_object``, ``predicted``,
    ``count``), ``title``; optional ``facet``, ``filter``.  One matrix per
    facet value over the union of the classes (sorted): rows true, columns
    predicted, colour the share of the row, the counts written in the cells.
"""
import csv
import json
import math
import os
import re
import sys
from dataclasses import dataclass

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
from matplotlib.cm import ScalarMappable  # noqa: E402
from matplotlib.colors import Normalize  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from matplotlib.patches import Patch, Rectangle  # noqa: E402
from matplotlib.ticker import FuncFormatter, MaxNLocator  # noqa: E402

DPI = 150
FORMATS = ("png", "svg")
NAME_PATTERN = re.compile(r"[A-Za-z0-9_.-]+")
GRID_CMAP = matplotlib.colormaps["gray_r"].with_extremes(bad="tab:orange")
OCCUPIED_MARK = {"marker": "+", "color": "red"}
FREE_MARK = {"marker": ".", "color": "blue"}


class SpecError(Exception):
    """A problem with the spec or a file; reported as ``<file>: <problem>``."""

    def __init__(self, path, problem):
        super().__init__(f"{path}: {problem}")


@dataclass
class Row:
    """One CSV data row: its line number and its cells as text."""

    line: int
    cells: dict


class Table:
    """A CSV file read with the csv module; cells stay text until parsed."""

    def __init__(self, path):
        self.path = path
        try:
            with open(path, newline="", encoding="utf-8") as stream:
                self.columns, self.rows = self._read(stream)
        except OSError as error:
            raise SpecError(path, error.strerror or str(error)) from None
        except (csv.Error, UnicodeDecodeError) as error:
            raise SpecError(path, f"malformed CSV: {error}") from None

    def _read(self, stream):
        """Return the header and the data rows, checking field counts."""
        reader = csv.reader(stream)
        columns = next(reader, None)
        if not columns:
            raise SpecError(self.path, "no header line")
        rows = []
        for cells in reader:
            if not cells:
                continue
            if len(cells) != len(columns):
                raise SpecError(
                    self.path,
                    f"line {reader.line_num}: {len(cells)} fields, "
                    f"header has {len(columns)}",
                )
            rows.append(Row(reader.line_num, dict(zip(columns, cells))))
        return columns, rows

    def check_columns(self, columns):
        """Fail unless every column exists."""
        for column in columns:
            if column not in self.columns:
                raise SpecError(self.path, f"no column '{column}'")

    def number(self, row, column):
        """The cell as a float, or None if it is empty."""
        cell = row.cells[column]
        if cell == "":
            return None
        try:
            return float(cell)
        except ValueError:
            raise SpecError(
                self.path,
                f"line {row.line}: column '{column}': not a number: '{cell}'",
            ) from None

    def index(self, row, column):
        """The cell as a non-negative integer index."""
        value = self.number(row, column)
        if value is None or value < 0 or not value.is_integer():
            raise SpecError(
                self.path,
                f"line {row.line}: column '{column}': not a cell index: "
                f"'{row.cells[column]}'",
            )
        return int(value)

    def values(self, row):
        """All cells parsed for label formatting: float, None or text."""
        parsed = {}
        for column, cell in row.cells.items():
            try:
                parsed[column] = None if cell == "" else float(cell)
            except ValueError:
                parsed[column] = cell
        return parsed

    def pairs(self, rows, x_column, y_column):
        """(x, y) numbers of the rows where both cells are present."""
        points = []
        for row in rows:
            x, y = self.number(row, x_column), self.number(row, y_column)
            if x is not None and y is not None:
                points.append((x, y))
        return points

    def select(self, conditions):
        """Rows whose cells equal str(value) for every column -> value (a list of
        values: any of them)."""
        self.check_columns(conditions)
        wanted = {
            column: {str(v) for v in value} if isinstance(value, list) else {str(value)}
            for column, value in conditions.items()
        }
        return [
            row
            for row in self.rows
            if all(row.cells[c] in texts for c, texts in wanted.items())
        ]


class Run:
    """A run directory: resolves tables (cached) and phrases spec errors."""

    def __init__(self, run_dir):
        self.run_dir = run_dir
        self.spec_path = os.path.join(run_dir, "figures.json")
        self._tables = {}

    def error(self, spec, problem):
        """A SpecError about figure ``spec`` in figures.json."""
        return SpecError(self.spec_path, f"figure '{spec['name']}': {problem}")

    def table(self, spec):
        """The Table named by the figure's ``table`` key."""
        path = os.path.join(self.run_dir, spec["table"])
        if path not in self._tables:
            self._tables[path] = Table(path)
        return self._tables[path]

    def select(self, spec, columns):
        """The figure's table and its filtered rows; checks ``columns``."""
        table = self.table(spec)
        table.check_columns(column for column in columns if column)
        rows = table.select(spec.get("filter", {}))
        if not rows:
            raise self.error(spec, f"no rows of {spec['table']} pass the filter")
        return table, rows

    def label(self, spec, table, row, value):
        """Legend label of a series whose first row is ``row``."""
        if "label_format" not in spec:
            return human(value)
        try:
            return spec["label_format"].format(**table.values(row))
        except KeyError as error:
            raise self.error(spec, f"label_format: no column {error}") from None
        except (ValueError, TypeError, IndexError) as error:
            raise self.error(spec, f"label_format: {error}") from None


def group_rows(rows, column):
    """Rows grouped by the text of ``column``, in order of first appearance."""
    groups = {}
    for row in rows:
        groups.setdefault(row.cells[column], []).append(row)
    return groups


def offsets(count, width=0.8):
    """Bar/box width and centre offsets for ``count`` side-by-side items."""
    step = width / count
    return step, [(j - (count - 1) / 2) * step for j in range(count)]


def tick_style(labels):
    """Category labels turned by 30 degrees when they would overlap (many or
    long labels), else level."""
    total = sum(len(str(label)) for label in labels)
    if len(labels) > 8 or total > 60:
        return {"rotation": 30, "ha": "right", "rotation_mode": "anchor"}
    return {}


def color(index):
    """The index-th colour of matplotlib's default cycle."""
    return f"C{index % 10}"


def draw_roc(run, spec):
    """ROC curves, one line per series, optionally faceted."""
    series, facet = spec["series"], spec.get("facet")
    table, rows = run.select(spec, ["fpr", "tpr", series, facet])
    colors = {value: color(i) for i, value in enumerate(group_rows(rows, series))}
    facets = group_rows(rows, facet) if facet else {None: rows}
    fig = Figure(figsize=(4.4 * len(facets) + 0.4, 4.8), layout="constrained")
    axes = fig.subplots(1, len(facets), sharex=True, sharey=True, squeeze=False)
    for ax, (facet_value, facet_rows) in zip(axes[0], facets.items()):
        ax.plot([0, 1], [0, 1], linestyle="--", color="grey", linewidth=0.8)
        for value, series_rows in group_rows(facet_rows, series).items():
            points = sorted(table.pairs(series_rows, "fpr", "tpr"))
            ax.plot(
                [p[0] for p in points],
                [p[1] for p in points],
                color=colors[value],
                label=run.label(spec, table, series_rows[0], value),
            )
        ax.set(xlim=(0, 1), ylim=(0, 1), aspect="equal")
        ax.set_xlabel("false positive rate")
        ax.legend(loc="lower right", fontsize="small")
        if facet:
            ax.set_title(facet_title(facet, facet_value))
    axes[0][0].set_ylabel("true positive rate")
    if facet:
        fig.suptitle(spec["title"])
    else:
        axes[0][0].set_title(spec["title"])
    return fig


# The run's label table (figures.json "labels"): machine names -> what a person reads, written
# by tabletop from the study's labels (harness/labels.hpp).
LABELS = {}


def human(name):
    """A column name or key value as a person reads it: the run's label for it, else as it is
    (tabletop labels every column name; a value such as a file name has no label)."""
    if name is None or name == "":
        return name
    text = str(name)
    return LABELS.get(text, text)


def facet_title(facet, value):
    """The title of one facet's panel: "<facet> = <value>" in labels."""
    return f"{human(facet)} = {human(value)}"


def numeric_groups(groups):
    """The group labels as numbers when every one is a number, else None."""
    try:
        return [float(g) for g in groups]
    except (TypeError, ValueError):
        return None


def category_axes(spec, n_items):
    """A figure with one axis sized for ``n_items`` boxes or bars."""
    width = max(5.0, 0.5 + 0.55 * n_items)
    fig = Figure(figsize=(min(width, 16.0), 4.8), layout="constrained")
    ax = fig.add_subplot()
    ax.set_title(spec["title"])
    ax.set_xlabel(human(spec["group"]))
    ax.set_ylabel(spec["ylabel"])
    return fig, ax


def hue_rows(rows, hue, value):
    """The rows of one hue (all rows if there is no hue)."""
    return rows if hue is None else [r for r in rows if r.cells[hue] == value]


def clip_far_outliers(ax, whiskers, points):
    """Keep the boxes readable when a few outliers lie far beyond every whisker: the axis ends
    a little past the whiskers, and a box's outliers beyond it are one triangle on the edge,
    labelled with their number and the extreme value (so one outlier no longer flattens every
    box)."""
    if not whiskers or not points:
        return
    low, high = min(whiskers), max(whiskers)
    span = max(high - low, 1e-12)
    top, bottom = high + 0.3 * span, low - 0.3 * span
    above = [(x, v) for x, v in points if v > high + span]
    below = [(x, v) for x, v in points if v < low - span]
    if not above and not below:
        return
    values = [v for _, v in points]
    ax.set_ylim(bottom if below else min(values) - 0.05 * span,
                top if above else max(values) + 0.05 * span)
    inset = 0.06 * span  # the triangles sit just inside the axis
    for edge, far, marker, extreme in ((top - inset, above, "^", max),
                                       (bottom + inset, below, "v", min)):
        by_x = {}
        for x, v in far:
            by_x.setdefault(x, []).append(v)
        for x, vs in by_x.items():  # one triangle per box: how many lie beyond, and the extreme
            ax.plot([x], [edge], marker=marker, color="black", markersize=6)
            text = f"{extreme(vs):.3g}" if len(vs) == 1 else f"{len(vs)}, to {extreme(vs):.3g}"
            ax.annotate(text, (x, edge), xytext=(0, -9 if marker == "^" else 9),
                        textcoords="offset points", fontsize="x-small", ha="center",
                        va="center")


def draw_box(run, spec):
    """Box plots of ``value`` per group (and hue)."""
    value, group, hue = spec["value"], spec["group"], spec.get("hue")
    table, rows = run.select(spec, [value, group, hue])
    rows = [row for row in rows if table.number(row, value) is not None]
    if not rows:
        raise run.error(spec, f"column '{value}' is empty in every row")
    groups = group_rows(rows, group)
    hues = list(group_rows(rows, hue)) if hue else [None]
    fig, ax = category_axes(spec, len(groups) * len(hues))
    step, shifts = offsets(len(hues))
    whiskers, points = [], []
    for j, hue_value in enumerate(hues):
        data, positions = [], []
        for i, members in enumerate(groups.values()):
            values = [table.number(r, value) for r in hue_rows(members, hue, hue_value)]
            if values:
                data.append(values)
                positions.append(i + shifts[j])
        parts = ax.boxplot(
            data,
            positions=positions,
            widths=0.85 * step,
            whis=1.5,
            showfliers=True,
            patch_artist=True,
            manage_ticks=False,
            medianprops={"color": "black"},
        )
        for box in parts["boxes"]:
            box.set(facecolor=color(j), alpha=0.6)
        whiskers.extend(y for line in parts["whiskers"] for y in line.get_ydata())
        points.extend((x, v) for x, values in zip(positions, data) for v in values)
    clip_far_outliers(ax, whiskers, points)
    ax.set_xticks(range(len(groups)))
    if hue:
        ax.set_xticklabels([human(g) for g in groups], **tick_style(groups))
        handles = [Patch(facecolor=color(j), alpha=0.6) for j in range(len(hues))]
        ax.legend(handles, [human(h) for h in hues], title=human(hue), fontsize="small")
    else:
        ax.set_xticklabels([f"{human(g)}\nn={len(m)}" for g, m in groups.items()])
    return fig


def bar_and_error(run, spec, table, rows):
    """Mean and (below, above) CI distances of the single row in ``rows``."""
    if len(rows) > 1:
        raise run.error(
            spec,
            f"{spec['table']} lines {rows[0].line} and {rows[1].line} fall in "
            "the same bar; add a filter",
        )
    row = rows[0]
    mean = table.number(row, "mean")
    low, high = table.number(row, "ci95_low"), table.number(row, "ci95_high")
    if mean is None:
        return None
    below = math.nan if low is None else mean - low
    above = math.nan if high is None else high - mean
    if below < 0 or above < 0:
        raise SpecError(
            table.path,
            f"line {row.line}: CI [{low}, {high}] does not contain mean {mean}",
        )
    return mean, below, above


def draw_line_band(run, spec, table, groups, hues, numbers):
    """``mean`` over a numeric group (e.g. the initial yaw) as one line per hue with its 95 %
    CI as a band: a curve over an axis, not bars side by side."""
    hue = spec.get("hue")
    fig = Figure(figsize=(7.5, 4.6), layout="constrained")
    ax = fig.add_subplot()
    for j, hue_value in enumerate(hues):
        points = []
        for x, members in zip(numbers, groups.values()):
            selected = hue_rows(members, hue, hue_value)
            bar = bar_and_error(run, spec, table, selected) if selected else None
            if bar is not None:
                points.append((x, bar[0], bar[0] - bar[1], bar[0] + bar[2]))
        points.sort()
        xs = [p[0] for p in points]
        ax.plot(xs, [p[1] for p in points], marker="o", markersize=4, color=color(j),
                label=human(hue_value))
        ax.fill_between(xs, [p[2] for p in points], [p[3] for p in points], color=color(j),
                        alpha=0.15, linewidth=0)
    ax.set_title(spec["title"])
    ax.set_xlabel(human(spec["group"]))
    ax.set_ylabel(spec["ylabel"])
    ax.grid(color="0.9")
    ax.set_axisbelow(True)
    if hue:
        ax.legend(title=human(hue), fontsize="small")
    return fig


def draw_bar_ci(run, spec):
    """``mean`` with its asymmetric 95 % CI as a point and an interval per group (and hue).
    Points, not bars from zero: a bar's length would say the zero matters, and an axis from 0
    hides a spread of 0.80-0.85; the y-axis spans the intervals."""
    group, hue = spec["group"], spec.get("hue")
    table, rows = run.select(spec, ["mean", "ci95_low", "ci95_high", group, hue])
    groups = group_rows(rows, group)
    hues = list(group_rows(rows, hue)) if hue else [None]
    numbers = numeric_groups(groups)
    if numbers is not None and len(numbers) >= 4:
        return draw_line_band(run, spec, table, groups, hues, numbers)
    fig, ax = category_axes(spec, len(groups) * len(hues))
    step, shifts = offsets(len(hues), width=0.8 if hue else 0.6)
    for j, hue_value in enumerate(hues):
        xs, means, errors = [], [], []
        for i, members in enumerate(groups.values()):
            selected = hue_rows(members, hue, hue_value)
            bar = bar_and_error(run, spec, table, selected) if selected else None
            if bar is not None:
                xs.append(i + shifts[j])
                means.append(bar[0])
                errors.append(bar[1:])
        ax.errorbar(
            xs,
            means,
            yerr=np.array(errors).T.reshape(2, -1),
            fmt="o",
            markersize=5,
            capsize=3,
            color=color(j),
            label=human(hue_value),
        )
    ax.set_xticks(range(len(groups)))
    ax.set_xticklabels([human(g) for g in groups], **tick_style(groups))
    ax.set_xlim(-0.6, len(groups) - 0.4)
    ax.grid(axis="y", color="0.9")
    ax.set_axisbelow(True)
    if hue:
        ax.legend(title=human(hue), fontsize="small")
    return fig


OCCUPANCY_COLUMNS = ["w", "v", "truth", "camera_p", "gp_p", "gp_mean", "gp_std",
                     "train_label"]


def occupancy_grids(table, cells):
    """Truth, camera and GP-probability grids indexed [v, w]."""
    height = max(v for _, v, _ in cells) + 1
    width = max(w for w, _, _ in cells) + 1
    grids = {name: np.full((height, width), np.nan)
             for name in ("truth", "camera_p", "gp_p")}
    for w, v, row in cells:
        for name, grid in grids.items():
            value = table.number(row, name)
            if value is None and name == "camera_p":
                value = 0.5
            grid[v, w] = np.nan if value is None else value
    return grids


def training_points(table, cells):
    """Cells with a training label, split into occupied (+1) and free (-1)."""
    occupied, free = [], []
    for w, v, row in cells:
        label = table.number(row, "train_label")
        if label is None:
            continue
        if label not in (1.0, -1.0):
            raise SpecError(
                table.path, f"line {row.line}: train_label must be 1, -1 or empty"
            )
        (occupied if label > 0 else free).append((w, v))
    return occupied, free


def mark_points(ax, occupied, free, size=14):
    """Overlay occupied and free training points given as (x, y) pairs
    (labelled even when there are none, so legends stay complete)."""
    for points, style, name in (
        (occupied, OCCUPIED_MARK, "training: occupied (+1)"),
        (free, FREE_MARK, "training: free (-1)"),
    ):
        ax.scatter([p[0] for p in points], [p[1] for p in points], s=size,
                   linewidths=1.0, label=name, **style)


def column_array(table, rows, name):
    """The numbers of ``name`` in ``rows``, NaN where missing."""
    values = (table.number(row, name) for row in rows)
    return np.array([np.nan if x is None else x for x in values])


def draw_row_profile(ax, table, cells, row_index, train):
    """Panel (d), one row: the GP's P(occupied) beside the truth (0/1) and the training labels
    on the probability scale, and on a second axis the latent mean +/- 2 std, whose scale
    (often tens) would flatten the truth if they shared one."""
    on_row = sorted((w, row.line, row) for w, v, row in cells if v == row_index)
    ws = np.array([w for w, _, _ in on_row])
    rows = [row for _, _, row in on_row]
    mean = column_array(table, rows, "gp_mean")
    std = column_array(table, rows, "gp_std")
    truth = column_array(table, rows, "truth")
    latent = ax.twinx()
    latent.fill_between(ws, mean - 2 * std, mean + 2 * std, color="C0", alpha=0.15,
                        label="latent mean +/- 2 std (right axis)")
    latent.plot(ws, mean, color="C0", linestyle="--", linewidth=1,
                label="latent mean (right axis)")
    latent.axhline(0, color="C0", linestyle=":", linewidth=0.8)
    latent.set_ylabel("latent f", color="C0")
    latent.tick_params(axis="y", colors="C0")
    ax.set_zorder(latent.get_zorder() + 1)  # the probability lines above the band
    ax.patch.set_visible(False)
    ax.step(ws, truth, where="mid", color="black", linewidth=1.2,
            label="ground truth (occupied 1, free 0)")
    ax.plot(ws, column_array(table, rows, "gp_p"), color="C3", linewidth=1.6,
            label="GP P(occupied)")
    occupied, free = train
    mark_points(ax, [(w, 1.0) for w, v in occupied if v == row_index],
                [(w, 0.0) for w, v in free if v == row_index], size=40)
    ax.set_ylim(-0.08, 1.08)
    ax.set_xlim(-0.5, max(w for w, _, _ in cells) + 0.5)
    ax.set_xlabel("w (cell column)")
    ax.set_ylabel("P(occupied)")
    ax.set_title(f"(d) row v = {row_index}")
    handles, labels = ax.get_legend_handles_labels()
    more, more_labels = latent.get_legend_handles_labels()
    ax.legend(handles + more, labels + more_labels, loc="upper center",
              bbox_to_anchor=(0.5, -0.16), ncol=3, fontsize="small")


EVIDENCE_COLOURS = {"free": (1.0, 1.0, 1.0), "occupied": (0.0, 0.0, 0.0),
                    "occluded": matplotlib.colors.to_rgb("tab:orange"),
                    "unknown": (0.82, 0.82, 0.82)}


def grid_table(run, spec, columns):
    """The figure's table of grid cells (columns ``w``, ``v`` and ``columns``): the table, its
    (w, v, row) cells, and the grid's width and height."""
    table = run.table(spec)
    table.check_columns(("w", "v") + tuple(columns))
    if not table.rows:
        raise SpecError(table.path, "no data rows")
    cells = [(table.index(r, "w"), table.index(r, "v"), r) for r in table.rows]
    return (table, cells, max(w for w, _, _ in cells) + 1, max(v for _, v, _ in cells) + 1)


def draw_occupancy_map(run, spec):
    """A recorded scene: (a) what the sensor gave each cell, (b) the GP's P(occupied) of every
    cell with the training cells."""
    table, cells, cols, rows = grid_table(run, spec, ("evidence", "gp_p", "train_label"))
    evidence = np.ones((rows, cols, 3))
    gp = np.full((rows, cols), np.nan)
    for w, v, row in cells:
        kind = row.cells["evidence"]
        if kind not in EVIDENCE_COLOURS:
            raise SpecError(table.path, f"line {row.line}: evidence '{kind}' is not one of "
                            + ", ".join(EVIDENCE_COLOURS))
        evidence[v, w] = EVIDENCE_COLOURS[kind]
        value = table.number(row, "gp_p")
        gp[v, w] = np.nan if value is None else value
    train = training_points(table, cells)
    fig = Figure(figsize=(11.0, 5.2), layout="constrained")
    left, right = fig.subplots(1, 2)
    left.imshow(evidence, origin="lower", interpolation="nearest")
    left.set(title="(a) the recorded cloud in the grid", xlabel="w [cell]", ylabel="v [cell]")
    left.legend([Patch(facecolor=c, edgecolor="0.5") for c in EVIDENCE_COLOURS.values()],
                ["observed free", "observed occupied", "occluded", "never seen"],
                loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=2, fontsize="small")
    image = right.imshow(gp, origin="lower", cmap=GRID_CMAP, vmin=0.0, vmax=1.0,
                         interpolation="nearest")
    mark_points(right, *train)
    right.set(title="(b) GP P(occupied)", xlabel="w [cell]", ylabel="v [cell]")
    right.legend(loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=2, fontsize="small")
    fig.colorbar(image, ax=right, shrink=0.8, label="P(occupied)")
    fig.suptitle(spec["title"])
    return fig


def draw_occupancy_example(run, spec):
    """Ground truth, camera view, GP prediction and one row in detail."""
    table = run.table(spec)
    table.check_columns(OCCUPANCY_COLUMNS)
    if not table.rows:
        raise SpecError(table.path, "no data rows")
    cells = [(table.index(r, "w"), table.index(r, "v"), r) for r in table.rows]
    grids = occupancy_grids(table, cells)
    row_index = spec["row"]
    if not 0 <= row_index < grids["truth"].shape[0]:
        raise run.error(spec, f"row {row_index} is outside the grid")
    train = training_points(table, cells)

    fig = Figure(figsize=(13.0, 8.6), layout="constrained")
    layout = fig.add_gridspec(2, 3, height_ratios=(1.3, 1.0))
    panels = (
        ("(a) ground truth", "truth"),
        ("(b) after the camera (unobserved = 0.5)", "camera_p"),
        ("(c) GP P(occupied)", "gp_p"),
    )
    for k, (title, name) in enumerate(panels):
        ax = fig.add_subplot(layout[0, k])
        image = ax.imshow(grids[name], origin="lower", cmap=GRID_CMAP,
                          vmin=0.0, vmax=1.0, interpolation="nearest")
        ax.axhline(row_index, color="tab:green", linewidth=1.0)
        ax.set(title=title, xlabel="w", ylabel="v")
        if name == "camera_p":
            mark_points(ax, *train)
        if name == "gp_p":
            fig.colorbar(image, ax=ax, shrink=0.8, label="P(occupied)")
    draw_row_profile(fig.add_subplot(layout[1, :]), table, cells, row_index,
                     train)
    fig.suptitle(spec["title"])
    return fig


def draw_height_example(run, spec):
    """Truth, fused map, fused variance and every predictor's map (columns pred_<method>)."""
    table, cells, width, height = grid_table(run, spec, ("truth", "fused", "fused_variance"))
    names = ["truth", "fused", "fused_variance"] + [
        c for c in table.columns if c.startswith("pred_")]
    grids = {name: np.full((height, width), np.nan) for name in names}
    for w, v, row in cells:
        for name in names:
            value = table.number(row, name)
            grids[name][v, w] = np.nan if value is None else value
    top = np.nanmax(grids["truth"]) if np.isfinite(grids["truth"]).any() else 1.0
    top = top if top > 0 else 1.0
    columns = 4
    rows = (len(names) + columns - 1) // columns
    fig = Figure(figsize=(3.3 * columns + 1.2, 3.1 * rows), layout="constrained")
    height_axes, height_image = [], None
    titles = {"truth": "truth", "fused": "fused observation",
              "fused_variance": "fused variance"}
    for k, name in enumerate(names):
        ax = fig.add_subplot(rows, columns, k + 1)
        if name == "fused_variance":
            image = ax.imshow(grids[name], origin="lower", cmap="magma",
                              interpolation="nearest")
            fig.colorbar(image, ax=ax, shrink=0.8, label="variance [m²]")
        else:
            # One scale for the truth, the fused map and every prediction: 0 to the tallest
            # true height (taller predictions saturate).
            height_image = ax.imshow(grids[name], origin="lower", cmap="viridis",
                                     vmin=0.0, vmax=top, interpolation="nearest")
            height_axes.append(ax)
        ax.set_title(titles.get(name, name[5:] if name.startswith("pred_") else name),
                     fontsize="medium")
        ax.tick_params(labelsize="x-small")
        if k % columns == 0:
            ax.set_ylabel("cell v", fontsize="small")
        if k >= len(names) - columns:
            ax.set_xlabel("cell w", fontsize="small")
    if height_image is not None:
        fig.colorbar(height_image, ax=height_axes, shrink=0.6, label="height above the table [m]")
    fig.suptitle(spec["title"] + " (blank: unknown or not predicted)")
    return fig


def draw_scatter(run, spec):
    """Scatter plot of y against x, optionally one colour per series."""
    series = spec.get("series")
    table, rows = run.select(spec, [spec["x"], spec["y"], series])
    groups = group_rows(rows, series) if series else {None: rows}
    fig = Figure(figsize=(6.0, 4.8), layout="constrained")
    ax = fig.add_subplot()
    for i, (value, members) in enumerate(groups.items()):
        points = table.pairs(members, spec["x"], spec["y"])
        label = run.label(spec, table, members[0], value) if series else None
        ax.scatter([p[0] for p in points], [p[1] for p in points], s=16,
                   color=color(i), label=label)
        if "fit" in spec:
            draw_fit(run, spec, ax, series, value, color(i))
    if spec.get("logx"):
        ax.set_xscale("log")
    if spec.get("logy"):
        ax.set_yscale("log")
    ax.set(title=spec["title"], xlabel=spec["xlabel"], ylabel=spec["ylabel"])
    if series:
        ax.legend(fontsize="small")
    return fig


def draw_fit(run, spec, ax, series, value, colour):
    """The fitted mean line and band of ``fit`` (columns x, mean, low, high)
    for one series (rows whose ``series`` cell is ``value``, when the fit
    table has that column)."""
    fit = run.table({"table": spec["fit"]})
    fit.check_columns(("x", "mean", "low", "high"))
    rows = [r for r in fit.rows
            if not series or series not in fit.columns or r.cells[series] == value]
    points = sorted((fit.number(r, "x"), fit.number(r, "mean"),
                     fit.number(r, "low"), fit.number(r, "high")) for r in rows)
    points = [p for p in points if None not in p]
    if not points:
        return
    xs = [p[0] for p in points]
    ax.plot(xs, [p[1] for p in points], color=colour, linewidth=1.5)
    ax.fill_between(xs, [p[2] for p in points], [p[3] for p in points],
                    color=colour, alpha=0.15, linewidth=0)


def shade(triangles):
    """Lambert shading of triangles (orange) under a light from the viewer's
    side above; faces turned away get the ambient part only."""
    light = (-0.5, 0.6, 0.62)
    colours = []
    for a, b, c in triangles:
        u = [b[k] - a[k] for k in range(3)]
        v = [c[k] - a[k] for k in range(3)]
        n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
             u[0] * v[1] - u[1] * v[0])
        length = math.sqrt(sum(x * x for x in n)) or 1.0
        lit = max(0.0, sum(n[k] * light[k] for k in range(3)) / length)
        k = 0.35 + 0.65 * lit
        colours.append((1.0 * k, 0.5 * k, 0.05 * k))
    return colours


def draw_completion_example(run, spec):
    """Original and mirrored points (mirrored grey by plausibility) and each
    mesh of ``meshes`` (JSON: {"meshes": {name: {"vertices", "faces"}}})."""
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: F401

    points = run.table({"table": spec["points"]})
    points.check_columns(("x", "y", "z", "kind", "plausibility"))
    path = os.path.join(run.run_dir, spec["meshes"])
    try:
        with open(path, encoding="utf-8") as stream:
            document = json.load(stream)
            meshes = document.get("meshes", {})
    except OSError as error:
        raise SpecError(path, error.strerror or str(error)) from None
    except ValueError as error:
        raise SpecError(path, f"malformed JSON: {error}") from None
    if not isinstance(meshes, dict):
        raise SpecError(path, "'meshes' is not an object")
    xyz = {"original": [], "mirrored": []}
    plaus = []
    for row in points.rows:
        kind = row.cells["kind"]
        if kind not in xyz:
            raise SpecError(points.path, f"line {row.line}: kind '{kind}' is not "
                            "original or mirrored")
        p = tuple(points.number(row, c) for c in ("x", "y", "z"))
        xyz[kind].append(p)
        if kind == "mirrored":
            plaus.append(points.number(row, "plausibility"))
    panels = 2 + len(meshes)
    fig = Figure(figsize=(3.6 * panels, 4.0), layout="constrained")
    every = [p for v in xyz.values() for p in v]
    for mesh in meshes.values():  # the axes hold the meshes too (a Poisson surface can bulge)
        if isinstance(mesh, dict) and isinstance(mesh.get("vertices"), list):
            every.extend(tuple(v) for v in mesh["vertices"] if len(v) == 3)
    lo = [min(p[k] for p in every) if every else 0 for k in range(3)]
    hi = [max(p[k] for p in every) if every else 1 for k in range(3)]
    lo[2] = min(lo[2], 0.0)  # down to the table

    def axes(index, title):
        ax = fig.add_subplot(1, panels, index, projection="3d")
        ax.set_title(title, fontsize="small")
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(lo[1], hi[1])
        ax.set_zlim(lo[2], hi[2])
        ax.set_box_aspect([max(h - l, 1e-6) for l, h in zip(lo, hi)])  # metres to scale
        ax.view_init(elev=25, azim=-150)
        for axis, name in ((ax.xaxis, "x"), (ax.yaxis, "y"), (ax.zaxis, "z")):
            axis.set_major_locator(MaxNLocator(3))
            axis.set_major_formatter(FuncFormatter(lambda v, _: f"{1000 * v:.0f}"))
            axis.set_label_text(f"{name} [mm]", fontsize="x-small")
        ax.tick_params(labelsize=6, pad=0)
        return ax

    def scatter(ax, pts, **kw):
        if pts:
            ax.scatter([p[0] for p in pts], [p[1] for p in pts], [p[2] for p in pts],
                       s=1, depthshade=False, **kw)

    scatter(axes(1, "original points"), xyz["original"], color="C0")
    ax = axes(2, "mirrored (grey: plausibility)")
    scatter(ax, xyz["original"], color="C0")
    if xyz["mirrored"]:
        scatter(ax, xyz["mirrored"], c=[1 - v for v in plaus], cmap="gray",
                vmin=0, vmax=1)
    for i, (name, mesh) in enumerate(meshes.items()):
        try:
            verts, faces = mesh["vertices"], mesh["faces"]
            tris = [[verts[a], verts[b], verts[c]] for a, b, c in faces]
        except (KeyError, TypeError, IndexError, ValueError):
            raise SpecError(path, f"mesh '{name}': not vertices and faces") from None
        ax = axes(3 + i, f"{human(name)} ({len(faces)} faces)")
        if tris:
            ax.add_collection3d(Poly3DCollection(
                tris, facecolors=shade(tris), edgecolor="none"))
    view = [human(document.get("object", ""))]
    if "orientation_deg" in document:
        view.append(f"turned {float(document['orientation_deg']):g}°")
    if "frame" in document:
        view.append(f"frame {document['frame']}")
    if "search" in document:
        view.append(f"search: {human(document['search'])}")
    fig.suptitle(spec["title"] + ": " + ", ".join(v for v in view if v))
    return fig


def read_ppm(path):
    """A binary PPM (P6, 8-bit) as an H x W x 3 uint8 array."""
    import numpy as np
    try:
        with open(path, "rb") as stream:
            data = stream.read()
    except OSError as error:
        raise SpecError(path, error.strerror or str(error)) from None
    fields, pos = [], 0
    while len(fields) < 4:
        while pos < len(data) and data[pos:pos + 1].isspace():
            pos += 1
        end = pos
        while end < len(data) and not data[end:end + 1].isspace():
            end += 1
        fields.append(data[pos:end])
        pos = end
    if fields[0] != b"P6" or fields[3] != b"255":
        raise SpecError(path, "not an 8-bit binary PPM (P6)")
    width, height = int(fields[1]), int(fields[2])
    pixels = data[pos + 1:pos + 1 + 3 * width * height]
    if len(pixels) != 3 * width * height:
        raise SpecError(path, "truncated PPM")
    return np.frombuffer(pixels, dtype=np.uint8).reshape(height, width, 3)


def grasp_map_row(picture, grids, models, rows, cols, patch):
    """One image's row of panels as a single RGB array (one panel per model, side by side,
    GRASP_MAP_GAP white pixels apart): the photograph cropped to the scored patches and 3
    patches more, each model's patch probabilities (grids: model -> rows x cols, NaN = not
    scored) blended over it as the viridis colour at alpha 0.55 (what a translucent image over
    the photograph draws). Also the crop's origin, its size, and the pixel scale of a patch."""
    scale = picture.shape[1] * 1.0 / (cols * patch)
    scored = np.zeros((rows, cols), dtype=bool)
    for grid in grids.values():
        scored |= np.isfinite(grid)
    if scored.any():
        r_idx, c_idx = np.nonzero(scored)
        r0, r1 = max(0, r_idx.min() - 3), min(rows, r_idx.max() + 4)
        c0, c1 = max(0, c_idx.min() - 3), min(cols, c_idx.max() + 4)
    else:
        r0, r1, c0, c1 = 0, rows, 0, cols
    px = patch * scale
    y0, y1 = int(r0 * px), min(picture.shape[0], int(r1 * px))
    x0, x1 = int(c0 * px), min(picture.shape[1], int(c1 * px))
    crop = picture[y0:y1, x0:x1].astype(float) / 255.0
    # The patch under each pixel of the crop.
    pr = np.minimum((np.arange(y0, y1) / px).astype(int), rows - 1)
    pc = np.minimum((np.arange(x0, x1) / px).astype(int), cols - 1)
    h, w = crop.shape[:2]
    out = np.ones((h, len(models) * (w + GRASP_MAP_GAP) - GRASP_MAP_GAP, 3))
    viridis = matplotlib.colormaps["viridis"]
    for j, model in enumerate(models):
        panel = crop.copy()
        if model in grids:
            grid = grids[model][np.ix_(pr, pc)]
            known = np.isfinite(grid)
            colour = viridis(np.clip(np.where(known, grid, 0.0), 0.0, 1.0))[..., :3]
            panel[known] = 0.55 * colour[known] + 0.45 * panel[known]
        left = j * (w + GRASP_MAP_GAP)
        out[:, left:left + w] = panel
    return (out * 255 + 0.5).astype(np.uint8), (x0, y0), (w, h), scale


GRASP_MAP_GAP = 6  # white pixels between two models' panels


def draw_grasp_maps(run, spec):
    """Rows: images; columns: models. Each panel: the image, the model's
    patch probabilities as a translucent colour map, its best points. One
    axes per row, its panels composited into one image: drawing cost grows
    with the images, not with images x models."""
    path = os.path.join(run.run_dir, spec["maps"])
    try:
        with open(path, encoding="utf-8") as stream:
            images = json.load(stream).get("images", {})
    except OSError as error:
        raise SpecError(path, error.strerror or str(error)) from None
    except ValueError as error:
        raise SpecError(path, f"malformed JSON: {error}") from None
    if not isinstance(images, dict) or not images:
        raise SpecError(path, "no images")
    names = list(images)
    models = list(images[names[0]].get("models", {}))
    fig = Figure(figsize=(2.6 * max(1, len(models)), 2.1 * len(names)),
                 layout="constrained")
    axes, overlaid = [], False
    for i, name in enumerate(names):
        entry = images[name]
        try:
            picture = read_ppm(os.path.join(run.run_dir, entry["image"]))
            cols, rows, patch = entry["cols"], entry["rows"], entry["patch_px"]
        except (KeyError, TypeError):
            raise SpecError(path, f"image '{name}': missing image, cols, rows or "
                            "patch_px") from None
        grids = {model: np.array([np.nan if v is None else v for v in m["p"]],
                                 dtype=float).reshape(rows, cols)
                 for model, m in entry["models"].items()}
        overlaid |= any(model in grids for model in models)
        row, (x0, y0), (w, h), scale = grasp_map_row(picture, grids, models, rows, cols,
                                                         patch)
        ax = fig.add_subplot(len(names), 1, i + 1)
        axes.append(ax)
        ax.imshow(row, interpolation="none")  # vector files embed the pixels as they are
        for j, model in enumerate(models):
            m = entry["models"].get(model)
            if m is None:
                continue
            left = j * (w + GRASP_MAP_GAP) - x0
            truth = entry.get("truth", [])
            if truth:
                ax.scatter([t[0] * scale + left for t in truth],
                           [t[1] * scale - y0 for t in truth],
                           marker="o", s=12, color="#ff7f0e", edgecolors="black",
                           linewidths=0.4, label=None if j else "labelled grasp point")
            top = m.get("top", [])
            if top:
                ax.scatter([t[0] * scale + left for t in top], [t[1] * scale - y0 for t in top],
                           marker="x", s=22, color="white", linewidths=1.4,
                           label=None if j else "model's best points")
        ax.set_frame_on(False)
        for j in range(len(models)):  # a frame around each panel
            ax.add_patch(Rectangle(
                (j * (w + GRASP_MAP_GAP) - 0.5, -0.5), w, h, fill=False, linewidth=0.8,
                edgecolor="black"))
        ax.set_xlim(-0.5, row.shape[1] - 0.5)
        ax.set_ylim(row.shape[0] - 0.5, -0.5)
        ax.set_yticks([])
        if i == 0:
            ax.xaxis.tick_top()
            ax.set_xticks([j * (w + GRASP_MAP_GAP) + w / 2 for j in range(len(models))],
                          models, fontsize="small")
            ax.tick_params(axis="x", length=0)
        else:
            ax.set_xticks([])
        ax.set_ylabel(entry.get("class", name), fontsize="small")
        if i == 0 and ax.get_legend_handles_labels()[0]:
            ax.legend(loc="upper left", fontsize="x-small", facecolor="0.85", framealpha=0.9)
    if overlaid:
        fig.colorbar(ScalarMappable(Normalize(0, 1), "viridis"), ax=axes, shrink=0.5, alpha=0.55,
                     label="P(grasp point) per patch")
    fig.suptitle(spec["title"])
    return fig


def draw_segmentation_example(run, spec):
    """The example scene's points in the image plane: truth, then each method."""
    methods = spec["methods"]
    if not isinstance(methods, list) or not methods:
        raise run.error(spec, "methods must be a non-empty list")
    tables = {}
    for method in methods:
        table = run.table({"table": os.path.join(spec["dir"], f"{method}.csv")})
        table.check_columns(("u", "v", "object", "hypothesis"))
        tables[method] = table
    first = tables[methods[0]]
    panels = [("truth", first, "object")] + [(m, tables[m], "hypothesis") for m in methods]
    fig = Figure(figsize=(3.4 * len(panels), 3.2), layout="constrained")
    cmap = matplotlib.colormaps["tab10"]
    for k, (title, table, column) in enumerate(panels):
        ax = fig.add_subplot(1, len(panels), k + 1)
        us = [table.number(r, "u") for r in table.rows]
        vs = [table.number(r, "v") for r in table.rows]
        labels = [table.number(r, column) for r in table.rows]
        distinct = sorted({lab for lab in labels if lab is not None and lab >= 0})
        index = {lab: i for i, lab in enumerate(distinct)}
        colours = [cmap(index[lab] % 10) if lab is not None and lab >= 0 else (0.7, 0.7, 0.7, 1)
                   for lab in labels]
        ax.scatter(us, vs, c=colours, s=1.5, marker="s", linewidths=0)
        ax.invert_yaxis()
        ax.set_aspect("equal")
        ax.set(xticks=[], yticks=[])
        ax.set_title(f"{title} ({len(distinct)} labels)", fontsize="small")
    fig.suptitle(spec["title"])
    return fig


def draw_confusion(run, spec):
    """Confusion matrices (rows: true class, columns: predicted; colour: share
    of the row, text: count), one panel per facet value."""
    facet = spec.get("facet")
    table, rows = run.select(spec, ["true_object", "predicted", "count", facet])
    labels = []
    for row in rows:
        for column in ("true_object", "predicted"):
            if row.cells[column] not in labels:
                labels.append(row.cells[column])
    labels.sort()
    position = {label: i for i, label in enumerate(labels)}
    facets = group_rows(rows, facet) if facet else {None: rows}
    size = 1.2 + 0.42 * len(labels)
    fig = Figure(figsize=(size * len(facets) + 0.6, size + 0.6), layout="constrained")
    axes = fig.subplots(1, len(facets), squeeze=False)
    for ax, (facet_value, facet_rows) in zip(axes[0], facets.items()):
        counts = np.zeros((len(labels), len(labels)))
        for row in facet_rows:
            counts[position[row.cells["true_object"]],
                   position[row.cells["predicted"]]] += table.number(row, "count")
        totals = counts.sum(axis=1, keepdims=True)
        share = np.divide(counts, totals, out=np.zeros_like(counts), where=totals > 0)
        ax.imshow(share, cmap="Blues", vmin=0, vmax=1)
        for i in range(len(labels)):
            for j in range(len(labels)):
                if counts[i, j]:
                    ax.text(j, i, f"{counts[i, j]:g}", ha="center", va="center",
                            fontsize="x-small",
                            color="white" if share[i, j] > 0.6 else "black")
        ax.set_xticks(range(len(labels)))
        ax.set_xticklabels(labels, rotation=60, ha="right", rotation_mode="anchor",
                           fontsize="x-small")
        ax.set_yticks(range(len(labels)))
        ax.set_yticklabels(labels, fontsize="x-small")
        ax.set_xlabel("recognised as")
        if facet:
            ax.set_title(facet_title(facet, facet_value), fontsize="small")
    axes[0][0].set_ylabel("true object")
    fig.suptitle(spec["title"])
    return fig


def draw_curves(run, spec):
    """Lines of y over x per series (with an optional band), optionally faceted."""
    series, facet = spec["series"], spec.get("facet")
    low, high = spec.get("low"), spec.get("high")
    table, rows = run.select(spec, [spec["x"], spec["y"], series, facet, low, high])
    colors = {value: color(i) for i, value in enumerate(group_rows(rows, series))}
    facets = group_rows(rows, facet) if facet else {None: rows}
    fig = Figure(figsize=(4.6 * len(facets) + 0.6, 4.2), layout="constrained")
    axes = fig.subplots(1, len(facets), sharex=True, sharey=True, squeeze=False)
    for ax, (facet_value, facet_rows) in zip(axes[0], facets.items()):
        for value, series_rows in group_rows(facet_rows, series).items():
            points = sorted(
                (table.number(r, spec["x"]), table.number(r, spec["y"]),
                 table.number(r, low) if low else None,
                 table.number(r, high) if high else None)
                for r in series_rows
                if table.number(r, spec["x"]) is not None
                and table.number(r, spec["y"]) is not None)
            xs = [p[0] for p in points]
            ax.plot(xs, [p[1] for p in points], color=colors[value], label=human(value))
            band = [(p[0], p[2], p[3]) for p in points if p[2] is not None and p[3] is not None]
            if band:
                ax.fill_between([b[0] for b in band], [b[1] for b in band],
                                [b[2] for b in band], color=colors[value], alpha=0.15,
                                linewidth=0)
        ax.set_xlabel(spec["xlabel"])
        ax.grid(True, linewidth=0.3)
        ax.legend(fontsize="small")
        if facet:
            ax.set_title(str(facet_value))
    axes[0][0].set_ylabel(spec["ylabel"])
    fig.suptitle(spec["title"])
    return fig


def read_json(run, spec, key):
    """The JSON file named by the figure's ``key``."""
    path = os.path.join(run.run_dir, spec[key])
    try:
        with open(path, encoding="utf-8") as stream:
            return json.load(stream)
    except OSError as error:
        raise SpecError(path, error.strerror or str(error)) from None
    except (json.JSONDecodeError, UnicodeDecodeError) as error:
        raise SpecError(path, f"invalid JSON: {error}") from None


def frame_grid(frames, values):
    """A cols x rows image (origin lower) of per-cell values."""
    cols, rows = frames["cols"], frames["rows"]
    return np.asarray(values, dtype=float).reshape(rows, cols)


def cell_xy(frames, cells):
    """Column and row coordinates of cell indices."""
    cols = frames["cols"]
    return [c % cols for c in cells], [c // cols for c in cells]


def draw_map(ax, frames, p, title):
    """p(occ) as an image with the truth's outline."""
    image = ax.imshow(frame_grid(frames, p), origin="lower", cmap="gray_r", vmin=0.0,
                      vmax=1.0, interpolation="nearest")
    ax.contour(frame_grid(frames, frames["truth"]), levels=[0.5], colors="tab:red",
               linewidths=0.6)
    ax.set(title=title, xticks=[], yticks=[])
    return image


def draw_exploration_plan(run, spec):
    """The first plan over the map it was made on."""
    plan, frames = read_json(run, spec, "plan"), read_json(run, spec, "frames")
    if not frames.get("frames"):
        raise SpecError(spec["frames"], "no frames")
    fig = Figure(figsize=(5.6, 5.2), layout="constrained")
    ax = fig.add_subplot()
    image = draw_map(ax, frames, frames["frames"][0]["p"], spec["title"])
    fig.colorbar(image, ax=ax, shrink=0.8, label="p(occ)")
    if plan.get("kind") == "stc":
        cc = plan["coarse_cols"]
        for a, b in plan["tree_edges"]:
            ax.plot([2 * (a % cc) + 0.5, 2 * (b % cc) + 0.5],
                    [2 * (a // cc) + 0.5, 2 * (b // cc) + 0.5], color="tab:green",
                    linewidth=1.2)
        xs, ys = cell_xy(frames, plan["path"])
        ax.plot(xs, ys, color="tab:blue", linewidth=0.7, label="circumnavigation")
    elif plan.get("kind") == "prm":
        nodes = plan["nodes"]
        xs, ys = cell_xy(frames, nodes)
        for i, j in plan["edges"]:
            ax.plot([xs[i], xs[j]], [ys[i], ys[j]], color="tab:gray", linewidth=0.3)
        utility = [u if u is not None else np.nan for u in plan["utility"]]
        marks = ax.scatter(xs, ys, c=utility, cmap="viridis", s=14, zorder=3)
        fig.colorbar(marks, ax=ax, shrink=0.8, label="utility")
        px, py = cell_xy(frames, [nodes[0]] + plan["path"])
        ax.plot(px, py, color="tab:blue", linewidth=1.5, label="chosen path")
    else:
        raise SpecError(spec["plan"], "kind must be stc or prm")
    ax.plot(*cell_xy(frames, [plan.get("entry", plan.get("nodes", [0])[0])]), marker="o",
            color="tab:orange", label="arm")
    ax.legend(loc="upper right", fontsize="small")
    return fig


def draw_exploration_frames(run, spec):
    """A strip of map frames; optionally also an animated GIF."""
    frames = read_json(run, spec, "frames")
    shots = frames.get("frames", [])
    if not shots:
        raise SpecError(spec["frames"], "no frames")
    columns = min(len(shots) + 1, 6)
    rows = (len(shots) + 1 + columns - 1) // columns
    fig = Figure(figsize=(2.6 * columns, 2.7 * rows), layout="constrained")
    for k, shot in enumerate(shots):
        ax = fig.add_subplot(rows, columns, k + 1)
        draw_map(ax, frames, shot["p"], f"step {shot['step']}")
        if shot["visited"]:
            ax.plot(*cell_xy(frames, shot["visited"]), ".", color="tab:blue", markersize=2)
        if shot["plan"]:
            ax.plot(*cell_xy(frames, shot["plan"]), color="tab:orange", linewidth=0.8)
    ax = fig.add_subplot(rows, columns, len(shots) + 1)
    ax.imshow(frame_grid(frames, frames["truth"]), origin="lower", cmap="gray_r",
              interpolation="nearest")
    ax.set(title="ground truth", xticks=[], yticks=[])
    fig.suptitle(spec["title"] + " (grey: p(occ); red: true outline; blue: touched; "
                 "orange: plan ahead)")
    if spec.get("gif"):
        write_gif(run, spec, frames, shots)
    return fig


def write_gif(run, spec, frames, shots):
    """<name>.gif: one frame per shot."""
    from matplotlib.animation import PillowWriter
    import matplotlib.pyplot as plt
    out = os.path.join(run.run_dir, "figures", spec["name"] + ".gif")
    fig, ax = plt.subplots(figsize=(4.2, 4.2))
    writer = PillowWriter(fps=2)
    try:
        with writer.saving(fig, out, dpi=80):
            for shot in shots:
                ax.clear()
                draw_map(ax, frames, shot["p"], f"{spec['title']}: step {shot['step']}")
                if shot["visited"]:
                    ax.plot(*cell_xy(frames, shot["visited"]), ".", color="tab:blue",
                            markersize=3)
                if shot["plan"]:
                    ax.plot(*cell_xy(frames, shot["plan"]), color="tab:orange", linewidth=1)
                writer.grab_frame()
    except OSError as error:
        raise SpecError(out, error.strerror or str(error)) from None
    finally:
        plt.close(fig)


# kind -> (drawing function, required keys, optional keys)
KINDS = {
    "roc": (draw_roc, {"table", "series", "title"},
            {"filter", "label_format", "facet"}),
    "box": (draw_box, {"table", "value", "group", "title", "ylabel"},
            {"hue", "filter"}),
    "bar_ci": (draw_bar_ci, {"table", "group", "title", "ylabel"},
               {"hue", "filter"}),
    "occupancy_example": (draw_occupancy_example, {"table", "row", "title"},
                          set()),
    "occupancy_map": (draw_occupancy_map, {"table", "title"}, set()),
    "height_example": (draw_height_example, {"table", "title"}, set()),
    "scatter": (draw_scatter, {"table", "x", "y", "title", "xlabel", "ylabel"},
                {"series", "filter", "label_format", "logx", "logy", "fit"}),
    "completion_example": (draw_completion_example,
                           {"points", "meshes", "title"}, set()),
    "grasp_maps": (draw_grasp_maps, {"maps", "title"}, set()),
    "confusion": (draw_confusion, {"table", "title"}, {"facet", "filter"}),
    "segmentation_example": (draw_segmentation_example, {"dir", "methods", "title"}, set()),
    "curves": (draw_curves, {"table", "x", "y", "series", "title", "xlabel", "ylabel"},
               {"low", "high", "facet", "filter"}),
    "exploration_plan": (draw_exploration_plan, {"plan", "frames", "title"}, set()),
    "exploration_frames": (draw_exploration_frames, {"frames", "title"}, {"gif"}),
}
KEY_TYPES = {"filter": dict, "row": int, "logx": bool, "logy": bool, "gif": bool,
             "methods": list}
TYPE_NAMES = {str: "a string", dict: "an object", int: "an integer",
              bool: "a boolean", list: "a list"}


def has_type(value, expected):
    """isinstance that does not count booleans as integers."""
    if expected is int and isinstance(value, bool):
        return False
    return isinstance(value, expected)


def check_figure(run, spec):
    """Fail unless one figure entry has a known kind and well-typed keys."""
    kind = spec.get("kind")
    if kind not in KINDS:
        raise run.error(spec, f"unknown kind {json.dumps(kind)}")
    _, required, optional = KINDS[kind]
    missing = sorted(required - spec.keys())
    if missing:
        raise run.error(spec, f"missing key '{missing[0]}'")
    unknown = sorted(spec.keys() - required - optional - {"name", "kind"})
    if unknown:
        raise run.error(spec, f"unknown key '{unknown[0]}' for kind '{kind}'")
    for key, value in spec.items():
        expected = KEY_TYPES.get(key, str)
        if not has_type(value, expected):
            raise run.error(spec, f"key '{key}' must be {TYPE_NAMES[expected]}")
    for column, value in spec.get("filter", {}).items():
        values = value if isinstance(value, list) else [value]
        if not values or not all(isinstance(v, (str, int, float)) for v in values):
            raise run.error(spec, f"filter value for '{column}' must be a scalar "
                            "or a list of scalars")


def load_spec(run):
    """The validated list of figure entries of figures.json."""
    try:
        with open(run.spec_path, encoding="utf-8") as stream:
            document = json.load(stream)
    except OSError as error:
        raise SpecError(run.spec_path, error.strerror or str(error)) from None
    except (json.JSONDecodeError, UnicodeDecodeError) as error:
        raise SpecError(run.spec_path, f"invalid JSON: {error}") from None
    figures = document.get("figures") if isinstance(document, dict) else None
    if not isinstance(figures, list):
        raise SpecError(run.spec_path, "top level must be {\"figures\": [...]}")
    labels = document.get("labels", {})
    if not isinstance(labels, dict) or not all(isinstance(v, str) for v in labels.values()):
        raise SpecError(run.spec_path, "\"labels\" must map names to texts")
    LABELS.clear()
    LABELS.update(labels)
    names = set()
    for position, spec in enumerate(figures):
        if not isinstance(spec, dict):
            raise SpecError(run.spec_path, f"figure #{position} is not an object")
        name = spec.get("name")
        if not isinstance(name, str) or not NAME_PATTERN.fullmatch(name):
            raise SpecError(run.spec_path, f"figure #{position}: bad name "
                            f"{json.dumps(name)}")
        if name in names:
            raise SpecError(run.spec_path, f"duplicate figure name '{name}'")
        names.add(name)
        check_figure(run, spec)
    return figures


def save(fig, out_dir, name):
    """Write <name>.png and <name>.svg atomically (temporary file + rename)."""
    for extension in FORMATS:
        final = os.path.join(out_dir, f"{name}.{extension}")
        temporary = os.path.join(out_dir, f".{name}.{os.getpid()}.{extension}")
        metadata = {"Date": None} if extension == "svg" else None
        try:
            fig.savefig(temporary, format=extension, dpi=DPI, metadata=metadata,
                        bbox_inches="tight")
            os.replace(temporary, final)
        except OSError as error:
            raise SpecError(final, error.strerror or str(error)) from None
        finally:
            if os.path.exists(temporary):
                os.remove(temporary)


def make_figures(run_dir):
    """Validate the spec, then draw and save every figure."""
    run = Run(run_dir)
    figures = load_spec(run)
    out_dir = os.path.join(run_dir, "figures")
    try:
        os.makedirs(out_dir, exist_ok=True)
    except OSError as error:
        raise SpecError(out_dir, error.strerror or str(error)) from None
    matplotlib.rcParams["svg.hashsalt"] = "tabletop"  # reproducible SVG ids
    for spec in figures:
        draw = KINDS[spec["kind"]][0]
        save(draw(run, spec), out_dir, spec["name"])


def main(argv):
    """Command-line entry point; returns the exit status."""
    if len(argv) != 2:
        print("usage: plot.py RUN_DIR", file=sys.stderr)
        return 2
    try:
        make_figures(argv[1])
    except SpecError as error:
        print(f"plot.py: {error}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
