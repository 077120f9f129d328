#!/usr/bin/python3
"""Thesis-style figures from a rubsim result file (HDF5, docs/hdf5-layout.md), as PNG.

    /usr/bin/python3 scripts/plot.py RESULT.h5 --what WHAT [--contact NAME]
        [--body NAME --columns X,Y | --node-frame NAME] [--ring NAME] [--clearance C]
        [--overlay OTHER.h5 --labels A,B] [--size W,H] -o OUT.png

WHAT is one of
  orbit       rotor orbit at the auxiliary bearing (relative to the ring when the ring's
              body is known) with the clearance circle
  force       contact force la_N [N] over time (the average-force column La_N/dt, never the
              impulse La_N)
  deflection  deflection (radius of the orbit) over time: from the orbit positions, or
              clearance - g_N when no positions are known
  phase       phase angle of the rotor centre over time, unwrapped [rad] (thesis Fig. 2.22 b)
  ring        ring orbit (absolute position of the ring body)
  energy      observers/energy: every column over time
  solver      solver/data: contact-solver iterations over time

Columns are found by their `Column Label` text, never by position. The contact is
links/NAME (default: the first group under links/ whose data has g_N and la_N). The clearance
comes from --clearance, else from the contact group's Description (radius1/radius2 or
clearance), else from the scenario stored in the root attribute `rubsim model`. The orbit
positions come from --body/--columns, --node-frame (frames/NAME/data, columns x, y), or the
contact's frame1/frame2 bodies in the stored scenario (objects/<frame1> minus objects/<frame2>).

With --overlay, a second file (e.g. the controlled run) is drawn over the first, with the
legend texts from --labels (default: the file names). Errors (missing file, group or column)
name the file and group and exit with status 1. Needs Debian's python3-matplotlib, python3-h5py
and python3-numpy.
"""
import argparse
import math
import os
import re
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

WHATS = ("orbit", "force", "deflection", "phase", "ring", "energy", "solver")


class PlotError(Exception):
    """A user-facing error: printed as `plot.py: error: ...`, exit status 1."""


# ---------------------------------------------------------------------------------------------
# Reading (shared with compare.py)

def text(x):
    return x.decode() if isinstance(x, bytes) else str(x)


def open_h5(path):
    """Open a result file for reading: SWMR first (a running or killed run), then plain."""
    if not os.path.exists(path):
        raise PlotError("%s: no such file" % path)
    try:
        return h5py.File(path, "r", swmr=True)
    except Exception:  # noqa: BLE001 - try the plain mode, report its error
        try:
            return h5py.File(path, "r")
        except Exception as e:  # noqa: BLE001
            raise PlotError("%s: cannot open as HDF5 (%s); after a killed run try "
                            "`h5clear -s %s`" % (path, e, path))


class Series:
    """One element's `data` table: its rows and its column labels."""

    def __init__(self, f, group):
        self.file = f.filename
        self.group = group.strip("/")
        if self.group not in f:
            raise PlotError("%s: no group /%s%s" % (self.file, self.group,
                                                    available(f, os.path.dirname(self.group))))
        g = f[self.group]
        if not isinstance(g, h5py.Group) or "data" not in g:
            raise PlotError("%s: group /%s has no dataset 'data'" % (self.file, self.group))
        d = g["data"]
        if "Column Label" not in d.attrs:
            raise PlotError("%s: /%s/data has no 'Column Label' attribute"
                            % (self.file, self.group))
        self.labels = [text(x) for x in d.attrs["Column Label"]]
        self.data = np.asarray(d[()], dtype=float)
        if self.data.ndim != 2 or self.data.shape[1] != len(self.labels):
            raise PlotError("%s: /%s/data: %s columns but %d labels"
                            % (self.file, self.group, self.data.shape, len(self.labels)))
        self.description = text(g.attrs.get("Description", ""))

    def find(self, symbol, required=True):
        """Index of the column whose label is `symbol`, or starts with `symbol` and a space or
        a bracket (`la_N` finds `la_N (average force La_N/dt) [N]`)."""
        for i, lab in enumerate(self.labels):
            if lab == symbol:
                return i
        for i, lab in enumerate(self.labels):
            if lab.startswith(symbol + " ") or lab.startswith(symbol + "["):
                return i
        if required:
            raise PlotError("%s: /%s/data has no column '%s' (columns: %s)"
                            % (self.file, self.group, symbol, ", ".join(self.labels)))
        return None

    def col(self, symbol):
        return self.data[:, self.find(symbol)]

    def column_by_spec(self, spec):
        """A column given as an index (`3`) or as label text (`x`, `x [m]`)."""
        if re.fullmatch(r"\d+", spec.strip()):
            i = int(spec)
            if i >= len(self.labels):
                raise PlotError("%s: /%s/data has %d columns, no column %d"
                                % (self.file, self.group, len(self.labels), i))
            return i
        return self.find(spec.strip())

    @property
    def t(self):
        return self.data[:, 0]

    def unit(self, i):
        m = re.search(r"\[([^\]]*)\]\s*$", self.labels[i])
        return m.group(1) if m else "-"


