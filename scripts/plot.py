#!/usr/bin/python3
"""Thesis-style figures from a rubsim result file (HDF5, docs/hdf5-layout.md), as PNG.

    /usr/bin/python3 scripts/plot.py RESULT.h5 --what WHAT[,WHAT...] [--contact NAME]
        [--node N | --body NAME [--columns X,Y] | --node-frame NAME] [--ring NAME]
        [--relative] [--clearance C] [--t-range A,B] [--versus time|speed]
        [--overlay OTHER.h5 --labels A,B] [--title TEXT] [--size W,H] [--dpi D] -o OUT.png
    /usr/bin/python3 scripts/plot.py RESULT.h5 --what orbit --movie OUT.mp4|OUT.gif
        [--fps F] [--every N] [--trail T] [--relative] [--t-range A,B] [--size W,H] ...
    /usr/bin/python3 scripts/plot.py FL.h5 --what tracking --overlay PID.h5 --labels FL,PID
        [--disturbed FL_D.h5,PID_D.h5] [--window W] [--t-range A,B] ... -o OUT.png

WHAT is one of (several, comma-separated, give one PNG with a panel each)
  orbit       rotor orbit at the auxiliary bearing [mm] with the clearance circle: the rotor
              centre in world coordinates, as the rig's displacement sensors beside the bearing
              measure it [T Figs. 2.21, 4.2, 4.6, 4.16, 5.5], the circle of the clearance around
              the ring centre at rest; --relative: relative to the ring centre (r_N of
              [T Fig. 2.11]), where the circle is the contact boundary
  force       contact force la_N [N] over time on a log axis (--force-axis linear: linear) (the
              average force over the output interval, never the
              impulse La_N) [T Figs. 2.22 a, 4.1 a, 4.4, 4.7, 4.15 a, 5.4]; --versus speed: the
              peak force of each revolution over the spin speed [rpm] [T Fig. 4.5]
  deflection  rotor deflection [mm] over time, the radius of the orbit (world, or --relative),
              with the clearance [T Figs. 4.1 b, 4.8, 4.15 b]; clearance - g_N when no
              positions are known; --versus speed: the peak of each revolution over the speed
  phase       phase angle of the rotor centre relative to the ring centre, unwrapped [rad]
              (observers/rotor_phase, the rub state's psi) [T Figs. 2.22 b, 2.24 b]
  ring        ring (auxiliary bearing) orbit [mm]: the ring centre in world coordinates
              [T Figs. 4.3, 4.18 b]
  rubstate    rub state per revolution (observers/rub_state): a strip coloured by the state
              over bars of each revolution's peak contact force [N] (log scale), mean marked
  campbell    Campbell diagram of a `rubsim modal` output (its HDF5 file or CSV table; drawn
              by scripts/plot_campbell.py) [T Tables 3.1, 3.2]
  energy      observers/energy: every column over time [J]
  solver      solver/data: contact-solver iterations over time
  tracking    the tracking runs of [T 2.6.1] (controller/tools/tracking_circle; drawn alone):
              RESULT and --overlay (e.g. FL and PID) in the first row, the files of
              --disturbed (the same runs with the disturbance) in a second; per row the ring
              centre's path against the target circle over the statistics window [mm], the
              tracking errors e60 = x60,d - x60 and e61 over time [um], the actuator forces F60,
              F61 and the disturbance [N] [T Figs. 2.13-2.20]; prints per file the `[tracking]`
              line of the Catch2 test (rms and peak error per actuator, peak force over the last
              --window seconds), computed from the file

Columns are found by their `Column Label` text, never by position. The contact is links/NAME
(default: links/rub, else the first circle-in-circle contact, else the first link whose data has
g_N and la_N). The clearance comes from --clearance, else the contact's Description
(radius1/radius2 or clearance), the rub state's `clearance [m]` attribute, or the scenario stored
in the root attribute `rubsim model`.

The rotor centre at the bearing comes from --node-frame (frames/NAME/data, columns x, y), from
--body NAME (--columns X,Y: indices or label text; default the x, y columns), from the contact's
frame1 body in the stored scenario (a planar disk in a ring), or, for rub scenarios
(`rub_scenario` in the stored scenario: a finite-element rotor `objects/rotor` with the columns
`node<i> u_x [m]`, `node<i> u_y [m]` of its physical nodes), from the node N of the auxiliary-bearing disk:
--node N, or found as the node whose (u_x, u_y) minus the rotor centre relative to the ring
(observers/rotor_phase) is a point fixed on the ring body (objects/ring, objects/*/ring, or none
for a fixed ring) at every row. The ring centre is then that point.

--movie OUT.mp4|OUT.gif (with --what orbit alone) writes an orbit movie instead of a PNG: per
frame the orbit of the last --trail seconds (default 0.05), the rotor centre, the clearance
circle about the ring centre of that row, the contact force la_N as an arrow along the contact
normal (the longest arrow, the largest force of the movie, is one clearance long), and in the
title the time, la_N and the rub state of the revolution (observers/rub_state). A frame every N-th
output row (--every; default the smallest N that gives at most MOVIE_FRAMES frames), played at
--fps frames per second (default 25); W and H of --size must be even for mp4. MP4 needs Debian's
ffmpeg (matplotlib's FFMpegWriter), GIF is written with Pillow (python3-pil).

With --overlay, a second file (e.g. the controlled run) is drawn over the first, with the
legend texts from --labels (default: the file names). --t-range A,B keeps the rows with
A <= t <= B. Errors (missing file, group or column) name the file and group and exit with status
1. Needs Debian's python3-matplotlib, python3-h5py and python3-numpy.
"""
import argparse
import math
import os
import re
import sys

try:
    import h5py
    import matplotlib
    import numpy as np
except ImportError as e:  # a clear message instead of a traceback (scripts/setup installs them)
    print("%s: error: %s: python3 module '%s' missing (Debian packages python3-h5py, "
          "python3-matplotlib, python3-numpy; scripts/setup installs them)"
          % (os.path.basename(sys.argv[0]) or "plot.py", sys.executable, e.name), file=sys.stderr)
    sys.exit(1)

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.transforms as mtransforms  # noqa: E402
from matplotlib.patches import Patch, Rectangle  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_campbell  # noqa: E402
import measured  # noqa: E402
import signals  # noqa: E402

WHATS = ("orbit", "force", "deflection", "phase", "ring", "rubstate", "campbell", "energy",
         "solver")
WHATS = WHATS + ("tracking",)
WHATS = WHATS + ("spectrum", "fullspectrum", "orders", "waterfall")
FORCE_FLOOR = 1.0      # [N] bottom of the log force axis (--force-axis log)
NODE_TOL = 1e-9        # [m] the ring point of the right node is fixed to round-off (~1e-16 m)
STATE_COLOURS = ("#bdbdbd", "#fdae61", "#1a9641", "#d7191c", "#7b3294")  # codes 0..4
COLOURS = ("C0", "C1", "C2", "C3")
MOVIE_FRAMES = 300     # default upper bound on the frames of --movie (see --every)
MOVIE_TRAIL = 0.05     # [s] default trailing orbit of --movie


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


def labels_of(dataset):
    return [text(x) for x in dataset.attrs["Column Label"]]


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
        self.labels = labels_of(d)
        self.data = np.asarray(d[()], dtype=float)
        if self.data.ndim != 2 or self.data.shape[1] != len(self.labels):
            raise PlotError("%s: /%s/data: %s columns but %d labels"
                            % (self.file, self.group, self.data.shape, len(self.labels)))
        self.description = text(g.attrs.get("Description", ""))
        self.attrs = g.attrs

    def find(self, symbol, required=True):
        """Index of the column whose label is `symbol`, or starts with `symbol` and a space or
        a bracket (`la_N` finds `la_N (average force over the output interval) [N]`)."""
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
    """Group path of the contact: links/NAME; by default links/rub, else the first
    circle-in-circle contact, else the first link whose data has g_N and la_N."""
    if name:
        path = name if name.startswith("links/") else "links/" + name
        Series(f, path)  # raises the error naming file and group
        return path
    found = []

    def visit(path, obj):
        if isinstance(obj, h5py.Dataset) and path.endswith("/data") and "Column Label" in obj.attrs:
            labels = labels_of(obj)
            if any(x.startswith("g_N") for x in labels) and any(x.startswith("la_N") for x in labels):
                group = "links/" + path[:-len("/data")]
                found.append((group, text(f[group].attrs.get("Description", ""))))

    if "links" not in f:
        raise PlotError("%s: no group /links%s" % (f.filename, available(f, "")))
    f["links"].visititems(visit)
    if not found:
        raise PlotError("%s: no contact under /links (no data with g_N and la_N columns)"
                        % f.filename)
    for group, _ in found:
        if group == "links/rub":
            return group
    for group, desc in found:
        if desc.startswith("circle-in-circle"):
            return group
    return found[0][0]


