#!/usr/bin/python3
"""Tests of `rubsim animate` (app/animate_command.h) on real result files (CTest scripts_animate).

    /usr/bin/python3 test_animate.py RUBSIM RUB_U.h5 HAMMER_C.h5 RING.h5 MODAL.h5 OUT

RUB_U.h5: examples/rig12_500rpm_uncontrolled.yaml to 1.45 s (Craig-Bampton rotor, ring on its
mount); HAMMER_C.h5: examples/rig12_600rpm_hammer_controlled.yaml, short (full FE rotor, the ring
on the five-body linkage of the active auxiliary bearing); RING.h5: examples/disk_in_ring.yaml (a
planar disk in a ring, no rotor); MODAL.h5: `rubsim modal` output (no bodies: an error). The XDMF
files are resolved here with xml.etree and h5py (DataItems in XML, HDF and HyperSlab form), apart
from the writer; tests/scripts/test_animate_paraview.py reads them with ParaView. Checks:
  - one time step per row kept by --t-range and --every, at the result's times;
  - the full rotor: every node drawn at (S q[5i], S q[5i+1], z_i), z increasing from 0;
  - the reduced rotor: the node at the rub contact drawn at S (the rotor centre relative to the
    ring, observers/rotor_phase, + the ring's q[0], q[1]): an interior-free physical check that
    u = T x and the scale are applied; every node between the bearings drawn;
  - --scale S' draws S'/S times the deflection; the scale is written in the XDMF and the companion;
  - the contact's la_N and g_N in the XDMF point into the result file itself, at the right row;
  - the drawn disk circle has the contact's radius1, the ring radius1 + S (radius2 - radius1);
  - a model without a rotor (S = 1): the bodies drawn at the result's x, y;
  - bad input (a modal file, a missing file, --t-range B,A or text, an empty range, --scale <= 0,
    --every 0) exits 1 with one line naming the file or the option, never a traceback.
Exit status 0 when every check passes, 1 otherwise.
"""
import os
import sys
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
import check_helpers as h  # noqa: E402
from check_helpers import check  # noqa: E402

h.require_modules()

import h5py  # noqa: E402
import numpy as np  # noqa: E402

if len(sys.argv) != 7:
    print(__doc__, file=sys.stderr)
    sys.exit(2)
rubsim, rub_u, hammer_c, ring, modal, out = sys.argv[1:]
os.makedirs(out, exist_ok=True)


def text(x):
    return x.decode() if isinstance(x, bytes) else str(x)


def item_raw(node, base):
    """The values of an XDMF DataItem in XML or HDF form (an HDF path relative to the XDMF)."""
    if node.get("Format", "XML") == "XML":
        return np.array(node.text.split(), dtype=float)
    path, ds = node.text.strip().split(":", 1)
    with h5py.File(os.path.join(base, path), "r") as f:
        return np.asarray(f[ds][()], dtype=float)


def item(node, base):
    """The values of an XDMF DataItem (XML, HDF or a HyperSlab of one), flat."""
    if node.get("ItemType") == "HyperSlab":
        sel, src = list(node)
        start, stride, count = item(sel, base).astype(int).reshape(3, -1)
        data = item_raw(src, base)
        idx = tuple(slice(a, a + s * c, s) for a, s, c in zip(start, stride, count))
        return data[idx].ravel()
    return item_raw(node, base).ravel()


class Animation:
    """An XDMF file of rubsim animate: its time steps, each a dict grid name -> (points (n, 3),
    {attribute: values})."""

    def __init__(self, path):
        self.path = path
        self.base = os.path.dirname(os.path.abspath(path))
        self.root = ET.parse(path).getroot()
        domain = self.root.find("Domain")
        self.info = {i.get("Name"): i.get("Value") for i in domain.findall("Information")}
        self.steps = domain.find("Grid").findall("Grid")
        self.times = np.array([float(g.find("Time").get("Value")) for g in self.steps])

    def step(self, j):
        grids = {}
        for g in self.steps[j].findall("Grid"):
            pts = item(g.find("Geometry").find("DataItem"), self.base).reshape(-1, 3)
            attrs = {a.get("Name"): item(a.find("DataItem"), self.base) for a in g.findall("Attribute")}
            grids[g.get("Name")] = (pts, attrs)
        return grids


