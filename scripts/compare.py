#!/usr/bin/python3
"""Side-by-side summary of two rubsim runs (e.g. uncontrolled A and controlled B) at one contact.

    /usr/bin/python3 scripts/compare.py A.h5 [B.h5] [--contact NAME] [--t-split T | --t-load T]
        [--clearance C] [--node N | --body NAME [--columns X,Y]] [--relative] [--json [FILE]]
        [--markdown FILE]

For each run, over the whole run and before (t < T) and after (t >= T) the split time T:
  peak force      max of la_N (average force over the output interval) [N] over the output rows
  mean force      mean of la_N over the output rows [N]
  peak deflection max of the rotor deflection [m]: the radius of the rotor centre at the bearing
                  in world coordinates (rub scenarios: the FE node at the bearing, as
                  scripts/plot.py --what deflection; --body/--columns: those positions), with
                  --relative relative to the ring centre; clearance - g_N when no positions
                  are known
  contact time    fraction of the output rows with active > 0.5 [-]
  rub state       from observers/rub_state: the revolutions of the window (all: from the first
                  revolution with contact on, as `rubsim run` prints it; before: those that end
                  by T; after: those that start at or after T), the dominant state (most
                  revolutions; a tie goes to the later one), the last revolution's state, whirl
                  ratio, peak and mean force, and the peak deflection over the last
                  revolution's rows (the settled levels the thesis quotes)
and the reduction of B against A in percent, 100 (A - B) / A, for every number.

The split time T: --t-split T; else the first activation of a controller in either file
(controllers/<name>/data, the first row with active > 0.5, e.g. the cascade of the active
auxiliary bearing); else the load time --t-load T; else there is no split (the whole run only).
With one file only its column is printed. Columns are found by their `Column Label` text. The
table is printed aligned; --json prints (or writes to FILE) the same numbers as JSON;
--markdown writes the window after the split as a Markdown table (scripts/validation_plots puts
these into docs/validation.md). Errors (missing file, group or column) name the file and group
and exit with status 1.
"""
import argparse
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot import (PlotError, Series, clearance_of, controller_on, find_contact,  # noqa: E402
                  open_h5, orbit_of, rub_states)
import numpy as np  # noqa: E402  (plot.py has checked that the modules are there)

METRICS = (("peak force", "peak_force_N", "N"),
           ("mean force", "mean_force_N", "N"),
           ("peak deflection", "peak_deflection_m", "m"),
           ("contact time", "contact_fraction", "-"),
           ("last rev. peak force", "last_peak_force_N", "N"),
           ("last rev. mean force", "last_mean_force_N", "N"),
           ("last rev. peak deflection", "last_peak_deflection_m", "m"))
STATE_ROWS = (("revolutions", "revolutions"), ("dominant state", "dominant_state"),
              ("last rev. state", "last_state"), ("last rev. whirl ratio", "last_whirl_ratio"))


def deflection_of(f, contact, clearance, a):
    """(rotor deflection per output row [m], where it came from) or (None, why not)."""
    try:
        o = orbit_of(f, contact, a)
        xy, frame = o.pick(a.relative)
        return np.hypot(xy[:, 0], xy[:, 1]), "|r| of %s, %s" % (o.source, frame), o.t
    except PlotError as e:
        if a.body or a.node is not None or a.node_frame:
            raise
        if clearance is None:
            return None, "unknown (%s; give --clearance)" % e, None
        return None, "clearance - g_N", None


def rub_window(table, names, mask):
    """The rub state over the revolutions selected by mask (rows of observers/rub_state)."""
    if table is None or not mask.any():
        return {"revolutions": 0, "counts": {}, "dominant_state": None, "last_state": None,
                "last_whirl_ratio": None, "last_peak_force_N": None, "last_mean_force_N": None,
                "last_revolution_s": None}
    state = table.col("state").astype(int)[mask]
    counts = {nm: int(np.count_nonzero(state == c)) for c, nm in enumerate(names)}
    # dominant: most revolutions; a tie goes to the later state in the window
    best = max(range(len(names)), key=lambda c: (counts[names[c]],
                                                  max([i for i, s in enumerate(state) if s == c],
                                                      default=-1)))
    last = int(np.flatnonzero(mask)[-1])
    return {"revolutions": int(mask.sum()), "counts": counts, "dominant_state": names[best],
            "last_state": names[int(table.col("state")[last])],
            "last_whirl_ratio": float(table.col("whirl ratio")[last]),
            "last_peak_force_N": float(table.col("peak force la_N")[last]),
            "last_mean_force_N": float(table.col("mean force la_N")[last]),
            "last_revolution_s": (float(table.t[last]), float(table.col("t_end")[last]))}


