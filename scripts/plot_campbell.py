#!/usr/bin/python3
"""Campbell diagram and standing mode shapes from the output of `rubsim modal`, as PNG.

    /usr/bin/python3 scripts/plot_campbell.py rig12_modal.h5 [-o PREFIX] [--shapes N]
    /usr/bin/python3 scripts/plot_campbell.py rig12_modal.csv [-o PREFIX]

writes PREFIX_campbell.png (damped frequency [Hz] of each tracked mode over the spin speed [rpm],
the 1x line, F/B/T labels, the synchronous critical speeds) and, from the HDF5 file,
PREFIX_shapes.png (the first N elastic standing mode shapes over z). PREFIX defaults to the input
path without its extension. The input is the HDF5 file (layout: app/modal_command.h) or its
Campbell CSV table (FILE.csv: no mode shapes there; the critical speeds are then the crossings of
the tracks with the 1x line, interpolated). `scripts/plot.py FILE --what campbell` draws the same
diagram through read_campbell() and draw_campbell() below. Needs Debian's python3-matplotlib,
python3-h5py and python3-numpy.
"""
import argparse
import csv
import os
import re
import sys

try:
    import h5py
    import matplotlib
    import numpy as np
except ImportError as e:  # a clear message instead of a traceback (scripts/setup installs them)
    print("plot_campbell.py: error: %s: python3 module '%s' missing (Debian packages "
          "python3-h5py, python3-matplotlib, python3-numpy; scripts/setup installs them)"
          % (sys.executable, e.name), file=sys.stderr)
    sys.exit(1)

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


class CampbellError(Exception):
    """A user-facing error: printed as `...: error: ...`, exit status 1."""


def _text(x):
    return x.decode() if isinstance(x, bytes) else str(x)


def is_modal_file(path):
    """Whether `path` is an output of `rubsim modal` (its HDF5 file or the Campbell CSV)."""
    if path.lower().endswith(".csv"):
        return True
    try:
        with h5py.File(path, "r") as f:
            return "modal/campbell" in f
    except Exception:  # noqa: BLE001 - not an HDF5 file, or unreadable: not a modal file
        return False


def read_campbell(path):
    """The Campbell data of a `rubsim modal` output, a dict:
      rpm       speeds [rpm], shape (n,)
      tracks    [(label, frequency [Hz] shape (n,))], label "1F", "2B", "3T", ...
      critical  synchronous critical speeds [rpm], list
      shapes    None, or (z [m] shape (m,), [(label, shape (m,))]) of the standing modes
    Raises CampbellError naming the file and what is missing."""
    if not os.path.exists(path):
        raise CampbellError("%s: no such file" % path)
    if path.lower().endswith(".csv"):
        return _read_csv(path)
    try:
        f = h5py.File(path, "r")
    except Exception as e:  # noqa: BLE001
        raise CampbellError("%s: cannot open as HDF5 (%s)" % (path, e))
    with f:
        for g in ("modal/campbell", "modal/critical"):
            if g not in f or "data" not in f[g]:
                raise CampbellError("%s: no dataset /%s/data (not a file of `rubsim modal`)"
                                    % (path, g))
        camp = f["modal/campbell/data"][()]
        labels = [_text(x) for x in f["modal/campbell"].attrs.get("Track Label", [])]
        if camp.shape[1] != 2 + 3 * len(labels):
            raise CampbellError("%s: /modal/campbell/data has %d columns for %d tracks"
                                % (path, camp.shape[1], len(labels)))
        crit = f["modal/critical/data"][()]
        shapes = None
        if "modal/shapes/data" in f:
            d = f["modal/shapes/data"]
            lab = [_text(x) for x in d.attrs["Column Label"]]
            data = d[()]
            shapes = (data[:, 0], [(lab[c].replace(" [-]", ""), data[:, c])
                                   for c in range(1, data.shape[1])])
    return {"rpm": camp[:, 1],
            "tracks": [(lab, camp[:, 2 + 3 * j]) for j, lab in enumerate(labels)],
            "critical": [float(row[1]) for row in crit],
            "shapes": shapes}


def _read_csv(path):
    with open(path, newline="") as fh:
        rows = list(csv.reader(fh))
    if not rows or rows[0][:2] != ["speed [rpm]", "Omega [rad/s]"]:
        raise CampbellError("%s: not a Campbell table of `rubsim modal` (the header must start "
                            "with 'speed [rpm],Omega [rad/s]')" % path)
    head = rows[0]
    cols = [(i, re.match(r"mode (\S+) frequency \[Hz\]$", h)) for i, h in enumerate(head)]
    tracks = [(m.group(1), i) for i, m in cols if m]
    if not tracks:
        raise CampbellError("%s: no 'mode ... frequency [Hz]' columns" % path)

    def num(s):
        try:
            return float(s)
        except ValueError:
            return float("nan")

    body = [r for r in rows[1:] if r]
    rpm = np.array([num(r[0]) for r in body])
    out = [(label, np.array([num(r[i]) for r in body])) for label, i in tracks]
    return {"rpm": rpm, "tracks": out, "critical": crossings_1x(rpm, out), "shapes": None}