def stored_model(f):
    """The scenario stored in the root attribute `rubsim model` as a dict (python3-yaml), or
    None (no scenario, or no yaml module)."""
    if "rubsim model" not in f.attrs:
        return None
    try:
        import yaml
        model = yaml.safe_load(text(f.attrs["rubsim model"]))
        return model if isinstance(model, dict) else None
    except Exception:  # noqa: BLE001 - no yaml module or a file it cannot read
        return None


def scenario_contact(f, contact):
    """The contact's entry (a dict) in the scenario stored in the root attribute `rubsim
    model`, or None."""
    if "rubsim model" not in f.attrs:
        return None
    name = contact.split("/")[-1]
    model = stored_model(f)
    if model is not None:
        for c in model.get("contacts", []) or []:
            if isinstance(c, dict) and str(c.get("name")) == name:
                return c
        return None
    # Fallback without python3-yaml: the block from "name: NAME" to the next list entry.
    src = text(f.attrs["rubsim model"])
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
    num = r"([-+]?\d*\.?\d+(?:[eE][-+]?\d+)?)"
    if contact and contact in f:
        desc = text(f[contact].attrs.get("Description", ""))
        m = re.search(r"clearance\s*=\s*" + num, desc)
        if m:
            return float(m.group(1))
        r1 = re.search(r"radius1\s*=\s*" + num, desc)
        r2 = re.search(r"radius2\s*=\s*" + num, desc)
        if r1 and r2:
            return abs(float(r2.group(1)) - float(r1.group(1)))
    if "observers/rub_state" in f and "clearance [m]" in f["observers/rub_state"].attrs:
        try:
            return float(text(f["observers/rub_state"].attrs["clearance [m]"]))
        except ValueError:
            pass
    entry = scenario_contact(f, contact) if contact else None
    if entry:
        if "clearance" in entry:
            return float(entry["clearance"])
        if "radius1" in entry and "radius2" in entry:
            return abs(float(entry["radius2"]) - float(entry["radius1"]))
    model = stored_model(f) or {}
    rub = model.get("rub_scenario")
    if isinstance(rub, dict):
        ring = rub.get("ring") or {}
        return float(ring.get("clearance", 0.3e-3))  # the documented default [T 3]
    return None


def xy_columns(s):
    for xs, ys in (("x", "y"), ("r_x", "r_y"), ("x [m]", "y [m]")):
        ix, iy = s.find(xs, required=False), s.find(ys, required=False)
        if ix is not None and iy is not None:
            return ix, iy
    raise PlotError("%s: /%s/data has no x and y columns (columns: %s); give --columns X,Y"
                    % (s.file, s.group, ", ".join(s.labels[:12]) + (" ..." if len(s.labels) > 12 else "")))


def body_xy(f, body, columns=None):
    """(t, x, y, unit) of a body (objects/NAME) or a frame (frames/NAME)."""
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


class Orbit:
    """The rotor centre at the auxiliary bearing, each an (n, 2) array [m] or None:
      t      time [s], shape (n,)
      world  in world coordinates (the rotor's deflection r_r)
      rel    relative to the ring centre (r_N)
      ring   the ring centre in world coordinates
    and `source`, a text saying where they came from."""

    def __init__(self, t, world=None, rel=None, ring=None, source=""):
        self.t, self.world, self.rel, self.ring, self.source = t, world, rel, ring, source

    def pick(self, relative):
        """(positions, what) of the orbit to draw: world unless `relative`, falling back to the
        one that is known."""
        if relative and self.rel is not None:
            return self.rel, "relative to the ring centre"
        if not relative and self.world is not None:
            return self.world, "world coordinates"
        if self.world is not None:
            return self.world, "world coordinates"
        return self.rel, "relative to the ring centre"


def _ring_body(f, a):
    """Group of the ring body: --ring, objects/ring, or objects/*/ring; None for none."""
    if a is not None and getattr(a, "ring", None):
        g = a.ring if "/" in a.ring else "objects/" + a.ring
        Series(f, g)
        return g
    if "objects/ring" in f:
        return "objects/ring"
    if "objects" in f:
        for name, obj in f["objects"].items():
            if isinstance(obj, h5py.Group) and "ring" in obj and "data" in obj["ring"]:
                return "objects/%s/ring" % name
    return None


def _ring_pose(f, group, rows):
    """(p (n, 2), phi (n,)) of the ring body at `rows`: a planar body (x, y, phi) or a linear
    body (q[0], q[1], q[2]); zeros for no body (a fixed ring)."""
    if group is None:
        return None, None
    s = Series(f, group)
    ix, iy, ip = s.find("x", False), s.find("y", False), s.find("phi", False)
    if ix is None:
        ix, iy, ip = s.find("q[0]", False), s.find("q[1]", False), s.find("q[2]", False)
    if ix is None or iy is None:
        raise PlotError("%s: /%s/data has neither x, y nor q[0], q[1] columns"
                        % (s.file, s.group))
    d = s.data[rows]
    phi = d[:, ip] if ip is not None else np.zeros(len(d))
    return d[:, [ix, iy]], phi


def _ring_point_spread(c, p, phi):
    """How far c (n, 2) is from being a point fixed on a body at (p, phi): the largest
    deviation [m] of its body-frame coordinates from their mean."""
    if p is None:
        o = c
    else:
        d = c - p
        cs, sn = np.cos(phi), np.sin(phi)
        o = np.stack([cs * d[:, 0] + sn * d[:, 1], -sn * d[:, 0] + cs * d[:, 1]], axis=1)
    return float(np.max(np.abs(o - o.mean(axis=0))))


def _rotor_body(f, a):
    """Group of the finite-element rotor: --body, the stored scenario's rotor name, or
    objects/rotor (a linear body with node<i> u_x, u_y columns)."""
    model = stored_model(f) or {}
    names = []
    if a is not None and getattr(a, "body", None):
        names.append(a.body)
    rotor = model.get("rotor")
    if isinstance(rotor, dict) and rotor.get("name"):
        names.append(str(rotor["name"]))
    names.append("rotor")
    for n in names:
        g = n if "/" in n else "objects/" + n
        if g in f and "data" in f[g]:
            return g
    return None


