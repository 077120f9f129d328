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
import measured  # noqa: E402
import plot  # noqa: E402
import signals  # noqa: E402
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
    p.add_argument("--t-range", type=plot.parse_range,
                   help="measured: the window A,B [s] of the scores (default: both records)")
    p.add_argument("--revolutions", action="store_true",
                   help="measured: print the rub state of every revolution side by side")
    plot.add_measured_options(p)
    a = p.parse_args(argv)
    a.node_frame, a.ring = None, None
    if a.map:
        return measured_main(a)
    a.t_range = None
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


# ---------------------------------------------------------------------------------------------
# A simulation against a measured record (--map): alignment, scores, rub state side by side
# (docs/measurement-format.md "rubsim compare with a measured record").

QUANTITY_UNITS = {"x": ("m", "mm", 1e3), "y": ("m", "mm", 1e3), "force": ("N", "N", 1.0)}


def rub_side_by_side(sim_path, export):
    """Per revolution of the simulation (observers/rub_state), the measured revolution whose
    start is nearest (within half a revolution), both states, and whether the simulation's
    state switches at it (differs from the revolution before or after)."""
    with open_h5(sim_path) as f:
        if "observers/rub_state" not in f:
            return None
        st, names = rub_states(f)
        sim = [(float(t0), float(t1), names[int(c)])
               for t0, t1, c in zip(st.t, st.col("t_end"), st.col("state"))]
    with open_h5(export) as f:
        if "observers/rub_state" not in f:
            return None
        mt, mnames = rub_states(f)
        meas = [(float(t0), names_c) for t0, names_c in
                zip(mt.t, [mnames[int(c)] for c in mt.col("state")])]
    rows = []
    for j, (t0, t1, state) in enumerate(sim):
        best = min(meas, key=lambda r: abs(r[0] - t0)) if meas else None
        m_state = best[1] if best and abs(best[0] - t0) <= 0.5 * (t1 - t0) else None
        switch = ((j > 0 and sim[j - 1][2] != state) or
                  (j + 1 < len(sim) and sim[j + 1][2] != state))
        rows.append({"t_begin_s": t0, "t_end_s": t1, "simulation": state, "measured": m_state,
                     "switch": bool(switch)})
    compared = [r for r in rows if r["measured"] is not None and not r["switch"]]
    return {"revolutions": rows, "compared": len(compared),
            "agree": sum(1 for r in compared if r["simulation"] == r["measured"]),
            "switch_revolutions": sum(1 for r in rows if r["switch"])}


def measured_main(a):
    """compare.py SIM.h5 MEASURED --map MAP: scores of the measured record against the run."""
    if not a.b:
        print("compare.py: error: --map needs a measured record after the result file",
              file=sys.stderr)
        return 1
    try:
        with open_h5(a.a) as f:
            sim = plot.signals_of(f, a)
            contact = find_contact(f, a.contact) if "links" in f else None
            clearance = clearance_of(f, contact, a.clearance)
            has_rub = "observers/rub_state" in f
        first = measured.import_record(a.map, a.b, rubsim=a.rubsim)
        shift, why = (measured.alignment(sim, measured.Record(first), a.align) if a.align
                      else (0.0, "none (the map's time_offset only)"))
        rub = None
        rec0 = measured.Record(first)
        if has_rub and clearance is not None and rec0.get("x") is not None and \
                rec0.spin_angle() is not None:
            rub = {"clearance": clearance, "contact_force": a.contact_force}
        export = measured.import_record(a.map, a.b, rubstate=rub, rubsim=a.rubsim, shift=shift)
        rec = measured.Record(export)
        lo = max(sim.t[0], rec.t[0])
        hi = min(sim.t[-1], rec.t[-1])
        if a.t_range:
            lo, hi = max(lo, a.t_range[0]), min(hi, a.t_range[1])
        if not hi > lo:
            raise PlotError("the simulation (%g .. %g s) and the measured record (%g .. %g s, "
                            "after the shift) do not overlap%s" % (sim.t[0], sim.t[-1], rec.t[0],
                                                                   rec.t[-1], " in --t-range"
                                                                   if a.t_range else ""))
        m = (sim.t >= lo) & (sim.t <= hi)
        mr = (rec.t >= lo) & (rec.t <= hi)
        scores = {}
        for q in ("x", "y", "force"):
            va, vb = {"x": sim.x, "y": sim.y, "force": sim.force}[q], rec.get(q)
            if va is None or vb is None:
                continue
            sc = signals.scores(va[m], signals.resample(rec.t, vb, sim.t[m]))  # (SA1), (SA5)
            sc["unit"] = QUANTITY_UNITS[q][0]
            sc["dominant_frequency_sim_Hz"] = signals.dominant_frequency(sim.t[m], va[m])
            sc["dominant_frequency_measured_Hz"] = signals.dominant_frequency(rec.t[mr], vb[mr])
            scores[q] = sc
        orbit = None
        if sim.x is not None and rec.get("x") is not None and rec.get("y") is not None:
            g = rec.spin_angle()
            spin_m = (None if g is None else
                      float((g[mr][-1] - g[mr][0]) / (rec.t[mr][-1] - rec.t[mr][0]) / (2 * math.pi)))
            orbit = {"spin_sim_Hz": sim.spin_hz(m), "spin_measured_Hz": spin_m,
                     "whirl_ratio_sim": signals.whirl_ratio(sim.t[m], sim.x[m], sim.y[m],
                                                            sim.spin_hz(m)),
                     "whirl_ratio_measured": signals.whirl_ratio(rec.t[mr], rec.get("x")[mr],
                                                                 rec.get("y")[mr], spin_m)}
        rubs = rub_side_by_side(a.a, export) if rub else None
        if rubs:
            rubs["revolutions"] = [r for r in rubs["revolutions"]
                                   if r["t_begin_s"] >= lo and r["t_end_s"] <= hi]
            compared = [r for r in rubs["revolutions"] if r["measured"] and not r["switch"]]
            rubs["compared"] = len(compared)
            rubs["agree"] = sum(1 for r in compared if r["simulation"] == r["measured"])
            rubs["switch_revolutions"] = sum(1 for r in rubs["revolutions"] if r["switch"])
    except (PlotError, measured.MeasuredError, signals.SignalError) as e:
        print("compare.py: error: %s" % e, file=sys.stderr)
        return 1
    result = {"simulation": a.a, "measured": rec.source, "map": a.map, "export": export,
              "shift_s": shift, "shift_from": why, "window_s": [float(lo), float(hi)],
              "rows_sim": int(m.sum()), "rows_measured": int(mr.sum()), "scores": scores,
              "orbit": orbit, "rub_state": rubs}
    if a.json:
        out = json.dumps(result, indent=2)
        if a.json == "-":
            print(out)
            return 0
        with open(a.json, "w") as fh:
            fh.write(out + "\n")
    print_measured(result, a.revolutions)
    return 0