def available(f, parent):
    parent = parent.strip("/")
    try:
        g = f[parent] if parent else f
        names = sorted(g.keys())
    except Exception:  # noqa: BLE001
        return ""
    where = "/" + parent if parent else "/"
    return " (%s holds: %s)" % (where, ", ".join(names) if names else "nothing")


def find_contact(f, name=None):
    """Group path of the contact: links/NAME, or the first link whose data has g_N and la_N."""
    if name:
        path = name if name.startswith("links/") else "links/" + name
        Series(f, path)  # raises the error naming file and group
        return path
    found = []

    def visit(path, obj):
        if isinstance(obj, h5py.Dataset) and path.endswith("/data") and "Column Label" in obj.attrs:
            labels = [text(x) for x in obj.attrs["Column Label"]]
            if any(x.startswith("g_N") for x in labels) and any(x.startswith("la_N") for x in labels):
                found.append("links/" + path[:-len("/data")])

    if "links" not in f:
        raise PlotError("%s: no group /links%s" % (f.filename, available(f, "")))
    f["links"].visititems(visit)
    if not found:
        raise PlotError("%s: no contact under /links (no data with g_N and la_N columns)"
                        % f.filename)
    return found[0]


def scenario_contact(f, contact):
    """The contact's entry (a dict) in the scenario stored in the root attribute `rubsim
    model`, or None."""
    if "rubsim model" not in f.attrs:
        return None
    src = text(f.attrs["rubsim model"])
    name = contact.split("/")[-1]
    try:
        import yaml
        model = yaml.safe_load(src)
        for c in (model or {}).get("contacts", []) or []:
            if isinstance(c, dict) and str(c.get("name")) == name:
                return c
        return None
    except ImportError:
        pass
    except Exception:  # noqa: BLE001 - a scenario yaml cannot read: fall back to the regex
        pass
    # Fallback without python3-yaml: the block from "name: NAME" to the next list entry.
    m = re.search(r"name:\s*['\"]?%s['\"]?\s*[,}\n](.*?)(?=\n\s*-\s|\Z)" % re.escape(name), src,
                  re.S)
    if not m:
        return None
    entry = {"name": name}
    for key, val in re.findall(r"(\w+):\s*([^,}\n#]+)", m.group(1)):
        val = val.strip().strip("'\"")
        try:
            entry[key] = float(val)
        except ValueError:
            entry[key] = val
    return entry


def clearance_of(f, contact, given=None):
    """Radial clearance [m] of the contact, or None when it is not known."""
    if given is not None:
        return float(given)
    desc = text(f[contact].attrs.get("Description", ""))
    num = r"([-+]?\d*\.?\d+(?:[eE][-+]?\d+)?)"
    m = re.search(r"clearance\s*=\s*" + num, desc)
    if m:
        return float(m.group(1))
    r1 = re.search(r"radius1\s*=\s*" + num, desc)
    r2 = re.search(r"radius2\s*=\s*" + num, desc)
    if r1 and r2:
        return abs(float(r2.group(1)) - float(r1.group(1)))
    entry = scenario_contact(f, contact)
    if entry:
        if "clearance" in entry:
            return float(entry["clearance"])
        if "radius1" in entry and "radius2" in entry:
            return abs(float(entry["radius2"]) - float(entry["radius1"]))
    return None


def xy_columns(s):
    for xs, ys in (("x", "y"), ("r_x", "r_y"), ("x [m]", "y [m]")):
        ix, iy = s.find(xs, required=False), s.find(ys, required=False)
        if ix is not None and iy is not None:
            return ix, iy
    raise PlotError("%s: /%s/data has no x and y columns (columns: %s); give --columns X,Y"
                    % (s.file, s.group, ", ".join(s.labels[:12]) + (" ..." if len(s.labels) > 12 else "")))