def rotor_node_orbit(f, a=None):
    """Orbit of a finite-element rotor rubbing in a ring: observers/rotor_phase gives the
    rotor centre relative to the ring centre; the node (--node, or found, see the module text)
    gives it in world coordinates. Raises PlotError when neither is there."""
    if "observers/rotor_phase" not in f:
        raise PlotError("%s: no group /observers/rotor_phase (not a run with a rotor-ring rub "
                        "contact?)%s" % (f.filename, available(f, "observers")))
    ph = Series(f, "observers/rotor_phase")
    t = ph.t
    rel = ph.data[:, [ph.find("x"), ph.find("y")]]
    group = _rotor_body(f, a)
    node = getattr(a, "node", None) if a is not None else None
    if group is None:
        if node is not None:
            raise PlotError("%s: --node %d: no rotor body under /objects%s"
                            % (f.filename, node, available(f, "objects")))
        return Orbit(t, rel=rel, source="observers/rotor_phase")
    d = f[group]["data"]
    labels = labels_of(d)
    # The physical nodes of the rotor: columns "node<i> u_x [m]" and "node<i> u_y [m]".
    ux, uy = {}, {}
    for j, lab in enumerate(labels):
        m_ = re.match(r"node(\d+) u_([xy]) \[m\]$", lab)
        if m_:
            (ux if m_.group(2) == "x" else uy)[int(m_.group(1))] = j
    nodes = sorted(set(ux) & set(uy))
    if not nodes:
        return Orbit(t, rel=rel, source="observers/rotor_phase")
    if d.shape[0] != len(t):
        raise PlotError("%s: /%s has %d rows, /observers/rotor_phase %d"
                        % (f.filename, group, d.shape[0], len(t)))
    ring_group = _ring_body(f, a)
    if node is None:
        # Find the node: its (u_x, u_y) minus rel is a point fixed on the ring body.
        step = max(1, len(t) // 2000)
        rows = slice(0, len(t), step)
        p, phi = _ring_pose(f, ring_group, rows)
        spread = [_ring_point_spread(np.asarray(d[rows, :], dtype=float)[:, [ux[n], uy[n]]]
                                     - rel[rows], p, phi) for n in nodes]
        best = int(np.argmin(spread))
        node = nodes[best]
        if spread[best] > NODE_TOL:
            raise PlotError("%s: cannot tell which node of /%s is at the rub contact (best node "
                            "%d misses by %.3g m); give --node N" % (f.filename, group, node,
                                                                    spread[best]))
    if node not in ux or node not in uy:
        raise PlotError("%s: --node %d: /%s has no columns 'node%d u_x [m]', 'node%d u_y [m]' "
                        "(nodes: %s)" % (f.filename, node, group, node, node,
                                         ", ".join(str(n) for n in nodes)))
    world = np.asarray(d[:, [ux[node], uy[node]]], dtype=float)
    return Orbit(t, world=world, rel=rel, ring=world - rel,
                 source="%s node %d (u_x, u_y)" % (group.split("/")[-1], node))


def orbit_of(f, contact, a):
    """The Orbit of the rotor centre at the contact (see Orbit)."""
    a = with_defaults(a)
    if a.node_frame:
        t, x, y, _ = body_xy(f, "frames/" + a.node_frame, a.columns)
        return _with_ring(f, a, Orbit(t, world=np.stack([x, y], 1),
                                      source="frame " + a.node_frame))
    if a.body and a.node is None and (a.columns or _has_xy(f, a.body)):
        t, x, y, _ = body_xy(f, a.body, a.columns)
        return _with_ring(f, a, Orbit(t, world=np.stack([x, y], 1), source=a.body))
    entry = (scenario_contact(f, contact) if contact else None) or {}
    rotor, ring = entry.get("frame1"), entry.get("frame2")
    if rotor and _has_xy(f, str(rotor)):
        t, x, y, _ = body_xy(f, str(rotor))
        o = Orbit(t, world=np.stack([x, y], 1), source=str(rotor))
        ring = a.ring or ring
        if ring and _has_xy(f, str(ring)):
            tr, xr, yr, _ = body_xy(f, str(ring))
            if len(tr) == len(t):
                o.ring = np.stack([xr, yr], 1)
                o.rel = o.world - o.ring
                o.source = "%s in %s" % (rotor, ring)
        return o
    if "observers/rotor_phase" in f:
        return rotor_node_orbit(f, a)
    raise PlotError("%s: the rotor position at /%s is not known (no observers/rotor_phase, no "
                    "scenario contact in the file); give --body NAME --columns X,Y or "
                    "--node-frame NAME" % (f.filename, contact))


def _has_xy(f, body):
    g = body if "/" in body else "objects/" + body
    if g not in f or "data" not in f[g]:
        return False
    labels = labels_of(f[g]["data"])
    return any(x.split(" ")[0] == "x" for x in labels) and any(x.split(" ")[0] == "y"
                                                               for x in labels)


def _with_ring(f, a, o):
    if a.ring:
        tr, xr, yr, _ = body_xy(f, a.ring)
        if len(tr) == len(o.t):
            o.ring = np.stack([xr, yr], 1)
            o.rel = o.world - o.ring
    return o


OPTIONS = {"contact": None, "node": None, "body": None, "columns": None, "node_frame": None,
           "ring": None, "relative": False, "clearance": None, "t_range": None}


def with_defaults(a):
    """`a` (an argparse namespace of plot.py or compare.py) with every option that the
    readers above use (OPTIONS: None or False where missing)."""
    ns = argparse.Namespace(**OPTIONS)
    ns.__dict__.update(vars(a) if a is not None else {})
    return ns


def t_mask(t, a):
    """Rows inside --t-range."""
    if getattr(a, "t_range", None) is None:
        return np.ones(len(t), dtype=bool)
    lo, hi = a.t_range
    return (t >= lo) & (t <= hi)


def rub_states(f):
    """(table (n, 9) of observers/rub_state, state names) of a result file."""
    s = Series(f, "observers/rub_state")
    names = [text(x) for x in np.atleast_1d(s.attrs.get("State Names", []))]
    if not names:
        names = ["no contact", "partial rub", "synchronous full annular rub", "backward whirl",
                 "unclassified"]
    return s, names


def controller_on(f):
    """(time [s], name) of the first row where a controller's `active` column is set, or
    None: the controller's activation (controllers/<name>/data)."""
    if "controllers" not in f:
        return None
    best = None
    for name, g in f["controllers"].items():
        if not isinstance(g, h5py.Group) or "data" not in g:
            continue
        s = Series(f, "controllers/" + name)
        i = s.find("active", required=False)
        if i is None:
            continue
        on = np.flatnonzero(s.data[:, i] > 0.5)
        if len(on) and (best is None or s.t[on[0]] < best[0]):
            best = (float(s.t[on[0]]), name)
    return best


# ---------------------------------------------------------------------------------------------
# Figures: one function per WHAT, each drawing file k (0: the file, 1: the overlay) into ax.

def title(ax, main, detail):
    ax.set_title("%s\n(%s)" % (main, detail), fontsize=9)


def _mm(v):
    return 1e3 * v


def draw_orbit(ax, f, a, label, k):
    contact = find_contact(f, a.contact) if "links" in f else None
    o = orbit_of(f, contact, a)
    xy, frame = o.pick(a.relative)
    m = t_mask(o.t, a)
    ax.plot(_mm(xy[m, 0]), _mm(xy[m, 1]), "-", color=COLOURS[k], lw=0.6, label=label)
    c = clearance_of(f, contact, a.clearance)
    if c is not None and k == 0:
        centre = np.zeros(2)
        if frame.startswith("world") and o.ring is not None:
            centre = o.ring[0]  # the ring at rest, t0
        phi = np.linspace(0, 2 * math.pi, 361)
        ax.plot(_mm(centre[0] + c * np.cos(phi)), _mm(centre[1] + c * np.sin(phi)), "k--",
                lw=1.0, label="clearance %.3g mm%s" % (1e3 * c, "" if frame.startswith("rel")
                                                      else " (ring at rest)"))
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    title(ax, "Rotor orbit at the auxiliary bearing", "%s, %s" % (o.source, frame))


def draw_ring(ax, f, a, label, k):
    contact = find_contact(f, a.contact) if "links" in f else None
    xy, src = None, None
    try:
        o = orbit_of(f, contact, a)
        if o.ring is not None:
            xy, t, src = o.ring, o.t, "ring centre"
    except PlotError:
        if a.ring:
            raise
    if xy is None:
        group = _ring_body(f, a)
        if group is None:
            raise PlotError("%s: the ring body is not known; give --ring NAME%s"
                            % (f.filename, available(f, "objects")))
        s = Series(f, group)
        ix, iy = s.find("x", False), s.find("y", False)
        if ix is None:
            ix, iy = s.find("q[0]"), s.find("q[1]")
        xy, t, src = s.data[:, [ix, iy]], s.t, group.split("/", 1)[1]
    m = t_mask(t, a)
    ax.plot(_mm(xy[m, 0]), _mm(xy[m, 1]), "-", color=COLOURS[k], lw=0.6, label=label)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    title(ax, "Orbit of the auxiliary bearing", "%s, world coordinates" % src)


def draw_deflection(ax, f, a, label, k):
    contact = find_contact(f, a.contact)
    c = clearance_of(f, contact, a.clearance)
    try:
        o = orbit_of(f, contact, a)
        xy, frame = o.pick(a.relative)
        t, r, src = o.t, np.hypot(xy[:, 0], xy[:, 1]), "|r|, %s, %s" % (o.source, frame)
    except PlotError:
        if c is None:
            raise
        s = Series(f, contact)
        t, r, src = s.t, c - s.col("g_N"), "clearance - g_N of " + contact
    if c is not None and k == 0:
        ax.axhline(_mm(c), color="k", ls=":", lw=0.9, label="clearance %.3g mm" % (1e3 * c))
    if a.versus == "speed":
        s, _ = rub_states(f)
        rpm = revolution_rpm(f, s)
        peak = [np.max(r[(t >= t0) & (t < t1)], initial=0.0) for t0, t1 in zip(s.t, s.col("t_end"))]
        ax.plot(rpm, _mm(np.array(peak)), "o", color=COLOURS[k], ms=3,
                label=(label + ": " if label else "") + "peak per revolution")
        ax.set_xlabel("spin speed (mean over the revolution) [rpm]")
        ax.set_ylabel("peak rotor deflection per revolution [mm]")
        title(ax, "Rotor deflection over the speed", src)
        return
    m = t_mask(t, a)
    ax.plot(t[m], _mm(r[m]), "-", color=COLOURS[k], lw=0.8, label=label)
    ax.set_xlabel("time t [s]")
    ax.set_ylabel("rotor deflection [mm]")
    title(ax, "Rotor deflection at the auxiliary bearing", src)


def draw_phase(ax, f, a, label, k):
    if "observers/rotor_phase" in f:
        s = Series(f, "observers/rotor_phase")
        t, ph, src = s.t, s.col("psi unwrapped"), "observers/rotor_phase"
    else:
        contact = find_contact(f, a.contact)
        o = orbit_of(f, contact, a)
        xy, frame = o.pick(True)
        t, ph, src = o.t, np.unwrap(np.arctan2(xy[:, 1], xy[:, 0])), "%s, %s" % (o.source, frame)
    m = t_mask(t, a)
    ax.plot(t[m], ph[m], "-", color=COLOURS[k], lw=0.9, label=label)
    ax.set_xlabel("time t [s]")
    ax.set_ylabel("phase angle psi of the rotor centre [rad]")
    title(ax, "Phase angle of the rotor centre", "relative to the ring centre, %s" % src)


def revolution_rpm(f, s):
    """Mean spin speed [rpm] of each revolution of observers/rub_state (table s): the mean of
    d gamma / dt (observers/rotor_phase) over its rows, else one turn over its duration."""
    t0, t1 = s.t, s.col("t_end")
    if "observers/rotor_phase" not in f:
        return 60.0 / (t1 - t0)
    ph = Series(f, "observers/rotor_phase")
    omega = np.gradient(ph.col("gamma"), ph.t)
    out = []
    for a_, b_ in zip(t0, t1):
        m = (ph.t >= a_) & (ph.t < b_)
        out.append(np.mean(omega[m]) * 30.0 / math.pi if m.any() else 60.0 / (b_ - a_))
    return np.array(out)


def draw_force(ax, f, a, label, k):
    contact = find_contact(f, a.contact)
    if a.versus == "speed":
        s, _ = rub_states(f)
        rpm = revolution_rpm(f, s)
        ax.plot(rpm, s.col("peak force la_N"), "o", color=COLOURS[k], ms=3,
                label=(label + ": " if label else "") + "peak per revolution")
        ax.set_xlabel("spin speed (mean over the revolution) [rpm]")
        ax.set_ylabel("peak contact force la_N per revolution [N]")
        title(ax, "Contact force over the speed", "%s, observers/rub_state" % contact)
        return
    s = Series(f, contact)
    i = s.find("la_N")
    if s.unit(i) != "N":
        raise PlotError("%s: /%s/data column '%s' is not a force in [N]"
                        % (s.file, s.group, s.labels[i]))
    m = t_mask(s.t, a)
    la = s.data[m, i]
    if (getattr(a, "force_axis", None) or "log") == "log":
        # kN impacts and tens of N of permanent contact on one readable axis; open contact
        # (la_N = 0) sits on the floor.
        ax.plot(s.t[m], np.maximum(la, FORCE_FLOOR), "-", color=COLOURS[k], lw=0.7, label=label)
        ax.set_yscale("log")
        ax.set_ylim(bottom=FORCE_FLOOR)
        ax.set_ylabel("contact force la_N [N] (log; open contact at %g N)" % FORCE_FLOOR)
    else:
        ax.plot(s.t[m], la, "-", color=COLOURS[k], lw=0.7, label=label)
        ax.set_ylabel("contact force la_N [N]")
    ax.set_xlabel("time t [s]")
    title(ax, "Contact force", "%s, average force over the output interval" % contact)


def draw_rubstate(ax, f, a, label, k):
    s, names = rub_states(f)
    t0, t1 = s.t, s.col("t_end")
    state = s.col("state").astype(int)
    peak, mean = s.col("peak force la_N"), s.col("mean force la_N")
    m = t_mask(t0, a) & t_mask(t1, a)
    n = a.n_files
    floor = 1.0  # [N] bottom of the log axis: revolutions without contact reach it
    # Bars: file k takes the k-th of n equal parts of each revolution.
    for ts, te, st, pk, mn in zip(t0[m], t1[m], state[m], peak[m], mean[m]):
        w = (te - ts) / n
        x = ts + k * w
        colour = STATE_COLOURS[st % len(STATE_COLOURS)]
        ax.add_patch(Rectangle((x, floor), 0.92 * w, max(pk, floor) - floor, facecolor=colour,
                               edgecolor="k" if k else "none", lw=0.4, hatch="//" if k else None))
        if mn > floor:
            ax.plot([x, x + 0.92 * w], [mn, mn], "k-", lw=1.0)
    # The strip: one band per file at the top of the axes, coloured by the state.
    trans = mtransforms.blended_transform_factory(ax.transData, ax.transAxes)
    band = 0.06
    y0 = 1.0 - band * (k + 1)
    for ts, te, st in zip(t0[m], t1[m], state[m]):
        ax.add_patch(Rectangle((ts, y0), te - ts, band * 0.9, transform=trans,
                               facecolor=STATE_COLOURS[st % len(STATE_COLOURS)], edgecolor="w",
                               lw=0.5, hatch="//" if k else None))
    if label:
        ax.text(0.005, y0 + band * 0.45, label, transform=ax.transAxes, fontsize=7,
                va="center")
    ax.set_yscale("log")
    # Data up to (1 - n bands - a margin) of the height; the strips above.
    top = max(getattr(ax, "_rub_top", 10.0), float(np.max(peak[m])) if m.any() else 10.0)
    ax._rub_top = top
    share = 1.0 - band * n - 0.04
    ax.set_ylim(floor, floor * (top / floor) ** (1.0 / share))
    lo = float(np.min(t0[m])) if m.any() else 0.0
    hi = float(np.max(t1[m])) if m.any() else 1.0
    if k:
        lo, hi = min(lo, ax.get_xlim()[0]), max(hi, ax.get_xlim()[1])
    ax.set_xlim(lo, hi)
    ax.set_xlabel("time t (revolutions of the spin) [s]")
    ax.set_ylabel("peak contact force per revolution [N]")
    title(ax, "Rub state per revolution", "bars: peak force, lines: mean force")
    if k == a.n_files - 1:
        handles = [Patch(facecolor=c, label=nm) for c, nm in zip(STATE_COLOURS, names)]
        if n > 1:
            handles.append(Patch(facecolor="w", edgecolor="k", hatch="//",
                                 label="hatched: %s" % (label or "overlay")))
        ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7)
        ax._own_legend = True


