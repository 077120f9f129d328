#!/usr/bin/python3
"""Tests of `rubsim animate` (app/animate_command.h) on real result files (CTest scripts_animate).

    /usr/bin/python3 test_animate.py RUBSIM RUB_U.h5 RUB_C.h5 HAMMER_C.h5 HC.h5 RING.h5 MODAL.h5 OUT

RUB_U.h5: examples/rig12_500rpm_uncontrolled.yaml to 1.45 s (Craig-Bampton rotor, ring on its
mount); RUB_C.h5: examples/rig12_500rpm_controlled.yaml to 1.45 s (its twin on the active
auxiliary bearing: the linkage moves under the cascade after the load at 1.0 s); HAMMER_C.h5:
examples/rig12_600rpm_hammer_controlled.yaml, short (full FE rotor, the ring on the five-body
linkage of the active auxiliary bearing); HC.h5: tests/scripts/rig12_hammer_hunt_crossley.yaml,
short (the Hunt-Crossley rub contact, a force element, closed after 4 ms); RING.h5: examples/disk_in_ring.yaml (a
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
  - sensors (A6): one grid per position / velocity / angle / angular-velocity sensor, named as
    the sensor (none for the actuators' load washers); the rotor sensors' point at (S q[5i],
    S q[5i+1], z_i) of the full FE rotor's node at their z; the ring sensors' point that of a frame
    fixed on the ring body (the offset found at row 0, then the ring's x, y, phi columns at every
    row, scaled); a segment of the written length along the measured axis; the measured value
    from observers/sensors at the row;
  - actuators (A7): a segment per actuator, the armature end at q0 + S (q - q0) of the armature
    body's x, y columns, the stator end (unscaled) in the stator body's axes (phi column) at
    (s0 + x, 0) behind the armature with x the actuator's displacement column of links/<name> and
    s0 the same at every row; i, x, F from links/<name> at the row;
  - the Hunt-Crossley contact (A5'): the point on the drawn ring, on the line through the drawn
    ring centre (S x the ring's q[0], q[1]) and disk centre (S x the node's q columns), S g_N
    (links/rub) outside the drawn disk circle; the force's normal component F_N and tangential
    magnitude |F_T| of links/rub, zero where open; F_N, |F_T|, g_N, closed read from links/rub;
  - bad input (a modal file, a missing file, --t-range B,A or text, an empty range, --scale <= 0,
    --every 0) exits 1 with one line naming the file or the option, never a traceback.
Exit status 0 when every check passes, 1 otherwise.
"""
import os
import re
import sys
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
import check_helpers as h  # noqa: E402
from check_helpers import check  # noqa: E402

h.require_modules()

import h5py  # noqa: E402
import numpy as np  # noqa: E402

if len(sys.argv) != 9:
    print(__doc__, file=sys.stderr)
    sys.exit(2)
rubsim, rub_u, rub_c, hammer_c, hc, ring, modal, out = sys.argv[1:]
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
nq = sum(1 for x in rot_labels if re.match(r"node\d+ (u_x|u_y|beta_x|beta_y|theta_z) \[", x))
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

# --- sensors (A6) -----------------------------------------------------------------------------
def rot2(phi):
    c, s_ = np.cos(phi), np.sin(phi)
    return np.array([[c, -s_], [s_, c]])


FRAME_SENSORS = {"sensors/rotor y": 0, "sensors/rotor z": 1, "sensors/ring y": 0,
                 "sensors/ring z": 1, "sensors/shaft speed": 2}  # name -> measured world axis
sens, sens_labels = series(hammer_c, "observers/sensors")
g = C.step(len(C.times) - 1)
L = float(C.info.get("sensor segment [m]", "nan"))
drawn_sensors = sorted(n for n in g if n.startswith("sensors/"))
check(drawn_sensors == sorted(FRAME_SENSORS) and 0.01 < L < 0.1,
      "hammer_c: one grid per sensor on a frame, named as the sensor, none for the load washers "
      "x60, F60 (%s; segment %.3g m)" % (", ".join(drawn_sensors), L))