def print_measured(r, revolutions):
    print("simulation: %s\nmeasured:   %s (map %s)" % (r["simulation"], r["measured"], r["map"]))
    print("alignment:  shift %+.6g s added to the measured times, %s" % (r["shift_s"],
                                                                         r["shift_from"]))
    print("window:     %.6g .. %.6g s (%d simulation rows, %d measured rows)"
          % (r["window_s"][0], r["window_s"][1], r["rows_sim"], r["rows_measured"]))
    head = ("quantity", "rms error", "nrms", "peak sim", "peak meas.", "peak diff.", "mean sim",
            "mean meas.", "mean diff.", "corr.", "f_dom sim", "f_dom meas.")
    rows = [head]
    for q, sc in r["scores"].items():
        _, unit, k = QUANTITY_UNITS[q]

        def v(x, unit_=unit, k_=k):
            return "n/a" if x is None else "%.4g %s" % (k_ * x, unit_)
        rows.append((q, v(sc["rms_error"]), "n/a" if sc["nrms_error"] is None else
                     "%.3g" % sc["nrms_error"], v(sc["peak_sim"]), v(sc["peak_measured"]),
                     v(sc["peak_difference"]), v(sc["mean_sim"]), v(sc["mean_measured"]),
                     v(sc["mean_difference"]),
                     "n/a" if sc["correlation"] is None else "%.4f" % sc["correlation"],
                     "%.4g Hz" % sc["dominant_frequency_sim_Hz"],
                     "%.4g Hz" % sc["dominant_frequency_measured_Hz"]))
    widths = [max(len(x[i]) for x in rows) for i in range(len(head))]
    for n, row in enumerate(rows):
        print("  ".join(c.ljust(widths[i]) if i == 0 else c.rjust(widths[i])
                        for i, c in enumerate(row)))
        if n == 0:
            print("  ".join("-" * w for w in widths))
    o = r["orbit"]
    if o:
        def w(x):
            return "n/a" if x is None else "%.3g" % x
        print("orbit:      whirl ratio (full spectrum / spin) sim %s, measured %s; spin sim %s Hz, "
              "measured %s Hz" % (w(o["whirl_ratio_sim"]), w(o["whirl_ratio_measured"]),
                                  w(o["spin_sim_Hz"]), w(o["spin_measured_Hz"])))
    rs = r["rub_state"]
    if rs:
        print("rub state:  %d of %d revolutions agree (the %d switch revolutions of the simulation "
              "left out)" % (rs["agree"], rs["compared"], rs["switch_revolutions"]))
        if revolutions:
            for x in rs["revolutions"]:
                print("  %.4f .. %.4f s  sim %-29s measured %-29s%s"
                      % (x["t_begin_s"], x["t_end_s"], x["simulation"], x["measured"] or "-",
                         "  (switch)" if x["switch"] else ""))


if __name__ == "__main__":
    sys.exit(main())