def draw_campbell(ax, path, a, label, k):
    try:
        data = plot_campbell.read_campbell(path)
    except plot_campbell.CampbellError as e:
        raise PlotError(str(e))
    plot_campbell.draw_campbell(ax, data, label=label if a.n_files > 1 else None,
                                linewidth=1.2 if k == 0 else 0.9, annotate=(k == 0))


def draw_energy(ax, f, a, label, k):
    s = Series(f, "observers/energy")
    m = t_mask(s.t, a)
    for i in range(1, len(s.labels)):
        ax.plot(s.t[m], s.data[m, i], "-" if k == 0 else "--", lw=0.9,
                label=(label + ": " if label else "") + s.labels[i])
    ax.set_xlabel("time t [s]")
    ax.set_ylabel("energy [J]")
    title(ax, "Mechanical energy", "observers/energy")


def draw_solver(ax, f, a, label, k):
    s = Series(f, "solver")
    m = t_mask(s.t, a)
    ax.plot(s.t[m], s.col("iterations")[m], "-", color=COLOURS[k], lw=0.8,
            label=(label + ": " if label else "") + "iterations (last step)")
    j = s.find("max iterations since last row", required=False)
    if j is not None:
        ax.plot(s.t[m], s.data[m, j], "-", color=COLOURS[k], lw=0.6, alpha=0.5,
                label=(label + ": " if label else "") + "max since last row")
    ax.set_xlabel("time t [s]")
    ax.set_ylabel("solver iterations [-]")
    title(ax, "Contact solver", "solver/data")


# ---------------------------------------------------------------------------------------------
# The tracking runs of [T 2.6.1] (controller/tools/tracking_circle, tests/controller/tracking.h):
# --what tracking, a figure of its own.

TRACKING_WINDOW = 0.2    # [s] default statistics window: the last 0.2 s (10 periods), as the test
TRACKING_PERIODS = 3     # periods of the 50 Hz circle drawn over time without --t-range
TRACKING_PERIOD = 0.02   # [s]
TRACKING_FORMAT = ("[tracking] %-34s rms e60 %6.2f um, e61 %6.2f um | peak e60 %6.2f um, "
                   "e61 %6.2f um | peak F60 %6.1f N, F61 %6.1f N")  # test_cascade.cpp's line