def body_xy(f, body, columns=None):
    """(t, x, y) of a body (objects/NAME) or a frame (frames/NAME)."""
    group = body if "/" in body else "objects/" + body
    s = Series(f, group)
    if columns:
        parts = columns.split(",")
        if len(parts) != 2:
            raise PlotError("--columns takes two columns, X,Y (got '%s')" % columns)
        ix, iy = s.column_by_spec(parts[0]), s.column_by_spec(parts[1])
    else:
        ix, iy = xy_columns(s)
    return s.t, s.data[:, ix], s.data[:, iy], s.unit(ix)


def orbit_of(f, contact, a):
    """(t, x, y, unit, what) of the rotor centre at the contact, relative to the ring when the
    ring's body is known."""
    if a.node_frame:
        t, x, y, u = body_xy(f, "frames/" + a.node_frame, a.columns)
        return t, x, y, u, "frame " + a.node_frame
    entry = scenario_contact(f, contact) or {}
    rotor = a.body or entry.get("frame1")
    if not rotor:
        raise PlotError("%s: the rotor position at /%s is not known (no scenario in the file); "
                        "give --body NAME --columns X,Y or --node-frame NAME"
                        % (f.filename, contact))
    t, x, y, u = body_xy(f, str(rotor), a.columns)
    ring = a.ring or (None if a.body else entry.get("frame2"))
    what = str(rotor)
    if ring and ("objects/" + str(ring)) in f:
        tr, xr, yr, _ = body_xy(f, str(ring))
        if len(tr) == len(t):
            x, y, what = x - xr, y - yr, "%s relative to %s" % (rotor, ring)
    return t, x, y, u, what


def ring_of(f, contact, a):
    entry = scenario_contact(f, contact) or {}
    ring = a.ring or entry.get("frame2") or ("ring" if "objects/ring" in f else None)
    if not ring:
        raise PlotError("%s: the ring body is not known; give --ring NAME" % f.filename)
    t, x, y, u = body_xy(f, str(ring))
    return t, x, y, u, str(ring)


# ---------------------------------------------------------------------------------------------
# Figures

SCALE = {"m": (1e3, "mm"), "rad": (1.0, "rad")}