worst_pt, worst_seg, worst_val = 0.0, 0.0, 0.0
z_nodes = g["rotor"][0][:, 2]
for j in (0, len(C.times) // 2, len(C.times) - 1):
    k = int(np.flatnonzero(rot[:, 0] == C.times[j])[0])
    g = C.step(j)
    q = rot[k, 1:1 + nq]
    for name, axis in FRAME_SENSORS.items():
        pts, attrs = g[name]
        e = np.zeros(3)
        e[axis] = 1.0
        worst_seg = max(worst_seg, float(np.max(np.abs(pts[1] - pts[0] - L * e))))
        column = next(c for c, x in enumerate(sens_labels) if x.startswith(name + " ["))
        worst_val = max(worst_val, abs(attrs["measured"][0] - sens[k, column]))
        if name.startswith("sensors/rotor") or name == "sensors/shaft speed":
            i = int(np.argmin(np.abs(z_nodes - pts[0, 2])))
            expected = np.array([100.0 * q[5 * i], 100.0 * q[5 * i + 1], z_nodes[i]])
            worst_pt = max(worst_pt, float(np.max(np.abs(pts[0] - expected))))
check(worst_pt == 0.0, "hammer_c: the rotor sensors drawn at (100 q[5i], 100 q[5i+1], z_i) of the "
      "full FE rotor's node at their z (worst %.2g m)" % worst_pt)
check(worst_seg < 1e-15, "hammer_c: each sensor's segment is %.3g m along its measured axis "
      "(x, y; the shaft speed z) (worst %.2g m)" % (L, worst_seg))
check(worst_val == 0.0, "hammer_c: a sensor's measured value is observers/sensors' column at the "
      "row (worst %.2g)" % worst_val)

# The linkage moving: the controlled 500 rpm run, every 20th row from t = 0 (row 0: q0).
xcr = os.path.join(out, "rub_c.xdmf")
code, so, se = animate(rub_c, "-o", xcr, "--every", "20", "-q")
check(code == 0, "rub_c: rubsim animate exits 0 (%s)" % se.strip())
D = Animation(xcr)
Sd = float(D.info["scale"])
ringb, _ = series(rub_c, "objects/active_bearing/ring")
t_c = ringb[:, 0]
check(D.times[0] == 0.0 and Sd == 100.0, "rub_c: the first step is the initial row, scale 100")
g0 = D.step(0)


def rigid_point(name, body, axis_frame=False):
    """Worst deviation of a point drawn on `body` from the frame of fixed offset (found at row 0)
    moved by the body's x, y, phi columns and scaled; and the largest drawn motion."""
    p0 = g0[name][0][0]
    o = rot2(body[0, 3]).T @ (p0[:2] - body[0, 1:3])
    worst, moved = 0.0, 0.0
    for j in range(0, len(D.times), 7):
        k = int(np.flatnonzero(t_c == D.times[j])[0])
        p = D.step(j)[name][0][0]
        r = body[k, 1:3] + rot2(body[k, 3]) @ o
        expected = p0[:2] + Sd * (r - (body[0, 1:3] + rot2(body[0, 3]) @ o))
        worst = max(worst, float(np.max(np.abs(p[:2] - expected))), abs(p[2] - p0[2]))
        moved = max(moved, float(np.max(np.abs(p[:2] - p0[:2]))))
    return worst, moved


w_ring, m_ring = max(rigid_point(n, ringb) for n in ("sensors/ring y", "sensors/ring z"))
check(w_ring < 1e-12 and m_ring > 1e-3,
      "rub_c: the ring sensors drawn at a frame fixed on the ring body, moved by its x, y, phi "
      "columns, scaled (worst %.2g m; drawn motion up to %.3g m)" % (w_ring, m_ring))

# --- actuators (A7) ---------------------------------------------------------------------------
worst_arm, worst_axis, worst_attr, moved = 0.0, 0.0, 0.0, 0.0
s0s = []
n_act = 0
for a in ("60", "61"):
    name = "active_bearing/actuator" + a
    arm, _ = series(rub_c, "objects/active_bearing/armature" + a)
    sta, _ = series(rub_c, "objects/active_bearing/stator" + a)
    act, act_labels = series(rub_c, "links/" + name)
    ix = act_labels.index("displacement x [m]")
    i_F, i_i = act_labels.index("force F [N]"), act_labels.index("current i [A]")
    P0 = g0[name][0]
    n_act += int(P0.shape == (2, 3))
    for j in range(0, len(D.times), 5):
        k = int(np.flatnonzero(t_c == D.times[j])[0])
        P, attrs = D.step(j)[name]
        # the armature end: the armature body's own frame, q0 + S (q - q0)
        expected = arm[0, 1:3] + Sd * (arm[k, 1:3] - arm[0, 1:3])
        worst_arm = max(worst_arm, float(np.max(np.abs(P[1, :2] - expected))))
        moved = max(moved, float(np.max(np.abs(P[1, :2] - P0[1, :2]))))
        # the stator end, unscaled, in the stator's axes: (s0 + x, 0) behind the armature
        stator = P0[0, :2] + (P[0, :2] - P0[0, :2]) / Sd
        d = rot2(sta[k, 3]).T @ (arm[k, 1:3] - stator)
        s0s.append(d[0] - act[k, ix])
        worst_axis = max(worst_axis, abs(d[1]))
        worst_attr = max(worst_attr, abs(attrs["x [m]"][0] - act[k, ix]),
                         abs(attrs["F [N]"][0] - act[k, i_F]), abs(attrs["i [A]"][0] - act[k, i_i]))
check(n_act == 2, "rub_c: both actuators drawn, a segment each")
check(worst_arm < 1e-12 and moved > 1e-3,
      "rub_c: an actuator's armature end at q0 + S (q - q0) of the armature body's x, y "
      "(worst %.2g m; drawn motion up to %.3g m)" % (worst_arm, moved))
check(worst_axis < 1e-9 and np.ptp(s0s[:len(s0s) // 2]) < 1e-9 and np.ptp(s0s[len(s0s) // 2:]) < 1e-9,
      "rub_c: the stator end on the stator's axis behind the armature, at s0 + x with x the "
      "actuator's displacement (off axis %.2g m, s0 within %.2g m)"
      % (worst_axis, max(np.ptp(s0s[:len(s0s) // 2]), np.ptp(s0s[len(s0s) // 2:]))))
check(worst_attr == 0.0, "rub_c: the actuators' i, x, F point at links/<actuator> at the row")

# --- the Hunt-Crossley contact (A5') ----------------------------------------------------------
xh = os.path.join(out, "hc.xdmf")
code, so, se = animate(hc, "-o", xh, "--every", "2")
check(code == 0 and "1 contact(s)" in so, "hc: rubsim animate exits 0, one contact (%s%s)"
      % (so.strip(), se.strip()))
H = Animation(xh)
Sh = float(H.info["scale"])
rot_h, rot_h_labels = series(hc, "objects/rotor")
ring_h, _ = series(hc, "objects/ring")
lk, lk_labels = series(hc, "links/rub")
col = {c: [i for i, x in enumerate(lk_labels) if x.startswith(c)][0]
       for c in ("g_N", "delta'", "F_N", "|F_T|", "closed")}
nq_h = sum(1 for x in rot_h_labels if re.match(r"node\d+ (u_x|u_y|beta_x|beta_y|theta_z) \[", x))
worst_pt, worst_gap, worst_f, worst_attr = 0.0, 0.0, 0.0, 0.0
closed_steps, peak, checked = 0, 0.0, 0
for j in range(len(H.times)):
    k = int(np.flatnonzero(rot_h[:, 0] == H.times[j])[0])
    g = H.step(j)
    if j == 0:
        check("rub contact" in g and "rub circles" in g,
              "hc: the Hunt-Crossley contact drawn as 'rub contact' and 'rub circles'")
    p, attrs = g["rub contact"]
    p, f = p[0], attrs["force [N]"]
    F_N, F_T = lk[k, col["F_N"]], lk[k, col["|F_T|"]]
    for name, c in (("F_N [N]", "F_N"), ("|F_T| [N]", "|F_T|"), ("g_N [m]", "g_N"),
                    ("delta' [m/s]", "delta'"), ("closed [-]", "closed")):
        worst_attr = max(worst_attr, abs(attrs[name][0] - lk[k, col[c]]))
    closed_steps += int(lk[k, col["closed"]] == 1.0)
    peak = max(peak, F_N)
    z = g["rotor"][0][:, 2]
    i = int(np.argmin(np.abs(z - p[2])))
    q = rot_h[k, 1:1 + nq_h]
    c1 = Sh * np.array([q[5 * i], q[5 * i + 1]])  # the disk centre as drawn
    c2 = Sh * ring_h[k, 1:3]                      # the ring centre as drawn
    if np.linalg.norm(c1 - c2) < 1e-12:           # concentric (row 0): no direction to check
        continue
    checked += 1
    e = (c1 - c2) / np.linalg.norm(c1 - c2)
    _, r_disk, _ = radius_about_centre(g["rub circles"][0][:48])
    worst_pt = max(worst_pt, abs(np.cross(p[:2] - c2, e)), abs(z[i] - p[2]),
                   float(np.dot(c1 - p[:2], e) > 0))
    worst_gap = max(worst_gap, abs(np.linalg.norm(p[:2] - c1) - r_disk - Sh * lk[k, col["g_N"]]))
    f_n = -float(np.dot(f[:2], e))  # along n, the ring's normal into the disk: -e
    f_t = float(np.hypot(np.linalg.norm(f[:2] - np.dot(f[:2], e) * e), f[2]))
    worst_f = max(worst_f, abs(f_n - F_N) / max(1.0, F_N), abs(f_t - F_T) / max(1.0, F_N))
check(closed_steps > 10 and peak > 100.0, "hc: the contact closes in the short run (%d of %d steps "
      "closed, F_N up to %.0f N)" % (closed_steps, len(H.times), peak))
check(checked >= len(H.times) - 1, "hc: the drawn centres apart at %d of %d steps" % (checked, len(H.times)))
check(worst_pt < 1e-12, "hc: the contact point on the line ring centre - disk centre as drawn "
      "(S x the ring's q[0], q[1] and the node's q columns), beyond the disk centre (worst %.2g m)"
      % worst_pt)
check(worst_gap < 1e-9, "hc: the contact point S g_N (links/rub) outside the drawn disk circle: "
      "on the drawn ring (worst %.2g m)" % worst_gap)
check(worst_f < 1e-9, "hc: force [N] has the normal component F_N (against the ring's outward "
      "normal) and the tangential magnitude |F_T| of links/rub, zero where open (worst %.2g)"
      % worst_f)
check(worst_attr == 0.0, "hc: F_N, |F_T|, g_N, delta', closed point at links/rub at the row")
with open(xh) as fh:
    check(os.path.basename(hc) + ":/links/rub/data" in fh.read(),
          "hc: the XDMF points into the result file itself (links/rub/data)")

# A Hunt-Crossley result without its links/rub: one line naming the file and the group.
broken = os.path.join(out, "hc_broken.h5")
with h5py.File(hc, "r") as src, h5py.File(broken, "w") as dst:
    for key, v in src.attrs.items():
        dst.attrs[key] = v
    for grp in src:
        if grp != "links":
            src.copy(grp, dst)
code, so, se = animate(broken, "-o", os.path.join(out, "bad.xdmf"))
check(code == 1 and "hc_broken.h5" in se and "links/rub" in se and len(se.strip().splitlines()) == 1,
      "hc without links/rub: exit 1, one line naming the file and links/rub (%d: %s)"
      % (code, se.strip()))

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
