#!/usr/bin/python3
"""Measured records against simulations (issue 19; CTest scripts_measured).

    /usr/bin/python3 test_measured.py RUBSIM SCRIPTS_DIR EXAMPLES_MEASURED_DIR RUB_U.h5 OUT

RUB_U.h5 is the short run (to 1.45 s, the load at 1.0 s) of examples/rig12_500rpm_uncontrolled.yaml
(fixture scripts_rub): no contact, a partial-rub revolution, then backward whirl. Its measured-style
record is made here with examples/measured/make_standin.py's make_record (3 kHz instead of 5 kHz,
noise, quantisation, a probe offset, a clock 250 ms + 13.7 ms ahead, um / kN / rpm, ';' and decimal
commas, two dropped samples). Checks:
  - signals.py (SA1-SA10) against computations written out here: resampling exact on
    piecewise-linear data; the cross-correlation shift of a known lag within one sample; the full
    spectrum of an orbit with a known forward and backward component (amplitudes and signs); the
    order components of a known orbit; the scores against numpy, identical inputs 0 and 1;
  - `rubsim measured`: the report, bad input exits 1 naming file, column and line (no traceback);
  - the rub-state classifier (rotor/rub_state.h, through `rubsim measured --rubstate`) on the
    measured-style record gives the simulation's state in every revolution except those where the
    simulation's state switches;
  - compare.py --map: the trigger delay recovered within one sample of the record (cross-
    correlation of the force) and at the first impact; its scores equal those computed here from
    the CSV with numpy; a record that is the run itself gives 0 error and correlation 1;
  - plot.py and rubsim plot: --overlay RECORD --map and --what spectrum|fullspectrum|orders|
    waterfall give PNGs of the asked size.
"""
import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "support"))
import check_helpers as h  # noqa: E402
from check_helpers import check, check_png  # noqa: E402

h.require_modules()

import h5py  # noqa: E402
import numpy as np  # noqa: E402

RUBSIM, SCRIPTS, EXAMPLE, RUB_U, OUT = sys.argv[1:6]
sys.path.insert(0, SCRIPTS)
sys.path.insert(0, EXAMPLE)
import signals  # noqa: E402
import make_standin  # noqa: E402

os.makedirs(OUT, exist_ok=True)
PY = "/usr/bin/python3"
RATE = make_standin.RATE
CLEARANCE = 0.3e-3  # [m] examples/rig12_500rpm_uncontrolled.yaml ring: clearance


def run(cmd, **kw):
    return subprocess.run(cmd, capture_output=True, text=True, env=dict(os.environ, RUBSIM_EXE=RUBSIM),
                          **kw)


# ---- signals.py against independent computations ------------------------------------------
rng = np.random.default_rng(7)
knots_t = np.cumsum(rng.uniform(0.01, 0.05, 40))
knots_v = rng.normal(0, 1, 40)
t_new = np.sort(rng.uniform(knots_t[0], knots_t[-1], 500))
exact = []
for tt in t_new:  # piecewise-linear by hand
    i = max(0, min(len(knots_t) - 2, int(np.searchsorted(knots_t, tt) - 1)))
    s = (tt - knots_t[i]) / (knots_t[i + 1] - knots_t[i])
    exact.append(knots_v[i] + s * (knots_v[i + 1] - knots_v[i]))
res = signals.resample(knots_t, knots_v, t_new)
check(np.max(np.abs(res - np.array(exact))) <= 1e-12,
      "resampling (SA1) is exact on piecewise-linear data (max error %.2g)"
      % np.max(np.abs(res - np.array(exact))))
check(np.isnan(signals.resample(knots_t, knots_v, [knots_t[0] - 1e-3]))[0],
      "resampling outside the record gives NaN, no extrapolation")