class TrackingFile:
    """One tracking run: the columns of the figure and the statistics (TR3) of
    tests/controller/tracking.h over the rows with t >= t_end - window (every row is a
    controller sample; the row at t = 0 precedes the first one and is left out)."""

    def __init__(self, f, window=None):
        c = Series(f, "controllers/cascade")
        sen = Series(f, "observers/sensors")
        self.file = f.filename
        self.t = c.t
        if "links/actuators" in f:  # the stand-in's ideal actuators: F60, F61
            act = Series(f, "links/actuators")
            acts, F = [act], [act.col("F60"), act.col("F61")]
            self.force_label = "actuator force k_i,lin i [N]"
        else:  # the rig's linkage: the magnetic actuators' force F (AB1)
            groups = [g for g in ("links/active_bearing/actuator60", "links/active_bearing/actuator61")
                      if g in f]
            if len(groups) != 2:
                raise PlotError("%s: neither /links/actuators nor the active bearing's "
                                "/links/active_bearing/actuator60, 61 (a tracking run's file?)"
                                % self.file)
            acts = [Series(f, g) for g in groups]
            F = [a.col("force F") for a in acts]
            self.force_label = "actuator force F [N]"
        for s in [sen] + acts:
            if len(s.t) != len(self.t) or not np.array_equal(s.t, self.t):
                raise PlotError("%s: /%s/data and /controllers/cascade/data have different rows"
                                % (self.file, s.group))
        self.target = np.column_stack((c.col("r_a,d y"), c.col("r_a,d z")))
        self.ring = np.column_stack((sen.col("ring y"), sen.col("ring z")))
        self.e = np.column_stack((c.col("e60"), c.col("e61")))
        self.F = np.column_stack(F)
        self.dist = None
        if "links/ring load" in f:
            d = Series(f, "links/ring load")
            self.dist = np.column_stack((d.col("F_y"), d.col("F_z")))
        self.window = tracking_window(f, window)
        t_end = float(f.attrs.get("t_end [s]", self.t[-1]))
        self.in_window = (self.t >= t_end - self.window - 1e-12) & (self.t > 0.0)
        if not self.in_window.any():
            raise PlotError("%s: no row in the statistics window of the last %g s"
                            % (self.file, self.window))
        e, F = self.e[self.in_window], self.F[self.in_window]
        self.rms = np.sqrt(np.mean(e ** 2, axis=0))
        self.peak = np.max(np.abs(e), axis=0)
        self.F_peak = np.max(np.abs(F), axis=0)
        self.samples = int(self.in_window.sum())

    def condition(self):
        """'no disturbance' or 'N N rotating disturbance', as the test names its runs."""
        if self.dist is None:
            return "no disturbance"
        return "%g N rotating disturbance" % round(float(np.max(np.hypot(*self.dist.T))), 6)

    def line(self, label):
        name = "%s, %s" % (label, self.condition())
        return TRACKING_FORMAT % ((name,) + tuple(1e6 * self.rms) + tuple(1e6 * self.peak)
                                  + tuple(self.F_peak))


def tracking_window(f, given=None):
    """The statistics window [s]: --window, else the run's own (`statistics window [s]` in the
    root attribute `rubsim model`, written by tracking_circle), else 0.2 s."""
    if given is not None:
        return float(given)
    described = text(f.attrs.get("rubsim model", ""))
    m = re.search(r"statistics window \[s\]:\s*([-+0-9.eE]+)", described)
    return float(m.group(1)) if m else TRACKING_WINDOW


def draw_tracking(fig, rows, labels, a):
    """rows: one list of result files per row; labels: one text per file of a row."""
    axes = fig.subplots(len(rows), 4, squeeze=False)
    for r, files in enumerate(rows):
        ax_path, ax60, ax61, ax_F = axes[r]
        condition = None
        for k, (path, label) in enumerate(zip(files, labels)):
            with open_h5(path) as f:
                run = TrackingFile(f, a.window)
            print(run.line(label))
            condition = condition or run.condition()
            w = run.in_window
            if a.t_range is not None:
                m = t_mask(run.t, a)
            else:
                m = run.t >= run.t[-1] - TRACKING_PERIODS * TRACKING_PERIOD - 1e-12
            if k == 0:  # one period of the target: dashes that do not overlap
                p = run.t >= run.t[-1] - TRACKING_PERIOD - 1e-12
                ax_path.plot(_mm(run.target[p, 0]), _mm(run.target[p, 1]), "--", color="k",
                             lw=0.8, label="target r_a,d")
            ax_path.plot(_mm(run.ring[w, 0]), _mm(run.ring[w, 1]), "-", color=COLOURS[k],
                         lw=0.7, label=label)
            for j, ax in ((0, ax60), (1, ax61)):
                ax.plot(run.t[m], 1e6 * run.e[m, j], "-", color=COLOURS[k], lw=0.8,
                        label="%s: rms %.1f um, peak %.1f um" % (label, 1e6 * run.rms[j],
                                                                1e6 * run.peak[j]))
            ax_F.plot(run.t[m], run.F[m, 0], "--", color=COLOURS[k], lw=0.7,
                      label="%s: F60 (peak %.0f N)" % (label, run.F_peak[0]))
            ax_F.plot(run.t[m], run.F[m, 1], "-", color=COLOURS[k], lw=0.8,
                      label="%s: F61 (peak %.0f N)" % (label, run.F_peak[1]))
            if k == 0 and run.dist is not None:
                ax_F.plot(run.t[m], run.dist[m, 0], ":", color="0.45", lw=0.8,
                          label="disturbance F_y, F_z")
                ax_F.plot(run.t[m], run.dist[m, 1], ":", color="0.45", lw=0.8)
        detail = "%s; statistics: last %g s" % (condition, run.window)
        ax_path.set_aspect("equal", adjustable="datalim")
        ax_path.set_xlabel("ring centre y [mm]")
        ax_path.set_ylabel("ring centre z [mm]")
        title(ax_path, "Ring centre and target circle", "%s; last %g s" % (condition, run.window))
        for j, ax in ((0, ax60), (1, ax61)):
            ax.set_xlabel("time t [s]")
            ax.set_ylabel("e%d = x%d,d - x%d [um]" % (60 + j, 60 + j, 60 + j))
            title(ax, "Tracking error, actuator %d" % (60 + j), detail)
            ax.axhline(0.0, color="k", lw=0.4)
        ax_F.set_xlabel("time t [s]")
        ax_F.set_ylabel(run.force_label)
        title(ax_F, "Actuator forces", detail)
        ax_path.grid(True, lw=0.3)
        ax_path.legend(loc="best", fontsize=6)
        for ax, ncol in ((ax60, 1), (ax61, 1), (ax_F, 2)):  # the legend above the curves
            lo, hi = ax.get_ylim()
            ax.set_ylim(lo, hi + 0.45 * (hi - lo))
            ax.grid(True, lw=0.3)
            ax.legend(loc="upper left", fontsize=6, ncol=ncol)


# ---------------------------------------------------------------------------------------------
# Measured records (read by `rubsim measured`, scripts/measured.py) and signal analysis
# (scripts/signals.py, SA1-SA10): spectrum, full spectrum, orders, waterfall, for result files
# and measured records alike.

SIGNAL_WHATS = ("spectrum", "fullspectrum", "orders", "waterfall")


class Signals:
    """The signals of one file on its rows: t [s], x, y [m] (orbit), force [N], gamma [rad]
    (spin angle; None when unknown), and a text saying where they came from."""

    def __init__(self, t, x=None, y=None, force=None, gamma=None, source=""):
        self.t, self.x, self.y, self.force, self.gamma, self.source = t, x, y, force, gamma, source

    def get(self, name, path):
        v = {"x": self.x, "y": self.y, "force": self.force}.get(name)
        if v is None:
            raise PlotError("%s: no signal '%s' (%s)" % (path, name, self.source))
        return v

    def spin_hz(self, mask=None):
        """Mean spin frequency [Hz] over the rows (or None)."""
        if self.gamma is None:
            return None
        m = np.ones(len(self.t), dtype=bool) if mask is None else mask
        t, g = self.t[m], self.gamma[m]
        return float((g[-1] - g[0]) / (t[-1] - t[0]) / (2 * math.pi)) if len(t) > 1 else None


def signals_of(f, a):
    """Signals of a result file (orbit as --what orbit draws it, la_N of the contact, gamma of
    observers/rotor_phase) or of a `rubsim measured` export (measured/data)."""
    if "measured/data" in f:
        rec = measured.Record(f.filename)
        return Signals(rec.t, rec.get("x"), rec.get("y"), rec.get("force"), rec.spin_angle(),
                       "measured record %s" % os.path.basename(str(rec.source)))
    contact = find_contact(f, a.contact) if "links" in f else None
    o = orbit_of(f, contact, a)
    xy, frame = o.pick(a.relative)
    t = o.t
    force = gamma = None
    if contact:
        s = Series(f, contact)
        force = np.interp(t, s.t, s.col("la_N"))
    if "observers/rotor_phase" in f:
        ph = Series(f, "observers/rotor_phase")
        gamma = np.interp(t, ph.t, ph.col("gamma"))
    return Signals(t, xy[:, 0], xy[:, 1], force, gamma, "%s, %s" % (o.source, frame))