def animate(*args):
    return h.run([rubsim, "animate"] + list(args))


def series(path, group):
    with h5py.File(path, "r") as f:
        d = f[group]["data"]
        return np.asarray(d[()], dtype=float), [text(x) for x in d.attrs["Column Label"]]


def radius_about_centre(pts):
    c = pts.mean(axis=0)
    r = np.hypot(pts[:, 0] - c[0], pts[:, 1] - c[1])
    return c, float(r.mean()), float(r.max() - r.min())


# --- the reduced rotor on its mounted ring --------------------------------------------------
xu = os.path.join(out, "rub_u.xdmf")
code, so, se = animate(rub_u, "-o", xu, "--t-range", "1.0,1.2", "--every", "5")
check(code == 0 and os.path.isfile(xu) and os.path.isfile(os.path.join(out, "rub_u.anim.h5")),
      "rub_u: rubsim animate exits 0, writes the XDMF and its companion (%s%s)" % (so.strip(), se.strip()))
rot, rot_labels = series(rub_u, "objects/rotor")
t = rot[:, 0]
rows = np.flatnonzero((t >= 1.0) & (t <= 1.2))[::5]
A = Animation(xu)
check(len(A.times) == len(rows) and np.array_equal(A.times, t[rows]),
      "rub_u: %d time steps at the result's times (rows in 1.0..1.2 s, every 5th; got %d)"
      % (len(rows), len(A.times)))
S = float(A.info.get("scale", "nan"))
with h5py.File(os.path.join(out, "rub_u.anim.h5"), "r") as f:
    S_companion = float(f.attrs["scale [-]"])
check(S == 100.0 and S_companion == 100.0, "rub_u: default scale 100 in the XDMF (%g) and the "
      "companion (%g)" % (S, S_companion))