# a train of impacts at 5 kHz; the "measured" one 12.34 ms late at 3 kHz with noise
t5 = np.arange(0, 1.0, 2e-4)
hits = rng.uniform(0.1, 0.9, 12)
pulse = lambda t: sum(np.exp(-((t - c) / 0.002) ** 2) * (1 + k % 3) for k, c in enumerate(hits))
lag = 0.01234
t3 = np.arange(0.02, 0.98, 1 / RATE)
meas = pulse(t3 - lag) + rng.normal(0, 0.02, len(t3))
shift, dt = signals.shift_by_xcorr(t5, pulse(t5), t3, meas)
check(abs(shift + lag) <= 1 / RATE,
      "cross-correlation (SA3) recovers a lag of %g s within one sample of the 3 kHz record: "
      "shift %.6g s" % (lag, shift))
ev = signals.shift_by_event(t5, pulse(t5), t3, pulse(t3 - lag), 0.5)
check(abs(ev + lag) <= 1 / RATE + 2e-4, "event alignment (SA4): shift %.6g s for a lag of %g s"
      % (ev, lag))

# full spectrum: forward 0.2 mm at 25 Hz, backward 0.05 mm at 60 Hz
tf = np.arange(0, 2.0, 1e-3)
A, fa, B, fb = 0.2e-3, 25.0, 0.05e-3, 60.0
x = A * np.cos(2 * np.pi * fa * tf) + B * np.cos(2 * np.pi * fb * tf)
y = A * np.sin(2 * np.pi * fa * tf) - B * np.sin(2 * np.pi * fb * tf)
f, amp = signals.full_spectrum(tf, x, y)
kf = int(np.argmax(np.where(f > 0, amp, 0)))
kb = int(np.argmax(np.where(f < 0, amp, 0)))
check(abs(f[kf] - fa) < 1e-9 and abs(amp[kf] - A) <= 0.01 * A,
      "full spectrum (SA7): the forward line at +%g Hz, %.4g um (given %.4g)"
      % (f[kf], 1e6 * amp[kf], 1e6 * A))
check(abs(f[kb] + fb) < 1e-9 and abs(amp[kb] - B) <= 0.01 * B,
      "full spectrum (SA7): the backward line at %g Hz, %.4g um (given %.4g)"
      % (f[kb], 1e6 * amp[kb], 1e6 * B))
check(abs(signals.whirl_ratio(tf, x, y, 10.0) - 2.5) <= 1e-12, "whirl ratio (SA9) of a 25 Hz forward orbit at "
      "10 Hz spin: 2.5")

# orders: z = F1 e^(i g) + B1 e^(-i g) + F2 e^(2 i g) at a speed that varies
g = 2 * np.pi * (10 * tf + 2 * tf ** 2)
F1, B1, F2 = 1e-4 * (1 + 1j), 3e-5, -2e-5j
z = F1 * np.exp(1j * g) + B1 * np.exp(-1j * g) + F2 * np.exp(2j * g)
o1, o2 = signals.orders(g, z, 1), signals.orders(g, z, 2)
err1 = max(max(abs(c[1] - F1), abs(c[2] - B1)) for c in o1)
err2 = max(max(abs(c[1] - F2), abs(c[2])) for c in o2)
check(len(o1) >= 20 and err1 <= 1e-3 * abs(F1) and err2 <= 1e-3 * abs(F1),
      "order components (SA8) of a known orbit over %d revolutions: 1x forward and backward, 2x "
      "(max errors %.2g, %.2g m)" % (len(o1), err1, err2))

# waterfall of a run-up: a 1x forward orbit (speed 10 -> 30 Hz in 4 s) and a backward whirl at a
# fixed 15 Hz; in every window the forward line sits at the window's mean speed, the backward one
# at -15 Hz (to the frequency resolution 1 / window)
tw = np.arange(0, 4.0, 1e-3)
spin = 10.0 + 5.0 * tw                                   # [Hz]
gw = 2 * np.pi * (10.0 * tw + 2.5 * tw ** 2)
zw = 1e-4 * np.exp(1j * gw) + 4e-5 * np.exp(-2j * np.pi * 15.0 * tw)
window = 0.5
rows_w = signals.waterfall(tw, zw.real, 2 * np.pi * spin, window, y=zw.imag)
ok_w = len(rows_w) >= 10
for w, fr, amp in rows_w:
    fwd = fr[int(np.argmax(np.where(fr > 0, amp, 0)))]
    bwd = fr[int(np.argmax(np.where(fr < 0, amp, 0)))]
    ok_w = ok_w and abs(fwd - w / (2 * np.pi)) <= 1.0 / window and abs(bwd + 15.0) <= 1.0 / window