def _signal_unit(name):
    return ("um", 1e6) if name in ("x", "y") else ("N", 1.0)


def _order_lines(ax, spin_hz, fmax, k, backward=False):
    if not spin_hz or k:
        return
    for n in range(1, 6):
        for sign in ((1, -1) if backward else (1,)):
            if n * spin_hz <= fmax:
                ax.axvline(sign * n * spin_hz, color="0.6", ls=":", lw=0.7)
                if n > 1 and spin_hz < fmax / 30.0:
                    continue  # lines too close for their labels: only 1x is named
                ax.text(sign * n * spin_hz, 1.0, "%s%dx" % ("-" if sign < 0 else "", n),
                        transform=mtransforms.blended_transform_factory(ax.transData,
                                                                        ax.transAxes),
                        fontsize=6, ha="center", va="bottom", color="0.4")


def draw_spectrum(ax, f, a, label, k):
    sig = signals_of(f, a)
    m = t_mask(sig.t, a)
    name = a.signal or "x"
    unit, scale = _signal_unit(name)
    fr, amp = signals.spectrum(sig.t[m], sig.get(name, f.filename)[m])  # (SA6)
    fmax = a.fmax or fr[-1]
    keep = fr <= fmax
    ax.plot(fr[keep], scale * amp[keep], "-", color=COLOURS[k], lw=0.8, label=label)
    _order_lines(ax, sig.spin_hz(m), fmax, k)
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("amplitude of %s [%s]" % (name, unit))
    if k == 0:
        title(ax, "Spectrum of %s" % name, "Hann window, %s" % sig.source)


def draw_fullspectrum(ax, f, a, label, k):
    sig = signals_of(f, a)
    m = t_mask(sig.t, a)
    fr, amp = signals.full_spectrum(sig.t[m], sig.get("x", f.filename)[m],
                                    sig.get("y", f.filename)[m])  # (SA7)
    fmax = a.fmax or fr[-1]
    keep = np.abs(fr) <= fmax
    ax.plot(fr[keep], 1e6 * amp[keep], "-", color=COLOURS[k], lw=0.8, label=label)
    ax.axvline(0.0, color="k", lw=0.5)
    _order_lines(ax, sig.spin_hz(m), fmax, k, backward=True)
    ax.set_xlabel("whirl frequency [Hz] (< 0 backward, > 0 forward)")
    ax.set_ylabel("orbit amplitude [um]")
    if k == 0:
        title(ax, "Full spectrum of the orbit", sig.source)


def draw_orders(ax, f, a, label, k):
    sig = signals_of(f, a)
    if sig.gamma is None:
        raise PlotError("%s: orders need the spin angle (observers/rotor_phase, or a speed or "
                        "angle column of the measured record)" % f.filename)
    m = t_mask(sig.t, a)
    t, g = sig.t[m], sig.gamma[m]
    z = sig.get("x", f.filename)[m] + 1j * sig.get("y", f.filename)[m]
    for i, n in enumerate(a.orders):
        comps = signals.orders(g, z, n)  # (SA8)
        if not comps:
            raise PlotError("%s: no complete revolution in the rows" % f.filename)
        idx = np.array([c[0] for c in comps])
        if a.versus == "speed":
            nxt = np.append(idx[1:], len(t) - 1)
            xs = 60.0 * (g[nxt] - g[idx]) / (2 * math.pi) / (t[nxt] - t[idx])
            ax.set_xlabel("spin speed [rpm]")
        else:
            xs = t[idx]
            ax.set_xlabel("time t [s] (start of the revolution)")
        col = "C%d" % ((i + 3 * k) % 10)
        lab = (label + ": " if label else "")
        ax.plot(xs, 1e6 * np.abs([c[1] for c in comps]), "o-", color=col, lw=0.9, ms=2.5,
                label=lab + "%dx forward" % n)
        ax.plot(xs, 1e6 * np.abs([c[2] for c in comps]), "s--", color=col, lw=0.9, ms=2.5,
                label=lab + "%dx backward" % n)
    ax.set_ylabel("order amplitude per revolution [um]")
    if k == 0:
        title(ax, "Orders of the orbit", "forward and backward whirl at n x the spin, %s"
              % sig.source)


def draw_waterfall(ax, f, a, label, k):
    sig = signals_of(f, a)
    if sig.gamma is None:
        raise PlotError("%s: a waterfall needs the spin (observers/rotor_phase, or a speed or "
                        "angle column of the measured record)" % f.filename)
    m = t_mask(sig.t, a)
    t = sig.t[m]
    omega = np.gradient(sig.gamma[m], t)
    name = a.signal or "orbit"
    window = a.window or max((t[-1] - t[0]) / 20.0, 1e-9)
    if name == "orbit":
        rows = signals.waterfall(t, sig.get("x", f.filename)[m], omega, window,
                                 y=sig.get("y", f.filename)[m])  # (SA10)
        unit, scale = "um", 1e6
    else:
        unit, scale = _signal_unit(name)
        rows = signals.waterfall(t, sig.get(name, f.filename)[m], omega, window)
    if not rows:
        raise PlotError("%s: --window %g s is longer than the rows" % (f.filename, window))
    rpm = np.array([r[0] for r in rows]) * 30.0 / math.pi
    # over the speed for a run-up; over time (a cascade) when the speed varies by < 1 %
    by_speed = rpm.max() - rpm.min() > 0.01 * abs(rpm.mean())
    where = rpm if by_speed else t[0] + 0.5 * window * np.arange(len(rows))
    if k == 0:  # the first file fixes the scales, the overlay is drawn with them
        top = max(float(np.max(r[2])) for r in rows) or 1.0
        step = (where.max() - where.min()) / max(len(rows) - 1, 1) or 1.0
        ax._waterfall = (top, step, by_speed)
    top, step, by_speed0 = getattr(ax, "_waterfall", (1.0, 1.0, by_speed))
    if not by_speed0:
        where = t[0] + 0.5 * window * np.arange(len(rows))
    fmax = a.fmax or float(rows[0][1][-1])
    for (w, fr, amp), base in zip(rows, where):
        keep = np.abs(fr) <= fmax
        ax.plot(fr[keep], base + 2.5 * step * amp[keep] / top, "-", color=COLOURS[k], lw=0.6)
    if k == 0 and by_speed0:
        lo, hi = where.min(), where.max() + 2.5 * step
        for n in range(1, 4):
            for sign in ((1, -1) if name == "orbit" else (1,)):
                ax.plot([sign * n * lo / 60.0, sign * n * hi / 60.0], [lo, hi], ":", color="0.5",
                        lw=0.7)
    elif k == 0:
        _order_lines(ax, sig.spin_hz(m), fmax, k, backward=name == "orbit")
    ax.plot([], [], "-", color=COLOURS[k], label=label)
    ax.set_xlabel("frequency [Hz]" + (" (< 0 backward whirl)" if name == "orbit" else ""))
    ax.set_ylabel("%s (spectra drawn at theirs; peak %.3g %s)"
                  % ("spin speed [rpm]" if by_speed0 else "window start [s]", scale * top, unit))
    if k == 0:
        title(ax, "Waterfall of %s" % ("the full spectrum" if name == "orbit" else name),
              "windows of %.3g s, order lines%s, %s" % (window, " 1x-3x" if by_speed0 else "",
                                                       sig.source))


def draw_measured_orbit(ax, f, a, label, k):
    sig = signals_of(f, a)
    m = t_mask(sig.t, a)
    ax.plot(_mm(sig.get("x", f.filename)[m]), _mm(sig.get("y", f.filename)[m]), "-",
            color=COLOURS[k], lw=0.6, label=label)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    if k == 0:
        title(ax, "Rotor orbit", sig.source)


def draw_measured_force(ax, f, a, label, k):
    sig = signals_of(f, a)
    m = t_mask(sig.t, a)
    ax.plot(sig.t[m], sig.get("force", f.filename)[m], "-", color=COLOURS[k], lw=0.7, label=label)
    ax.set_xlabel("time t [s]")
    ax.set_ylabel("contact force [N]")
    if k == 0:
        title(ax, "Contact force", sig.source)


def draw_measured_deflection(ax, f, a, label, k):
    sig = signals_of(f, a)
    m = t_mask(sig.t, a)
    r = np.hypot(sig.get("x", f.filename), sig.get("y", f.filename))
    ax.plot(sig.t[m], _mm(r[m]), "-", color=COLOURS[k], lw=0.8, label=label)
    ax.set_xlabel("time t [s]")
    ax.set_ylabel("rotor deflection [mm]")
    if k == 0:
        title(ax, "Rotor deflection", sig.source)


