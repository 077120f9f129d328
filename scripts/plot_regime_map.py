#!/usr/bin/python3
"""Regime maps of a rubsim sweep (docs/sweeps.md): the rub state over two swept parameters beside
the peak contact force, as a PNG.

    /usr/bin/python3 scripts/plot_regime_map.py SUMMARY.h5 [OTHER.h5 ...] [--x NAME] [--y NAME]
        [--state final|dominant] [--fix NAME=VALUE ...] [--labels A,B,...] [--log-force]
        [--size W,H] -o OUT.png

SUMMARY.h5 is the summary.h5 of `rubsim sweep` (datasets summary/<column>, one element per
case). Each file gives one row of two panels: left the rub state per case (colour per state, the
state's short name in the cell: NC no contact, PR partial rub, FAR synchronous full annular rub,
BW backward whirl, U unclassified, x a case that failed), right the peak contact force
la_N [N] (colour map, value in the cell). Several files (e.g. uncontrolled and controlled, with
--labels) are drawn one below the other with the same axes and force scale.

The axes are the swept parameters with more than one value: --x and --y pick two (default: the
first two in the sweep's order; a sweep of one parameter gives a strip). Further parameters with
several values must be fixed with --fix NAME=VALUE (the cases at the nearest value are drawn).
Errors (missing file, column or parameter) name the file and exit with status 1. Needs Debian's
python3-matplotlib, python3-h5py and python3-numpy.
"""
import argparse
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import BoundaryNorm, ListedColormap, LogNorm, Normalize  # noqa: E402
import numpy as np  # noqa: E402

# Rub-state codes of rotor/rub_state.h (summary/<state>_code), their short names and colours.
STATES = [("NC", "no contact", "#d9d9d9"), ("PR", "partial rub", "#fdb863"),
          ("FAR", "synchronous full annular rub", "#5e9ed6"), ("BW", "backward whirl", "#d6604d"),
          ("U", "unclassified", "#b2abd2")]


class MapError(Exception):
    """A user-facing error: printed as `plot_regime_map.py: error: ...`, exit status 1."""


def text(x):
    return x.decode() if isinstance(x, bytes) else str(x)


def read_summary(path):
    """The summary's columns (name -> numpy array), units, and the swept parameter names."""
    if not os.path.isfile(path):
        raise MapError("%s: no such file" % path)
    try:
        f = h5py.File(path, "r")
    except OSError as e:
        raise MapError("%s: cannot open as HDF5 (%s)" % (path, e))
    with f:
        if "summary" not in f:
            raise MapError("%s: no group 'summary' (not a rubsim sweep summary)" % path)
        g = f["summary"]
        cols, units = {}, {}
        for name in g:
            d = g[name]
            v = d[()]
            if v.dtype.kind in ("O", "S"):
                v = np.array([text(x) for x in v])
            cols[name] = v
            units[name] = text(d.attrs["unit"]) if "unit" in d.attrs else ""
        params = [text(x) for x in f.attrs["parameters"]] if "parameters" in f.attrs else []
    return cols, units, params


def axis_label(name, units):
    u = units.get(name, "")
    return name if u in ("", "-") else "%s [%s]" % (name, u)


def select(path, cols, params, a):
    """The cases to draw, the x and y parameter names."""
    varying = [p for p in params if len(np.unique(cols[p])) > 1]
    for p in (a.x, a.y):
        if p and p not in params:
            raise MapError("%s: no swept parameter '%s' (parameters: %s)" % (path, p, ", ".join(params)))
    x = a.x or (varying[0] if varying else (params[0] if params else None))
    if x is None:
        raise MapError("%s: the sweep has no parameters" % path)
    y = a.y or next((p for p in varying if p != x), None)
    keep = np.ones(len(cols["case"]), dtype=bool)
    fixed = {}
    for item in a.fix or []:
        name, _, value = item.partition("=")
        if name not in params:
            raise MapError("%s: --fix %s: no swept parameter '%s'" % (path, item, name))
        try:
            fixed[name] = float(value)
        except ValueError:
            raise MapError("--fix %s: expected NAME=VALUE with a number" % item)
    for p in varying:
        if p in (x, y):
            continue
        if p not in fixed:
            raise MapError("%s: parameter '%s' takes several values; fix it with --fix %s=VALUE "
                           "or plot it with --x/--y" % (path, p, p))
        values = np.unique(cols[p])
        nearest = values[np.argmin(np.abs(values - fixed[p]))]
        keep &= cols[p] == nearest
    return keep, x, y


def grid(cols, keep, x, y, values):
    """values on the grid of unique x (columns) and y (rows); NaN where no case."""
    xs = np.unique(cols[x][keep])
    ys = np.unique(cols[y][keep]) if y else np.array([0.0])
    z = np.full((len(ys), len(xs)), np.nan)
    for k in np.nonzero(keep)[0]:
        i = np.searchsorted(ys, cols[y][k]) if y else 0
        j = np.searchsorted(xs, cols[x][k])
        z[i, j] = values[k]
    return xs, ys, z


def edges(v):
    """Cell edges around the (sorted) values, for pcolormesh: midpoints, ends mirrored."""
    if len(v) == 1:
        return np.array([v[0] - 0.5, v[0] + 0.5]) if v[0] == 0 else np.array([v[0] * 0.9, v[0] * 1.1])
    mid = (v[1:] + v[:-1]) / 2
    return np.concatenate([[v[0] - (mid[0] - v[0])], mid, [v[-1] + (v[-1] - mid[-1])]])