check(ok_w, "waterfall (SA10) of a run-up: in all %d windows the 1x forward line at the window's "
      "speed and the backward whirl at -15 Hz" % len(rows_w))

# scores against numpy on a simulated pair: la_N of the run and a distorted copy
with h5py.File(RUB_U, "r") as fh:
    ph = fh["observers/rotor_phase/data"][:]
    labels = [v.decode() if isinstance(v, bytes) else v
              for v in fh["observers/rotor_phase/data"].attrs["Column Label"]]
    states = fh["observers/rub_state/data"][:]
col = {lab.split(" ")[0]: i for i, lab in enumerate(labels)}
ts, xs, ys, las = ph[:, 0], ph[:, col["x"]], ph[:, col["y"]], ph[:, col["la_N"]]
b = 0.9 * las + 20.0 * np.sin(37.0 * ts)
sc = signals.scores(las, b)
e = b - las
ref = {"rms_error": math.sqrt(np.sum(e ** 2) / len(e)),
       "nrms_error": math.sqrt(np.sum(e ** 2) / len(e)) / (las.max() - las.min()),
       "peak_difference": b.max() - las.max(), "mean_difference": b.mean() - las.mean(),
       "correlation": np.corrcoef(las, b)[0, 1]}
check(all(abs(sc[k] - v) <= 1e-9 * max(1.0, abs(v)) for k, v in ref.items()),
      "scores (SA5) = numpy: " + ", ".join("%s %.6g / %.6g" % (k, sc[k], v) for k, v in ref.items()))
same = signals.scores(las, las.copy())
check(same["rms_error"] == 0.0 and abs(same["correlation"] - 1.0) <= 1e-12
      and same["peak_difference"] == 0.0, "identical inputs: rms error 0, correlation 1")

# ---- the measured-style record of the run --------------------------------------------------
omega = np.gradient(ph[:, col["gamma"]], ts)
rows = make_standin.make_record(ts, xs, ys, las, omega)
record = os.path.join(OUT, "rub_u_record.csv")
make_standin.write_csv(record, rows, "Made by tests/scripts/test_measured.py from a simulated run.")
delay = make_standin.TRIGGER_DELAY


def write_map(name, time_offset):
    path = os.path.join(OUT, name)
    with open(path, "w") as fh:
        fh.write("file: rub_u_record.csv\ntime: {column: 'time [ms]', unit: ms}\n"
                 "time_offset: %r\nnan: skip\ncolumns:\n"
                 "  x: {column: 'probe x [um]', unit: um, offset: -12}\n"
                 "  y: {column: 'probe y [um]', unit: um}\n"
                 "  force: {column: 'load washer [kN]', unit: kN}\n"
                 "  speed: {column: 'speed [rpm]', unit: rpm}\n" % time_offset)
    return path


exact_map = write_map("exact_map.yaml", -make_standin.CLOCK_OFFSET - delay)  # the clock known
nominal_map = write_map("nominal_map.yaml", -make_standin.CLOCK_OFFSET)      # the delay unknown

p = run([RUBSIM, "measured", exact_map])
check(p.returncode == 0 and "decimal ','" in p.stdout and "2 skipped" in p.stdout
      and "delimiter ';'" in p.stdout, "rubsim measured reports the detected format and the 2 "
      "skipped rows:\n" + p.stdout)

bad = os.path.join(OUT, "bad.csv")
with open(bad, "w") as fh:
    fh.write("t;x\n0;1\n0,1;abc\n")
p = run([RUBSIM, "measured", "{file: %s, time: t, columns: {x: x}}" % bad])
check(p.returncode == 1 and "bad.csv: line 3, column 'x': 'abc' is not a number" in p.stderr
      and "Traceback" not in p.stderr, "bad input: exit 1, the file, line and column named: "
      + p.stderr.strip())