phase, ph_labels = series(rub_u, "observers/rotor_phase")
ringq, _ = series(rub_u, "objects/ring")
lk, lk_labels = series(rub_u, "links/rub")
i_la = [i for i, x in enumerate(lk_labels) if x.startswith("la_N")][0]
i_g = lk_labels.index("g_N [m]")
worst_node, worst_la, worst_circle = 0.0, 0.0, 0.0
n_nodes = None
for j in (0, len(rows) // 2, len(rows) - 1):
    k = rows[j]
    g = A.step(j)
    pts = g["rotor"][0]
    n_nodes = len(pts)
    centre = phase[k, 1:3] + ringq[k, 1:3]  # rotor centre, world [m]
    d = np.max(np.abs(pts[:, :2] / S - centre), axis=1)
    worst_node = max(worst_node, float(np.min(d)))
    la, gap = g["rub contact"][1]["la_N [N]"][0], g["rub contact"][1]["g_N [m]"][0]
    worst_la = max(worst_la, abs(la - lk[k, i_la]), abs(gap - lk[k, i_g]) * 1e6)
    circ = g["rub circles"][0]
    _, r_disk, s1 = radius_about_centre(circ[:48])
    _, r_ring, s2 = radius_about_centre(circ[48:])
    worst_circle = max(worst_circle, abs(r_ring - r_disk - S * 0.3e-3), s1, s2)
check(worst_node < 1e-12, "rub_u (Craig-Bampton): a node drawn at S x (rotor centre relative to the "
      "ring + the ring's q[0], q[1]) (worst %.2g m)" % worst_node)
check(n_nodes == 32 and bool(np.all(np.diff(pts[:, 2]) > 0)),
      "rub_u: every one of the %s nodes drawn (interior ones from u = T x), z increasing" % n_nodes)
check(worst_la < 1e-12, "rub_u: la_N and g_N of the XDMF point at the result's row (worst %.2g)"
      % worst_la)
check(worst_circle < 1e-9, "rub_u: ring circle radius = disk radius + S x 0.3 mm, circles round "
      "(worst %.2g m)" % worst_circle)
with open(xu) as fh:
    xml_text = fh.read()
check(os.path.basename(rub_u) + ":/links/rub/data" in xml_text,
      "rub_u: the XDMF points into the result file itself (links/rub/data)")

# --scale: the deflection scales, z does not.
xs = os.path.join(out, "rub_u_s10.xdmf")
code, _, se = animate(rub_u, "-o", xs, "--t-range", "1.0,1.2", "--every", "5", "--scale", "10", "-q")
B = Animation(xs)
p100, p10 = A.step(3)["rotor"][0], B.step(3)["rotor"][0]
check(code == 0 and float(B.info["scale"]) == 10.0 and
      np.allclose(p10[:, :2] * 10.0, p100[:, :2], rtol=0, atol=1e-15) and
      np.array_equal(p10[:, 2], p100[:, 2]),
      "rub_u: --scale 10 draws a tenth of the scale-100 deflection, the same z")

# --- the full rotor on the active auxiliary bearing -------------------------------------------
xc = os.path.join(out, "hammer_c.xdmf")
code, so, se = animate(hammer_c, "-o", xc)
check(code == 0, "hammer_c: rubsim animate exits 0 (%s%s)" % (so.strip(), se.strip()))
C = Animation(xc)
rot, rot_labels = series(hammer_c, "objects/rotor")
nq = sum(1 for x in rot_labels if x.startswith("q["))
worst = 0.0
for j in (0, len(C.times) // 2, len(C.times) - 1):
    k = int(np.flatnonzero(rot[:, 0] == C.times[j])[0])
    pts = C.step(j)["rotor"][0]
    q = rot[k, 1:1 + nq]
    n = nq // 5
    worst = max(worst, float(np.max(np.abs(pts[:, 0] - 100.0 * q[0::5][:n]))),
                float(np.max(np.abs(pts[:, 1] - 100.0 * q[1::5][:n]))))
check(len(pts) == nq // 5 and worst == 0.0 and pts[0, 2] == 0.0 and bool(np.all(np.diff(pts[:, 2]) > 0)),
      "hammer_c (full FE): every node drawn at (100 q[5i], 100 q[5i+1], z_i), z from 0 up "
      "(%d nodes, worst %.2g m)" % (len(pts), worst))
g = C.step(len(C.times) - 1)
check("bodies" in g and len(g["bodies"][0]) == 5 and "links" in g and len(g["links"][0]) > 0,
      "hammer_c: the five linkage bodies and the linkage's segments are drawn")

# --- a planar disk in a ring, no rotor: S = 1, the bodies at the result's x, y ------------------
xr = os.path.join(out, "ring.xdmf")
code, so, se = animate(ring, "-o", xr, "--every", "50")
R = Animation(xr)
disk, labels = series(ring, "objects/disk")
j = len(R.times) - 1
k = int(np.flatnonzero(disk[:, 0] == R.times[j])[0])
bodies = R.step(j)["bodies"][0]
ix, iy = labels.index("x [m]"), labels.index("y [m]")
dist = np.min(np.hypot(bodies[:, 0] - disk[k, ix], bodies[:, 1] - disk[k, iy]))
check(code == 0 and float(R.info["scale"]) == 1.0 and dist == 0.0,
      "disk_in_ring: scale 1 without a rotor, the disk drawn at its x, y (%.2g m)" % dist)

# --- bad input ------------------------------------------------------------------------------
bad = [((modal,), os.path.basename(modal)),
       ((os.path.join(out, "missing.h5"),), "missing.h5"),
       ((rub_u, "--t-range", "1.2,1.0"), "--t-range"),
       ((rub_u, "--t-range", "abc"), "--t-range"),
       ((rub_u, "--t-range", "5,6"), "no output row"),
       ((rub_u, "--scale", "-1"), "--scale"),
       ((rub_u, "--every", "0"), "--every")]
for args, needle in bad:
    code, so, se = animate(*(list(args) + ["-o", os.path.join(out, "bad.xdmf")]))
    check(code == 1 and needle in se and "Traceback" not in se and len(se.strip().splitlines()) == 1,
          "bad input %s: exit 1, one line naming '%s' (%d: %s)" % (" ".join(args[1:]) or args[0],
                                                                  needle, code, se.strip()))

sys.exit(h.finish())