DRAW_MEASURED = {"orbit": draw_measured_orbit, "force": draw_measured_force,
                 "deflection": draw_measured_deflection}


def drawer(f, what):
    """The drawing function of `what` for this file (result file or measured export)."""
    if what in SIGNAL_WHATS:
        return DRAW_SIGNALS[what]
    if "measured/data" in f and what in DRAW_MEASURED:
        return DRAW_MEASURED[what]
    return DRAW[what]


def is_result_file(path):
    """Whether path is an HDF5 file that rubsim wrote (a run, a modal file or an export)."""
    try:
        with h5py.File(path, "r", swmr=True) as f:
            return any(g in f for g in ("links", "objects", "observers", "measured", "modal"))
    except Exception:  # noqa: BLE001 - not HDF5 (a CSV record) or a MATLAB file
        return False


def import_measured_files(files, a):
    """With --map, every file that is not a rubsim file is a measured record: replaced by its
    `rubsim measured` export, aligned by --align against the first file (a result file), and
    classified (--rubstate in --what) with the first file's clearance."""
    if not a.map:
        return files
    out = []
    for k, path in enumerate(files):
        if is_result_file(path):
            out.append(path)
            continue
        if not os.path.exists(path):
            raise PlotError("%s: no such file" % path)
        try:
            shift = 0.0
            rub = None
            if k > 0 and (a.align or "rubstate" in a.what):
                with open_h5(files[0]) as f0:
                    ref = signals_of(f0, a)
                    contact = find_contact(f0, a.contact) if "links" in f0 else None
                    clearance = clearance_of(f0, contact, a.clearance)
                if a.align:
                    first = measured.import_record(a.map, path, rubsim=a.rubsim)
                    shift, _ = measured.alignment(ref, measured.Record(first), a.align)
                if "rubstate" in a.what:
                    if clearance is None:
                        raise PlotError("rubstate of %s needs the clearance: give --clearance"
                                        % path)
                    rub = {"clearance": clearance, "contact_force": a.contact_force}
            out.append(measured.import_record(a.map, path, rubstate=rub, rubsim=a.rubsim,
                                              shift=shift))
        except (measured.MeasuredError, signals.SignalError) as e:
            raise PlotError(str(e))
    return out


DRAW_SIGNALS = {"spectrum": draw_spectrum, "fullspectrum": draw_fullspectrum,
                "orders": draw_orders, "waterfall": draw_waterfall}


# ---------------------------------------------------------------------------------------------
# --movie: the orbit as a movie (matplotlib.animation, Debian's ffmpeg for MP4, Pillow for GIF).