# ---- the classifier on the measured-style record -------------------------------------------
export = os.path.join(OUT, "rub_u_export.h5")
p = run([RUBSIM, "measured", exact_map, "--rubstate", "--clearance", repr(CLEARANCE),
         "--contact-force", "50", "-o", export])
check(p.returncode == 0, "rubsim measured --rubstate ran: " + p.stderr.strip())
with h5py.File(export, "r") as fh:
    mstates = fh["observers/rub_state/data"][:]
sim = [(r[0], r[1], int(r[2])) for r in states]
compared, agree, kinds = 0, 0, set()
for j, (t0, t1, s) in enumerate(sim):
    switch = (j > 0 and sim[j - 1][2] != s) or (j + 1 < len(sim) and sim[j + 1][2] != s)
    k = int(np.argmin(np.abs(mstates[:, 0] - t0)))
    if switch or abs(mstates[k, 0] - t0) > 0.5 * (t1 - t0):
        continue
    compared += 1
    kinds.add(s)
    agree += int(mstates[k, 2]) == s
check(compared >= 8 and len(kinds) >= 2 and agree == compared,
      "classifier on the measured-style record: %d of %d revolutions (states %s) as the "
      "simulation's, the switch revolutions left out" % (agree, compared, sorted(kinds)))

# ---- compare.py --map ------------------------------------------------------------------------
def compare(*args):
    return run([PY, os.path.join(SCRIPTS, "compare.py"), RUB_U, record, "--relative"] + list(args))


p = compare("--map", nominal_map, "--align", "xcorr:force:0.05", "--contact-force", "50",
            "--json", "-")
check(p.returncode == 0, "compare.py --map --align xcorr:force ran: " + p.stderr.strip())
res = json.loads(p.stdout) if p.returncode == 0 else {}
shift = res.get("shift_s", float("nan"))
check(abs(shift + delay) <= 1 / RATE, "compare: the trigger delay %g s recovered by cross-"
      "correlation of the force within one sample (1/%g s): shift %.6g s" % (delay, RATE, shift))
# the threshold: 5 x the record's noise (10 N), below the first impact (161 N in one row)
p = compare("--map", nominal_map, "--align", "event:force:50", "--json", "-")
ev = json.loads(p.stdout)["shift_s"] if p.returncode == 0 else float("nan")
check(abs(ev + delay) <= 1 / RATE + 2e-4, "compare: at the first impact (force > 50 N) the "
      "shift is %.6g s (within one sample of each record of %g s)" % (ev, -delay))

# the scores from the CSV, here with numpy
txt = np.genfromtxt(record, delimiter=";", skip_header=3, dtype=str)
num = np.array([[float(v.replace(",", ".")) if v else np.nan for v in r] for r in txt])
keep = ~np.isnan(num).any(axis=1)
num = num[keep]
tm = 1e-3 * num[:, 0] - make_standin.CLOCK_OFFSET + shift
meas_q = {"x": 1e-6 * (num[:, 1] - 12.0), "y": 1e-6 * num[:, 2], "force": 1e3 * num[:, 3]}
sim_q = {"x": xs, "y": ys, "force": las}
lo, hi = max(ts[0], tm[0]), min(ts[-1], tm[-1])
m = (ts >= lo) & (ts <= hi)
ok = bool(res)
for q in ("x", "y", "force"):
    a_ = sim_q[q][m]
    b_ = np.interp(ts[m], tm, meas_q[q])
    e = b_ - a_
    mine = {"rms_error": np.sqrt(np.mean(e ** 2)), "correlation": np.corrcoef(a_, b_)[0, 1],
            "peak_measured": b_.max(), "mean_measured": b_.mean()}
    got = res.get("scores", {}).get(q, {})
    for k, v in mine.items():
        if not (k in got and abs(got[k] - v) <= 1e-9 * max(abs(v), 1e-12)):
            ok = False
            print("  %s %s: compare %s, numpy %r" % (q, k, got.get(k), v))