def window_stats(la, defl, active, mask):
    n = int(mask.sum())
    if n == 0:
        return {"rows": 0, "peak_force_N": None, "mean_force_N": None,
                "peak_deflection_m": None, "contact_fraction": None}
    return {"rows": n,
            "peak_force_N": float(np.max(la[mask])),
            "mean_force_N": float(np.mean(la[mask])),
            "peak_deflection_m": None if defl is None else float(np.max(defl[mask])),
            "contact_fraction": float(np.mean(active[mask] > 0.5))}


def read_run(path, a):
    """Everything compare needs from one file (before the windows are known)."""
    with open_h5(path) as f:
        contact = find_contact(f, a.contact)
        s = Series(f, contact)
        t, g, la, active = s.t, s.col("g_N"), s.col("la_N"), s.col("active")
        clearance = clearance_of(f, contact, a.clearance)
        defl, source, td = deflection_of(f, contact, clearance, a)
        if defl is not None and len(td) != len(t):
            raise PlotError("%s: the rotor positions have %d rows, /%s has %d"
                            % (path, len(td), contact, len(t)))
        if defl is None and source == "clearance - g_N":
            defl = clearance - g
        table, names = (rub_states(f) if "observers/rub_state" in f else (None, []))
        on = controller_on(f)
    return {"file": path, "contact": contact, "clearance_m": clearance, "deflection_from": source,
            "t": t, "la": la, "defl": defl, "active": active, "table": table, "names": names,
            "controller_on": on}


def summarize(run, t_split):
    t = run["t"]
    windows = {"all": np.ones_like(t, dtype=bool)}
    if t_split is not None:
        windows["before"] = t < t_split
        windows["after"] = t >= t_split
    out = {k: window_stats(run["la"], run["defl"], run["active"], m) for k, m in windows.items()}
    tab = run["table"]
    for k in windows:
        if tab is None:
            mask = np.zeros(0, dtype=bool)
        elif k == "all":  # from the first revolution with contact, as `rubsim run` prints
            hit = np.flatnonzero(tab.col("contact fraction") > 0.0)
            mask = np.arange(len(tab.t)) >= (hit[0] if len(hit) else len(tab.t))
        elif k == "before":
            mask = tab.col("t_end") <= t_split
        else:
            mask = tab.t >= t_split
        rub = rub_window(tab, run["names"], mask)
        out[k]["last_peak_force_N"] = rub.pop("last_peak_force_N")
        out[k]["last_mean_force_N"] = rub.pop("last_mean_force_N")
        rev = rub.pop("last_revolution_s")
        out[k]["last_peak_deflection_m"] = None
        if rev is not None and run["defl"] is not None:
            m = (t >= rev[0]) & (t < rev[1])
            out[k]["last_peak_deflection_m"] = float(np.max(run["defl"][m])) if m.any() else None
        out[k]["rub_state"] = rub
    on = run["controller_on"]
    return {"file": run["file"], "contact": run["contact"], "clearance_m": run["clearance_m"],
            "deflection_from": run["deflection_from"],
            "t_end_s": float(t[-1]) if len(t) else None,
            "controller_on_s": None if on is None else on[0],
            "controller": None if on is None else on[1],
            "windows": out}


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


def split_time(runs, a):
    """(T or None, why)."""
    if a.t_split is not None:
        return a.t_split, "--t-split"
    ons = [(r["controller_on"][0], r["controller_on"][1], r["file"]) for r in runs
           if r["controller_on"] is not None]
    if ons:
        t, name, path = min(ons)
        return t, "controller '%s' on (%s)" % (name, os.path.basename(path))
    if a.t_load is not None:
        return a.t_load, "load time (--t-load)"
    return None, "none (no controller output; give --t-load or --t-split)"


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("a", help="run A (e.g. uncontrolled)")
    p.add_argument("b", nargs="?", help="run B (e.g. controlled); optional")
    p.add_argument("--contact", help="contact name (links/NAME); default: links/rub or the first "
                                     "circle-in-circle contact")
    p.add_argument("--t-split", type=float, help="split time T [s] (overrides the controller's)")
    p.add_argument("--t-load", type=float,
                   help="load time [s]: the split when neither file has a controller output")
    p.add_argument("--clearance", type=float, help="radial clearance [m]")
    p.add_argument("--node", type=int, help="rotor FE node at the bearing (default: found)")
    p.add_argument("--body", help="deflection from this body's positions (objects/NAME)")
    p.add_argument("--columns", help="X,Y columns of --body: indices or label text")
    p.add_argument("--relative", action="store_true",
                   help="deflection relative to the ring centre (default: world)")
    p.add_argument("--json", nargs="?", const="-", help="print the summary as JSON (or write FILE)")
    p.add_argument("--markdown", metavar="FILE",
                   help="also write the window after the split (the whole run without one) as a "
                        "Markdown table to FILE ('-': stdout)")
    a = p.parse_args(argv)
    a.node_frame, a.ring, a.t_range = None, None, None
    try:
        runs = [read_run(path, a) for path in ([a.a] + ([a.b] if a.b else []))]
    except PlotError as e:
        print("compare.py: error: %s" % e, file=sys.stderr)
        return 1
    t_split, why = split_time(runs, a)
    sums = [summarize(r, t_split) for r in runs]
    result = {"A": sums[0], "t_split_s": t_split, "split_from": why}
    if len(sums) == 2:
        sa, sb = sums
        red = {w: {key: reduction(sa["windows"][w][key], sb["windows"][w][key])
                   for _, key, _ in METRICS} for w in sa["windows"]}
        result["B"] = sb
        result["reduction_percent"] = red
    if a.json:
        out = json.dumps(result, indent=2)
        if a.json == "-":
            print(out)
        else:
            with open(a.json, "w") as fh:
                fh.write(out + "\n")
    if a.json != "-" and a.markdown != "-":
        print_table(result, sums)
    if a.markdown:
        md = markdown_table(result, sums)
        if a.markdown == "-":
            print(md, end="")
        else:
            with open(a.markdown, "w") as fh:
                fh.write(md)
    return 0