def draw(fig, axes, path, label, a, force_norm):
    cols, units, params = read_summary(path)
    state_column = a.state + "_state_code"
    for need in ("case", "status", state_column, "peak_force"):
        if need not in cols:
            raise MapError("%s: summary has no column '%s' (the sweep needs a `rub` section and "
                           "the quantity in `summary`)" % (path, need))
    keep, x, y = select(path, cols, params, a)
    codes = cols[state_column].astype(float)
    failed = cols["status"] != "ok"
    codes[failed & (codes < 0)] = np.nan
    xs, ys, zs = grid(cols, keep, x, y, codes)
    _, _, zf = grid(cols, keep, x, y, cols["peak_force"].astype(float))
    _, _, zbad = grid(cols, keep, x, y, failed.astype(float))
    ex, ey = edges(xs), edges(ys)
    title = (label + ": " if label else "") + a.state + " rub state"
    ax = axes[0]
    cmap = ListedColormap([c for _, _, c in STATES])
    ax.pcolormesh(ex, ey, np.ma.masked_invalid(zs), cmap=cmap,
                  norm=BoundaryNorm(np.arange(-0.5, len(STATES) + 0.5), len(STATES)),
                  edgecolors="white", linewidth=1.0)
    for i, yv in enumerate(ys):
        for j, xv in enumerate(xs):
            s = "x" if zbad[i, j] == 1 else ("" if np.isnan(zs[i, j]) else STATES[int(zs[i, j])][0])
            ax.text(xv, yv, s, ha="center", va="center", fontsize=9)
    ax.set_title(title, fontsize=10)
    ax2 = axes[1]
    mesh = ax2.pcolormesh(ex, ey, np.ma.masked_invalid(zf), cmap="viridis", norm=force_norm,
                          edgecolors="white", linewidth=1.0)
    for i, yv in enumerate(ys):
        for j, xv in enumerate(xs):
            if not np.isnan(zf[i, j]):
                ax2.text(xv, yv, "%.3g" % zf[i, j], ha="center", va="center", fontsize=8,
                         color="white" if force_norm(zf[i, j]) < 0.6 else "black")
    fig.colorbar(mesh, ax=ax2, label="peak la_N [N]")
    ax2.set_title((label + ": " if label else "") + "peak contact force", fontsize=10)
    for axis in axes:
        axis.set_xlabel(axis_label(x, units))
        if y:
            axis.set_ylabel(axis_label(y, units))
        else:
            axis.set_yticks([])
        axis.set_xticks(xs)
        if y:
            axis.set_yticks(ys)
        axis.tick_params(labelsize=8)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("summary", nargs="+", help="summary.h5 of rubsim sweep (one row of panels each)")
    p.add_argument("--x", help="parameter on the x axis (default: the first swept one)")
    p.add_argument("--y", help="parameter on the y axis (default: the second swept one)")
    p.add_argument("--state", choices=("final", "dominant"), default="final",
                   help="which rub state: of the last revolution (default) or of most revolutions")
    p.add_argument("--fix", action="append", help="NAME=VALUE for a further swept parameter")
    p.add_argument("--labels", help="one text per file, comma-separated (e.g. uncontrolled,controlled)")
    p.add_argument("--log-force", action="store_true", help="logarithmic force colour scale")
    p.add_argument("--size", default="1200,500", help="image size W,H in pixels (default 1200,500)")
    p.add_argument("--dpi", type=int, default=100)
    p.add_argument("-o", "--output", required=True, help="PNG file to write")
    a = p.parse_args(argv)
    try:
        w, h = (int(v) for v in a.size.split(","))
    except ValueError:
        p.error("--size takes W,H in pixels")
    labels = a.labels.split(",") if a.labels else [None] * len(a.summary)
    if len(labels) != len(a.summary):
        p.error("--labels needs %d texts for %d files" % (len(a.summary), len(a.summary)))
    try:
        # One force scale for every file, so that the maps compare.
        peaks = []
        for path in a.summary:
            cols, _, _ = read_summary(path)
            if "peak_force" in cols:
                peaks.extend(v for v in cols["peak_force"].astype(float) if np.isfinite(v))
        top = max(peaks) if peaks else 1.0
        if a.log_force:
            positive = [v for v in peaks if v > 0]
            norm = LogNorm(vmin=min(positive) if positive else 1e-3, vmax=max(top, 1e-3), clip=True)
        else:
            norm = Normalize(vmin=0.0, vmax=top if top > 0 else 1.0)
        fig = plt.figure(figsize=(w / a.dpi, h / a.dpi), dpi=a.dpi)
        n = len(a.summary)
        for k, (path, label) in enumerate(zip(a.summary, labels)):
            axes = [fig.add_subplot(n, 2, 2 * k + 1), fig.add_subplot(n, 2, 2 * k + 2)]
            draw(fig, axes, path, label, a, norm)
        handles = [matplotlib.patches.Patch(color=c, label="%s %s" % (s, name)) for s, name, c in STATES]
        fig.legend(handles=handles, loc="lower center", ncol=len(STATES), fontsize=8, frameon=False)
        fig.tight_layout(rect=(0, 0.06, 1, 1))
        fig.savefig(a.output, dpi=a.dpi)  # no bbox_inches: the image is exactly W x H
    except MapError as e:
        print("plot_regime_map.py: error: %s" % e, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