def crossings_1x(rpm, tracks):
    """Speeds [rpm] where a track's frequency meets the 1x line f = rpm / 60 (linear
    interpolation between the table's speeds), for the tables that do not list them."""
    out = []
    for _, freq in tracks:
        d = freq - rpm / 60.0
        for k in range(len(d) - 1):
            if np.isfinite(d[k]) and np.isfinite(d[k + 1]) and d[k] > 0.0 >= d[k + 1]:
                s = d[k] / (d[k] - d[k + 1])
                out.append(float(rpm[k] + s * (rpm[k + 1] - rpm[k])))
    return sorted(out)


def draw_campbell(ax, data, label=None, linewidth=1.2, annotate=True):
    """The Campbell diagram of `data` (read_campbell) into `ax`; `label` prefixes the legend
    texts (for two files in one diagram)."""
    rpm = data["rpm"]
    pre = (label + ": ") if label else ""
    for name, freq in data["tracks"]:
        style = ":" if name.endswith("T") else ("-" if name.endswith("F") else "--")
        line, = ax.plot(rpm, freq, style, lw=linewidth, label=pre + name)
        ok = np.isfinite(freq)
        if annotate and ok.any():
            k = np.flatnonzero(ok)[-1]
            ax.annotate(name[-1], (rpm[k], freq[k]), textcoords="offset points", xytext=(4, 0),
                        color=line.get_color(), fontsize=9)
    ax.plot(rpm, rpm / 60.0, "k-", lw=0.8, label=pre + "1x")
    last = None
    for c in sorted(data["critical"]):
        ax.plot(c, c / 60.0, "ko", ms=4)
        if annotate:
            # two speeds closer than 5 % of the range: the second label above the line
            close = last is not None and c - last < 0.05 * (rpm[-1] - rpm[0])
            ax.annotate("%.0f rpm" % c, (c, c / 60.0), textcoords="offset points",
                        xytext=(-40, 6) if close else (5, -10), fontsize=8)
            last = None if close else c
    # Limits over every diagram drawn into this axes (a second file widens them).
    freqs = [f for _, f in data["tracks"]]
    top = float(np.nanmax(np.concatenate(freqs))) if freqs else 1.0
    lim = getattr(ax, "_campbell_limits", None)
    lim = (min(lim[0], rpm[0]), max(lim[1], rpm[-1]), max(lim[2], top)) if lim else \
        (rpm[0], rpm[-1], top)
    ax._campbell_limits = lim
    ax.set_xlim(lim[0], lim[1])
    ax.set_ylim(0.0, 1.1 * lim[2])
    ax.set_xlabel("spin speed [rpm]")
    ax.set_ylabel("damped natural frequency [Hz]")
    ax.set_title("Campbell diagram (F forward, B backward, T torsion)")


def draw_shapes(ax, data, n):
    """The first n elastic standing mode shapes (the rigid torsion mode at 0 Hz left out)."""
    if data["shapes"] is None:
        raise CampbellError("no mode shapes in this input (only the HDF5 file has them)")
    z, shapes = data["shapes"]
    k = 0
    for label, shape in shapes:
        if k >= n:
            break
        if " 0 Hz" in label:
            continue
        ax.plot(z, shape, "-o", ms=3, label=label)
        k += 1
    ax.axhline(0.0, color="k", lw=0.6)
    ax.set_xlabel("z [m]")
    ax.set_ylabel("normalised displacement [-]")
    ax.set_title("standing mode shapes")


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("modal", help="HDF5 file of rubsim modal, or its Campbell CSV table")
    p.add_argument("-o", "--prefix", help="output prefix (default: the input path without its "
                                          "extension)")
    p.add_argument("--shapes", type=int, default=4, help="mode shapes to draw (default 4)")
    a = p.parse_args(argv)
    prefix = a.prefix or os.path.splitext(a.modal)[0]
    try:
        data = read_campbell(a.modal)
    except CampbellError as e:
        print("plot_campbell.py: error: %s" % e, file=sys.stderr)
        return 1
    written = []
    fig, ax = plt.subplots(figsize=(8, 6))
    draw_campbell(ax, data)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, ncol=2)
    fig.tight_layout()
    fig.savefig(prefix + "_campbell.png", dpi=120)
    plt.close(fig)
    written.append(prefix + "_campbell.png")
    if data["shapes"] is not None:
        fig, ax = plt.subplots(figsize=(8, 5))
        draw_shapes(ax, data, a.shapes)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(prefix + "_shapes.png", dpi=120)
        plt.close(fig)
        written.append(prefix + "_shapes.png")
    print(" ".join(written))
    return 0


if __name__ == "__main__":
    sys.exit(main())