def draw(ax, what, f, a, label, style):
    if what in ("orbit", "deflection", "phase", "ring"):
        if what == "ring":
            try:
                contact = find_contact(f, a.contact)
            except PlotError:
                if a.contact:
                    raise
                contact = ""
            t, x, y, u, src = ring_of(f, contact, a)
        else:
            contact = find_contact(f, a.contact)
        if what == "deflection":
            try:
                t, x, y, u, src = orbit_of(f, contact, a)
                r = np.hypot(x, y)
            except PlotError:
                c = clearance_of(f, contact, a.clearance)
                if c is None:
                    raise
                s = Series(f, contact)
                t, r, u, src = s.t, c - s.col("g_N"), "m", "clearance - g_N of " + contact
            k, unit = SCALE.get(u, (1.0, u))
            ax.plot(t, k * r, style, lw=0.9, label=label)
            if a.clearance_line is not False:
                c = clearance_of(f, contact, a.clearance)
                if c is not None and u == "m" and not a.overlay_drawn:
                    ax.axhline(k * c, color="k", ls=":", lw=0.8, label="clearance")
            ax.set_xlabel("time t [s]")
            ax.set_ylabel("deflection r [%s]" % unit)
            ax.set_title("Rotor deflection (%s)" % src)
            return
        if what != "ring":
            t, x, y, u, src = orbit_of(f, contact, a)
        k, unit = SCALE.get(u, (1.0, u))
        if what == "phase":
            ph = np.unwrap(np.arctan2(y, x))
            ax.plot(t, ph, style, lw=0.9, label=label)
            ax.set_xlabel("time t [s]")
            ax.set_ylabel("phase angle of the rotor centre [rad]")
            ax.set_title("Phase angle (%s)" % src)
            return
        ax.plot(k * x, k * y, style, lw=0.7, label=label)
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel("x [%s]" % unit)
        ax.set_ylabel("y [%s]" % unit)
        if what == "orbit":
            c = clearance_of(f, contact, a.clearance)
            if c is not None and u == "m" and not a.overlay_drawn:
                phi = np.linspace(0, 2 * math.pi, 361)
                ax.plot(k * c * np.cos(phi), k * c * np.sin(phi), "k--", lw=1.0,
                        label="clearance %.3g mm" % (1e3 * c))
            ax.set_title("Orbit at the auxiliary bearing (%s)" % src)
        else:
            ax.set_title("Ring orbit (%s)" % src)
        return
    if what == "force":
        contact = find_contact(f, a.contact)
        s = Series(f, contact)
        i = s.find("la_N")
        if s.unit(i) != "N":
            raise PlotError("%s: /%s/data column '%s' is not a force in [N]"
                            % (s.file, s.group, s.labels[i]))
        ax.plot(s.t, s.data[:, i], style, lw=0.8, label=label)
        ax.set_xlabel("time t [s]")
        ax.set_ylabel("contact force la_N (average force La_N/dt) [N]")
        ax.set_title("Contact force (%s)" % contact)
        return
    if what == "energy":
        s = Series(f, "observers/energy")
        for i in range(1, len(s.labels)):
            ax.plot(s.t, s.data[:, i], style, lw=0.9,
                    label=(label + ": " if label else "") + s.labels[i])
        ax.set_xlabel("time t [s]")
        ax.set_ylabel("energy [J]")
        ax.set_title("Mechanical energy")
        return
    if what == "solver":
        s = Series(f, "solver")
        ax.plot(s.t, s.col("iterations"), style, lw=0.8,
                label=(label + ": " if label else "") + "iterations (last step)")
        j = s.find("max iterations since last row", required=False)
        if j is not None:
            ax.plot(s.t, s.data[:, j], style, lw=0.6, alpha=0.6,
                    label=(label + ": " if label else "") + "max since last row")
        ax.set_xlabel("time t [s]")
        ax.set_ylabel("solver iterations [-]")
        ax.set_title("Contact solver")
        return
    raise PlotError("unknown --what %s" % what)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("h5", help="rubsim result file (HDF5)")
    p.add_argument("--what", required=True, choices=WHATS)
    p.add_argument("--contact", help="contact name (links/NAME); default: the first contact")
    p.add_argument("--body", help="rotor body for the orbit (objects/NAME)")
    p.add_argument("--columns", help="X,Y columns of --body: indices or label text")
    p.add_argument("--node-frame", help="rotor node frame for the orbit (frames/NAME/data)")
    p.add_argument("--ring", help="ring body (objects/NAME): orbit relative to it, ring orbit")
    p.add_argument("--clearance", type=float, help="radial clearance [m]")
    p.add_argument("--overlay", help="second result file drawn over the first")
    p.add_argument("--labels", help="legend texts A,B for the file and the overlay")
    p.add_argument("--size", default="1000,700", help="image size W,H in pixels (default 1000,700)")
    p.add_argument("--dpi", type=int, default=100)
    p.add_argument("-o", "--output", required=True, help="PNG file to write")
    a = p.parse_args(argv)
    a.clearance_line = True
    a.overlay_drawn = False
    try:
        w, h = (int(v) for v in a.size.split(","))
    except ValueError:
        p.error("--size takes W,H in pixels")
    files = [a.h5] + ([a.overlay] if a.overlay else [])
    if a.labels:
        labels = a.labels.split(",")
        if len(labels) != len(files):
            p.error("--labels needs %d texts for %d files" % (len(files), len(files)))
    else:
        labels = [os.path.basename(x) for x in files] if a.overlay else [None]
    try:
        fig = plt.figure(figsize=(w / a.dpi, h / a.dpi), dpi=a.dpi)
        ax = fig.add_subplot(1, 1, 1)
        for k, (path, label) in enumerate(zip(files, labels)):
            with open_h5(path) as f:
                a.overlay_drawn = k > 0
                draw(ax, a.what, f, a, label, "-" if k == 0 else "--")
        ax.grid(True, lw=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(loc="best", fontsize=8)
        fig.tight_layout()
        fig.savefig(a.output, dpi=a.dpi)  # no bbox_inches: the image is exactly W x H
        plt.close(fig)
    except PlotError as e:
        print("plot.py: error: %s" % e, file=sys.stderr)
        return 1
    print("plot.py: wrote %s" % a.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())