def markdown_table(result, sums):
    """The numbers of one window (after the split, else the whole run) as a Markdown table."""
    w = "after" if "after" in sums[0]["windows"] else "all"
    two = len(sums) == 2
    names = [os.path.basename(s["file"]) for s in sums]
    when = ("after the split at %.4g s (%s)" % (result["t_split_s"], result["split_from"])
            if w == "after" else "the whole run (%s)" % result["split_from"])
    lines = ["Window: %s." % when, "",
             "| quantity | " + " | ".join(names) + (" | reduction B vs A |" if two else " |"),
             "|---|" + "---|" * (len(sums) + (1 if two else 0))]
    for name, key, unit in METRICS:
        row = [fmt(s["windows"][w][key], unit) for s in sums]
        if two:
            r = result["reduction_percent"][w][key]
            row.append("n/a" if r is None else "%.1f %%" % (r if round(r, 1) != 0 else 0.0))
        lines.append("| %s | %s |" % (name, " | ".join(row)))
    for name, key in STATE_ROWS:
        row = []
        for s in sums:
            v = s["windows"][w]["rub_state"][key]
            row.append("n/a" if v is None else ("%.3g" % v if isinstance(v, float) else str(v)))
        if two:
            row.append("")
        lines.append("| %s | %s |" % (name, " | ".join(row)))
    counts = []
    for tag, s in zip(names, sums):
        c = s["windows"][w]["rub_state"]["counts"]
        counts.append("%s: %s" % (tag, ", ".join("%s %d" % (k, v) for k, v in c.items() if v)
                                   or "none"))
    lines += ["", "Revolutions per state in the window: " + "; ".join(counts) + ".", ""]
    return "\n".join(lines)


def print_table(result, sums):
    two = len(sums) == 2
    head = ("quantity", "window", "A") + (("B", "reduction B vs A") if two else ())
    rows = [head]
    windows = list(sums[0]["windows"])
    for name, key, unit in METRICS:
        for w in windows:
            row = [name, w] + [fmt(s["windows"][w][key], unit) for s in sums]
            if two:
                r = result["reduction_percent"][w][key]
                row.append("n/a" if r is None else "%.1f %%" % (r if round(r, 1) != 0 else 0.0))
            rows.append(tuple(row))
    for name, key in STATE_ROWS:
        for w in windows:
            vals = []
            for s in sums:
                v = s["windows"][w]["rub_state"][key]
                vals.append("n/a" if v is None else ("%.3g" % v if isinstance(v, float) else str(v)))
            rows.append(tuple([name, w] + vals + ([""] if two else [])))
    widths = [max(len(r[i]) for r in rows) for i in range(len(head))]
    for tag, s in zip("AB", sums):
        print("%s: %s  (%s, deflection: %s)" % (tag, s["file"], s["contact"], s["deflection_from"]))
    if result["t_split_s"] is not None:
        print("split: t = %g s, %s; before: t < %g s, after: t >= %g s"
              % (result["t_split_s"], result["split_from"], result["t_split_s"],
                 result["t_split_s"]))
    else:
        print("split: %s" % result["split_from"])
    for k, r in enumerate(rows):
        print("  ".join(c.ljust(widths[i]) if i < 2 else c.rjust(widths[i])
                        for i, c in enumerate(r)).rstrip())
        if k == 0:
            print("  ".join("-" * wd for wd in widths))


if __name__ == "__main__":
    sys.exit(main())
