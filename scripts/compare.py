#!/usr/bin/python3
"""Side-by-side summary of two rubsim runs (e.g. uncontrolled A and controlled B) at one contact.

    /usr/bin/python3 scripts/compare.py A.h5 B.h5 --contact NAME [--t-split T]
        [--clearance C] [--body NAME --columns X,Y] [--json [FILE]]

For each run, over the whole run and, with --t-split, before (t < T) and after (t >= T):
  peak force      max of la_N (average force La_N/dt) [N] over the output rows
  mean force      mean of la_N over the output rows [N]
  peak deflection max of clearance - g_N [m] (the clearance from --clearance, the contact's
                  Description or the stored scenario); with --body/--columns the max radius
                  sqrt(x^2 + y^2) of those position columns instead
  contact time    fraction of the output rows with active > 0.5 [-]
and the reduction of B against A in percent, 100 (A - B) / A. Columns are found by their
`Column Label` text. The table is printed aligned; --json prints (or writes to FILE) the same
numbers as JSON. Errors (missing file, group or column) name the file and group, exit 1.
"""
import argparse
import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot import PlotError, Series, body_xy, clearance_of, find_contact, open_h5  # noqa: E402

METRICS = (("peak force", "peak_force_N", "N"),
           ("mean force", "mean_force_N", "N"),
           ("peak deflection", "peak_deflection_m", "m"),
           ("contact time", "contact_fraction", "-"))


def window_stats(t, la, defl, active, mask):
    n = int(mask.sum())
    if n == 0:
        return {"rows": 0, "peak_force_N": None, "mean_force_N": None,
                "peak_deflection_m": None, "contact_fraction": None}
    return {"rows": n,
            "peak_force_N": float(np.max(la[mask])),
            "mean_force_N": float(np.mean(la[mask])),
            "peak_deflection_m": None if defl is None else float(np.max(defl[mask])),
            "contact_fraction": float(np.mean(active[mask] > 0.5))}


def summarize(path, a):
    with open_h5(path) as f:
        contact = find_contact(f, a.contact)
        s = Series(f, contact)
        t, g, la, active = s.t, s.col("g_N"), s.col("la_N"), s.col("active")
        clearance = clearance_of(f, contact, a.clearance)
        if a.body:
            tb, x, y, _ = body_xy(f, a.body, a.columns)
            if len(tb) != len(t):
                raise PlotError("%s: /objects/%s has %d rows, /%s has %d"
                                % (path, a.body, len(tb), contact, len(t)))
            defl, source = np.hypot(x, y), "radius of %s %s" % (a.body, a.columns or "x,y")
        elif clearance is not None:
            defl, source = clearance - g, "clearance - g_N"
        else:
            defl, source = None, "unknown (give --clearance)"
    windows = {"all": np.ones_like(t, dtype=bool)}
    if a.t_split is not None:
        windows["before"] = t < a.t_split
        windows["after"] = t >= a.t_split
    return {"file": path, "contact": contact, "clearance_m": clearance,
            "deflection_from": source, "t_end_s": float(t[-1]) if len(t) else None,
            "windows": {k: window_stats(t, la, defl, active, m) for k, m in windows.items()}}


def reduction(va, vb):
    if va is None or vb is None or va == 0 or not math.isfinite(va):
        return None
    r = 100.0 * (va - vb) / va
    return 0.0 if r == 0 else r  # no "-0.0 %"


def fmt(v, unit):
    if v is None:
        return "n/a"
    if unit == "m":
        return "%.4g mm" % (1e3 * v)
    if unit == "-":
        return "%.4g" % v
    return "%.4g %s" % (v, unit)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("a", help="run A (e.g. uncontrolled)")
    p.add_argument("b", help="run B (e.g. controlled)")
    p.add_argument("--contact", help="contact name (links/NAME); default: the first contact")
    p.add_argument("--t-split", type=float, help="split time T [s], e.g. the controller's activation")
    p.add_argument("--clearance", type=float, help="radial clearance [m]")
    p.add_argument("--body", help="deflection from this body's positions (objects/NAME)")
    p.add_argument("--columns", help="X,Y columns of --body: indices or label text")
    p.add_argument("--json", nargs="?", const="-", help="print the summary as JSON (or write FILE)")
    a = p.parse_args(argv)
    try:
        sa, sb = summarize(a.a, a), summarize(a.b, a)
    except PlotError as e:
        print("compare.py: error: %s" % e, file=sys.stderr)
        return 1
    red = {w: {key: reduction(sa["windows"][w][key], sb["windows"][w][key])
               for _, key, _ in METRICS} for w in sa["windows"]}
    result = {"A": sa, "B": sb, "reduction_percent": red, "t_split_s": a.t_split}
    if a.json:
        out = json.dumps(result, indent=2)
        if a.json == "-":
            print(out)
        else:
            with open(a.json, "w") as fh:
                fh.write(out + "\n")
    if a.json != "-":
        rows = [("quantity", "window", "A", "B", "reduction B vs A")]
        for name, key, unit in METRICS:
            for w in sa["windows"]:
                r = red[w][key]
                rows.append((name, w, fmt(sa["windows"][w][key], unit),
                             fmt(sb["windows"][w][key], unit),
                             "n/a" if r is None else "%.1f %%" % (r if round(r, 1) != 0 else 0.0)))
        widths = [max(len(r[i]) for r in rows) for i in range(5)]
        print("A: %s  (%s, deflection: %s)" % (sa["file"], sa["contact"], sa["deflection_from"]))
        print("B: %s  (%s, deflection: %s)" % (sb["file"], sb["contact"], sb["deflection_from"]))
        if a.t_split is not None:
            print("before: t < %g s, after: t >= %g s" % (a.t_split, a.t_split))
        for k, r in enumerate(rows):
            print("  ".join(c.ljust(widths[i]) if i < 2 else c.rjust(widths[i])
                            for i, c in enumerate(r)))
            if k == 0:
                print("  ".join("-" * wd for wd in widths))
    return 0


if __name__ == "__main__":
    sys.exit(main())