check(ok, "compare's scores (rms error, correlation, peak and mean) = numpy on the CSV")
rs = res.get("rub_state") or {}
check(rs.get("compared", 0) >= 8 and rs.get("agree") == rs.get("compared"),
      "compare: rub state side by side, %s of %s revolutions agree" % (rs.get("agree"),
                                                                       rs.get("compared")))
p = compare("--map", nominal_map, "--align", "xcorr:force:0.05", "--contact-force", "50",
            "--revolutions")
check(p.returncode == 0 and "rms error" in p.stdout and "whirl ratio" in p.stdout
      and "(switch)" in p.stdout, "compare prints the table, the orbit and the revolutions:\n"
      + p.stdout)

# the run itself as a "record": 0 error, correlation 1
self_csv = os.path.join(OUT, "self.csv")
with open(self_csv, "w") as fh:
    fh.write("t,x,y,F,gamma,closed\n")
    for r in zip(ts, xs, ys, las, ph[:, col["gamma"]], ph[:, col["contact"]]):
        fh.write(",".join(repr(float(v)) for v in r) + "\n")
self_map = ("{time: t, columns: {x: x, y: y, force: F, angle: gamma, contact: closed}, file: %s}"
            % self_csv)
p = run([PY, os.path.join(SCRIPTS, "compare.py"), RUB_U, self_csv, "--relative", "--map", self_map,
         "--json", "-"])
r2 = json.loads(p.stdout) if p.returncode == 0 else {"scores": {}}
check(p.returncode == 0 and all(r2["scores"][q]["rms_error"] == 0.0 and
                                abs(r2["scores"][q]["correlation"] - 1) <= 1e-12
                                for q in ("x", "y", "force")),
      "the run as its own record: rms error 0 and correlation 1 for x, y, force")
revs = (r2.get("rub_state") or {}).get("revolutions", [])
check(p.returncode == 0 and len(revs) >= 10 and all(r["simulation"] == r["measured"] for r in revs),
      "the run as its own record: the classifier gives the run's state in all %d revolutions, "
      "the switch revolutions included" % len(revs))

p = run([PY, os.path.join(SCRIPTS, "compare.py"), RUB_U, bad, "--map",
         "{file: %s, time: t, columns: {x: x}}" % bad])
check(p.returncode == 1 and "line 3, column 'x'" in p.stderr and "Traceback" not in p.stderr,
      "compare.py with a bad record: exit 1 naming line and column: " + p.stderr.strip())

# ---- figures -------------------------------------------------------------------------------
def plot(name, *args, size=(900, 600)):
    out = os.path.join(OUT, name + ".png")
    p = run([PY, os.path.join(SCRIPTS, "plot.py"), RUB_U, "--size", "%d,%d" % size, "-o", out]
            + list(args))
    check(p.returncode == 0, "plot.py %s: %s" % (name, p.stderr.strip()))
    check_png(out, size, name)


plot("overlay", "--what", "orbit,force,deflection,rubstate", "--relative", "--overlay", record,
     "--map", nominal_map, "--align", "xcorr:force:0.05", "--contact-force", "50",
     "--t-range", "0.9,1.45", size=(1200, 900))
plot("signals", "--what", "spectrum,fullspectrum,orders,waterfall", "--relative", "--overlay",
     record, "--map", exact_map, "--fmax", "400", "--t-range", "1.1,1.45", size=(1200, 900))
plot("spectrum_force", "--what", "spectrum", "--signal", "force", "--fmax", "500")
plot("orders_speed", "--what", "orders", "--versus", "speed", "--relative", "--orders", "1,2")
out = os.path.join(OUT, "rubsim_plot.png")
p = subprocess.run([RUBSIM, "plot", RUB_U, "--what", "fullspectrum", "--relative", "--overlay",
                    record, "--map", exact_map, "-o", out], capture_output=True, text=True)
check(p.returncode == 0, "rubsim plot --overlay RECORD --map (finds its rubsim): "
      + p.stderr.strip())
check_png(out, (1000, 700), "rubsim plot fullspectrum")

sys.exit(h.finish())