def movie_rows(n, every=None, limit=MOVIE_FRAMES):
    """Indices of the rows drawn as frames: every N-th of n rows (default: the smallest N that
    gives at most `limit` frames)."""
    if every is None:
        every = max(1, -(-n // limit))
    if every < 1:
        raise PlotError("--every must be >= 1 (got %d)" % every)
    return np.arange(0, n, every)


def _movie_writer(path, fps):
    from matplotlib import animation
    ext = os.path.splitext(path)[1].lower()
    if ext == ".gif":
        return animation.PillowWriter(fps=fps)
    if ext == ".mp4":
        if not animation.writers.is_available("ffmpeg"):
            raise PlotError("%s: writing MP4 needs ffmpeg (Debian package ffmpeg; scripts/setup "
                            "installs it), or write a .gif" % path)
        return animation.FFMpegWriter(fps=fps, codec="libx264", extra_args=["-pix_fmt", "yuv420p"])
    raise PlotError("--movie %s: the file name must end in .mp4 or .gif" % path)


def write_orbit_movie(path, h5, a, size):
    """The orbit movie of --movie (see the module text); returns the number of frames."""
    w, h = size
    if path.lower().endswith(".mp4") and (w % 2 or h % 2):
        raise PlotError("--size %d,%d: an MP4 needs an even width and height" % (w, h))
    writer = _movie_writer(path, a.fps)
    with open_h5(h5) as f:
        contact = find_contact(f, a.contact) if "links" in f else None
        o = orbit_of(f, contact, a)
        xy, frame = o.pick(a.relative)
        c = clearance_of(f, contact, a.clearance)
        m = t_mask(o.t, a)
        if not m.any():
            raise PlotError("%s: no row in --t-range %g,%g" % (h5, a.t_range[0], a.t_range[1]))
        t = o.t[m]
        xy = xy[m]
        ring = o.ring[m] if (frame.startswith("world") and o.ring is not None) else np.zeros_like(xy)
        la = np.zeros(len(t))
        if contact is not None:
            s = Series(f, contact)
            la = np.interp(t, s.t, s.col("la_N"))
        states = None
        if "observers/rub_state" in f:
            rs, names = rub_states(f)
            states = (rs.t, rs.col("t_end"), rs.col("state").astype(int), names)
    rows = movie_rows(len(t), a.every)
    fig = plt.figure(figsize=(w / a.dpi, h / a.dpi), dpi=a.dpi)
    ax = fig.add_subplot(1, 1, 1)
    span = np.max(np.abs(xy - ring)) if len(xy) else 0.0
    reach = max(span, c or 0.0) * 1.15 or 1e-3
    lo = np.min(ring, axis=0) - reach
    hi = np.max(ring, axis=0) + reach
    ax.set_xlim(_mm(lo[0]), _mm(hi[0]))
    ax.set_ylim(_mm(lo[1]), _mm(hi[1]))
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.grid(True, lw=0.3)
    phi = np.linspace(0, 2 * math.pi, 121)
    trail, = ax.plot([], [], "-", color=COLOURS[0], lw=0.8, label="orbit (last %g s)" % a.trail)
    dot, = ax.plot([], [], "o", color=COLOURS[0], ms=4)
    circle, = ax.plot([], [], "k--", lw=1.0,
                      label="clearance %.3g mm" % (1e3 * c) if c is not None else None)
    centre, = ax.plot([], [], "k+", ms=8, label="ring centre")
    la_max = float(np.max(la)) if len(la) else 0.0
    arrow_len = c if c is not None else reach / 3
    arrow = [None]
    ax.legend(loc="upper right", fontsize=7)
    with writer.saving(fig, path, a.dpi):
        for k in rows:
            m_trail = (t >= t[k] - a.trail) & (t <= t[k])
            trail.set_data(_mm(xy[m_trail, 0]), _mm(xy[m_trail, 1]))
            dot.set_data([_mm(xy[k, 0])], [_mm(xy[k, 1])])
            centre.set_data([_mm(ring[k, 0])], [_mm(ring[k, 1])])
            if c is not None:
                circle.set_data(_mm(ring[k, 0] + c * np.cos(phi)), _mm(ring[k, 1] + c * np.sin(phi)))
            if arrow[0] is not None:
                arrow[0].remove()
                arrow[0] = None
            d = xy[k] - ring[k]
            r = math.hypot(d[0], d[1])
            if la[k] > 0.0 and la_max > 0.0 and r > 0.0:
                n = -d / r  # from the ring wall towards its centre: the force on the rotor
                L = arrow_len * la[k] / la_max
                arrow[0] = ax.annotate("", xy=(_mm(xy[k, 0] + L * n[0]), _mm(xy[k, 1] + L * n[1])),
                                       xytext=(_mm(xy[k, 0]), _mm(xy[k, 1])),
                                       arrowprops=dict(arrowstyle="->", color="C3", lw=1.5))
            state = "not classified yet"
            if states is not None:
                i = np.flatnonzero((states[0] <= t[k]) & (t[k] < states[1]))
                if len(i):
                    code = states[2][i[0]]
                    state = states[3][code] if 0 <= code < len(states[3]) else str(code)
            ax.set_title("%st = %.4f s, la_N = %.0f N, rub state: %s\n(%s, %s)"
                         % ((a.title + ": ") if a.title else "", t[k], la[k], state, o.source,
                            frame), fontsize=8)
            writer.grab_frame()
    plt.close(fig)
    return len(rows)


DRAW = {"orbit": draw_orbit, "force": draw_force, "deflection": draw_deflection,
        "phase": draw_phase, "ring": draw_ring, "rubstate": draw_rubstate,
        "energy": draw_energy, "solver": draw_solver}


def palette_png(path, colors):
    """Rewrites the PNG with a palette of `colors` colours (python3-pil, a dependency of
    python3-matplotlib): the same pixel size, a third of the bytes for line plots."""
    from PIL import Image
    with Image.open(path) as im:
        q = im.convert("RGB").quantize(colors=min(256, colors), method=Image.Quantize.FASTOCTREE)
    q.save(path, optimize=True)


def grid(n):
    """(rows, columns) of the panels for n figures."""
    return {1: (1, 1), 2: (1, 2), 3: (1, 3), 4: (2, 2)}.get(n, ((n + 2) // 3, 3))


def parse_whats(text_):
    whats = [w.strip() for w in text_.split(",") if w.strip()]
    bad = [w for w in whats if w not in WHATS]
    if not whats or bad:
        raise argparse.ArgumentTypeError("unknown figure %s (choose from %s)"
                                         % (", ".join(bad) or "''", ", ".join(WHATS)))
    return whats


def parse_range(text_):
    try:
        lo, hi = (float(v) for v in text_.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError("--t-range takes A,B in seconds (got '%s')" % text_)
    if hi <= lo:
        raise argparse.ArgumentTypeError("--t-range A,B needs A < B (got '%s')" % text_)
    return lo, hi


def add_measured_options(p):
    """The options of measured records and signal analysis (plot.py and compare.py)."""
    p.add_argument("--map", help="column map of the measured record(s) (YAML, "
                                 "docs/measurement-format.md): files that are not rubsim files "
                                 "are read through it by `rubsim measured`")
    p.add_argument("--align", help="measured record's time alignment to the first file: "
                                   "SHIFT [s], xcorr:SIGNAL[:MAX_SHIFT] (cross-correlation), "
                                   "event:SIGNAL:THRESHOLD (first exceedance, e.g. the first "
                                   "impact event:force:50); SIGNAL x, y or force")
    p.add_argument("--contact-force", type=float, default=0.0,
                   help="measured rub state: contact where the force exceeds this [N]")
    p.add_argument("--rubsim", help="the rubsim executable that reads measured records "
                                    "(default: $RUBSIM_EXE, the PATH, the build trees)")
    if not any(o.dest == "signal" for o in p._actions):
        p.add_argument("--signal", help="spectrum / waterfall: x, y, force (waterfall: also orbit, "
                                        "the default; spectrum: x)")
    p.add_argument("--orders", type=lambda s_: [int(v) for v in s_.split(",")], default=[1, 2, 3],
                   help="orders: the orders n to draw (default 1,2,3)")
    p.add_argument("--fmax", type=float, help="spectra: highest frequency drawn [Hz]")
    if not any(o.dest == "window" for o in p._actions):
        p.add_argument("--window", type=float, help="waterfall: window length [s]")


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("h5", help="rubsim result file (HDF5); for campbell the output of rubsim modal")
    p.add_argument("--what", required=True, type=parse_whats,
                   help="figure(s), comma-separated: " + ", ".join(WHATS))
    p.add_argument("--contact", help="contact name (links/NAME); default: links/rub or the first "
                                     "circle-in-circle contact")
    p.add_argument("--node", type=int, help="rotor FE node at the auxiliary bearing (rub scenarios; "
                                            "default: found)")
    p.add_argument("--body", help="rotor body for the orbit (objects/NAME)")
    p.add_argument("--columns", help="X,Y columns of --body: indices or label text")
    p.add_argument("--node-frame", help="rotor node frame for the orbit (frames/NAME/data)")
    p.add_argument("--ring", help="ring body (objects/NAME): orbit relative to it, ring orbit")
    p.add_argument("--relative", action="store_true",
                   help="orbit and deflection relative to the ring centre (default: world)")
    p.add_argument("--clearance", type=float, help="radial clearance [m]")
    p.add_argument("--t-range", type=parse_range, help="A,B: only rows with A <= t <= B [s]")
    p.add_argument("--versus", choices=("time", "speed"), default="time",
                   help="force and deflection over time (default) or their peak per revolution "
                        "over the spin speed")
    p.add_argument("--force-axis", choices=("log", "linear"), default="log",
                   help="force: contact force axis (default log: impacts of kN and permanent "
                        "contact of tens of N both readable)")
    p.add_argument("--overlay", help="second result file drawn over the first")
    p.add_argument("--labels", help="legend texts A,B for the file and the overlay")
    p.add_argument("--title", help="title over the whole figure")
    p.add_argument("--size", default="1000,700", help="image size W,H in pixels (default 1000,700)")
    p.add_argument("--dpi", type=int, default=100)
    p.add_argument("--colors", type=int, default=0,
                   help="N > 0: store the PNG with a palette of N colours (smaller files)")
    p.add_argument("--disturbed", help="tracking: A.h5[,B.h5], the second row (the runs with the "
                                       "disturbance, in the order of the first)")
    p.add_argument("--window", type=float,
                   help="tracking: statistics over the last WINDOW seconds [s] (default: the "
                        "run's own, else 0.2); waterfall: the window of each spectrum [s] "
                        "(default: a 20th of the rows)")
    p.add_argument("--movie", help="orbit movie OUT.mp4 or OUT.gif instead of a PNG (--what orbit)")
    p.add_argument("--fps", type=int, default=25, help="--movie: frames per second (default 25)")
    p.add_argument("--every", type=int,
                   help="--movie: a frame every N-th output row (default: at most %d frames)"
                        % MOVIE_FRAMES)
    p.add_argument("--trail", type=float, default=MOVIE_TRAIL,
                   help="--movie: trailing orbit [s] (default %g)" % MOVIE_TRAIL)
    p.add_argument("-o", "--output", help="PNG file to write")
    add_measured_options(p)
    a = p.parse_args(argv)
    if not a.output and not a.movie:
        p.error("give -o OUT.png (or --movie OUT.mp4|OUT.gif with --what orbit)")
    try:
        w, h = (int(v) for v in a.size.split(","))
        if w < 50 or h < 50:
            raise ValueError
    except ValueError:
        p.error("--size takes W,H in pixels (at least 50 each)")
    files = [a.h5] + ([a.overlay] if a.overlay else [])
    a.n_files = len(files)
    if a.labels:
        labels = a.labels.split(",")
        if len(labels) != len(files):
            p.error("--labels needs %d texts for %d files" % (len(files), len(files)))
    else:
        labels = [os.path.basename(x) for x in files] if a.overlay else [None]
    if a.movie:
        try:
            if a.what != ["orbit"] or a.overlay:
                raise PlotError("--movie draws --what orbit of one file (got --what %s%s)"
                                % (",".join(a.what), " and --overlay" if a.overlay else ""))
            if a.fps < 1 or not a.trail > 0:
                raise PlotError("--fps must be >= 1 and --trail > 0 (got %d, %g)"
                                % (a.fps, a.trail))
            n = write_orbit_movie(a.movie, a.h5, a, (w, h))
        except PlotError as e:
            print("plot.py: error: %s" % e, file=sys.stderr)
            return 1
        print("plot.py: wrote %s (%d frames)" % (a.movie, n))
        return 0
    try:
        files = import_measured_files(files, a)
        if "campbell" in a.what and len(a.what) > 1:
            raise PlotError("campbell reads the output of `rubsim modal`: draw it alone")
        if "tracking" in a.what and len(a.what) > 1:
            raise PlotError("tracking is a figure of its own: draw it alone")
        if a.disturbed and a.what != ["tracking"]:
            raise PlotError("--disturbed belongs to --what tracking")
        fig = plt.figure(figsize=(w / a.dpi, h / a.dpi), dpi=a.dpi)
        if a.what == ["tracking"]:
            rows = [files]
            if a.disturbed:
                rows.append(a.disturbed.split(","))
                if len(rows[1]) != len(files):
                    raise PlotError("--disturbed needs %d files, as the first row (got '%s')"
                                    % (len(files), a.disturbed))
            draw_tracking(fig, rows, [x if x else "run" for x in labels], a)
            a.what = []
        rows, cols = grid(len(a.what))
        for n, what in enumerate(a.what):
            ax = fig.add_subplot(rows, cols, n + 1)
            for k, (path, label) in enumerate(zip(files, labels)):
                if what == "campbell":
                    draw_campbell(ax, path, a, label, k)
                    continue
                with open_h5(path) as f:
                    drawer(f, what)(ax, f, a, label, k)
            ax.grid(True, lw=0.3)
            if not getattr(ax, "_own_legend", False) and ax.get_legend_handles_labels()[0]:
                ax.legend(loc="best", fontsize=7)
        if a.title:
            fig.suptitle(a.title, fontsize=11)
            fig.tight_layout(rect=(0, 0, 1, 0.96))
        else:
            fig.tight_layout()
        fig.savefig(a.output, dpi=a.dpi)  # no bbox_inches: the image is exactly W x H
        plt.close(fig)
        if a.colors > 0:
            palette_png(a.output, a.colors)
    except PlotError as e:
        print("plot.py: error: %s" % e, file=sys.stderr)
        return 1
    print("plot.py: wrote %s" % a.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())
