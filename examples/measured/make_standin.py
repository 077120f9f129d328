#!/usr/bin/python3
"""Makes the STAND-IN "measured" record of examples/measured (no rig records ship with rubsim).

    /usr/bin/python3 examples/measured/make_standin.py --rubsim build/app/rubsim -o OUT_DIR

runs examples/measured/standin_model.yaml (the 12 mm rig at 500 rpm with other parameters than
examples/rig12_500rpm_uncontrolled.yaml, see its header) and turns its output into what a rig's
data acquisition would write, OUT_DIR/standin_record.csv, described by
examples/measured/standin_map.yaml:
  - another sample rate: 3 kHz (the model writes 4 kHz; linear interpolation);
  - its own clock: the record's time [ms] is the model's time + 250 ms + a trigger delay of
    13.7 ms that the map does not know (time_offset: -0.25 s; rubsim compare --align finds it);
  - other units: displacements in um, the contact force in kN, the speed in rpm;
  - sensor noise (seeded, reproducible): 2 um on x and y, 10 N on the force, 0.3 rpm on the
    speed; quantisation: 0.5 um, 5 N, 0.1 rpm; a probe zero offset of +12 um on x (the map's
    `offset: -12` removes it);
  - a European export: ';' between fields, ',' as the decimal mark, comment lines; two dropped
    samples (empty fields; the map's `nan: skip`).
The probes measure the rotor centre relative to the ring (auxiliary-bearing) centre
(observers/rotor_phase x, y), the load washer the normal contact force, the keyphasor the speed.
make_record() is also used by tests/scripts/test_measured.py on a simulated run.
"""
import argparse
import os
import subprocess
import sys

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
TRIGGER_DELAY = 0.0137    # [s] the record's clock runs ahead of the model's by 0.25 s + this
CLOCK_OFFSET = 0.25       # [s] the part of the clock offset that the map states (time_offset)
RATE = 3000.0             # [Hz]
X_ZERO = 12.0             # [um] probe zero offset on x


def rotor_phase(path):
    """(t [s], x [m], y [m], la_N [N], Omega [rad/s]) of a run's observers/rotor_phase."""
    with h5py.File(path, "r") as f:
        d = f["observers/rotor_phase/data"]
        labels = [x.decode() if isinstance(x, bytes) else str(x) for x in d.attrs["Column Label"]]
        v = d[:]
    col = {lab.split(" ")[0]: i for i, lab in enumerate(labels)}
    t = v[:, 0]
    gamma = v[:, col["gamma"]]
    return t, v[:, col["x"]], v[:, col["y"]], v[:, col["la_N"]], np.gradient(gamma, t)


def make_record(t, x, y, la, omega, seed=19, rate=RATE, delay=TRIGGER_DELAY, dropouts=True):
    """The record's rows: (time [ms], x [um], y [um], force [kN], speed [rpm]) as arrays, noisy,
    quantised, on the record's clock (model time + CLOCK_OFFSET + delay)."""
    rng = np.random.default_rng(seed)
    tm = np.arange(t[0], t[-1], 1.0 / rate)
    def q(v, step):
        return np.round(v / step) * step
    xm = q(1e6 * np.interp(tm, t, x) + X_ZERO + rng.normal(0, 2.0, len(tm)), 0.5)
    ym = q(1e6 * np.interp(tm, t, y) + rng.normal(0, 2.0, len(tm)), 0.5)
    fm = q(np.interp(tm, t, la) + rng.normal(0, 10.0, len(tm)), 5.0) / 1e3
    nm = q(np.interp(tm, t, omega) * 30 / np.pi + rng.normal(0, 0.3, len(tm)), 0.1)
    rows = [1e3 * (tm + CLOCK_OFFSET + delay), xm, ym, fm, nm]
    if dropouts:
        for k, c in ((len(tm) // 3, 1), (2 * len(tm) // 3, 3)):
            rows[c] = rows[c].copy()
            rows[c][k] = np.nan
    return rows


def write_csv(path, rows, note):
    def fmt(v, digits):
        return "" if np.isnan(v) else ("%.*f" % (digits, v)).replace(".", ",")
    with open(path, "w") as fh:
        fh.write("# STAND-IN RECORD - NOT A MEASUREMENT. %s\n" % note)
        fh.write("# made by examples/measured/make_standin.py (noise, quantisation, clock offset, "
                 "3 kHz, um / kN / rpm)\n")
        fh.write("time [ms];probe x [um];probe y [um];load washer [kN];speed [rpm]\n")
        for k in range(len(rows[0])):
            fh.write(";".join([fmt(rows[0][k], 4), fmt(rows[1][k], 1), fmt(rows[2][k], 1),
                               fmt(rows[3][k], 3), fmt(rows[4][k], 1)]) + "\n")


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--rubsim", required=True, help="the rubsim executable")
    p.add_argument("-o", "--output", required=True, help="folder for the record and the model run")
    a = p.parse_args(argv)
    os.makedirs(a.output, exist_ok=True)
    model = os.path.join(a.output, "standin_model.h5")
    r = subprocess.run([a.rubsim, "run", os.path.join(HERE, "standin_model.yaml"), "-o", model,
                        "--quiet"])
    if r.returncode != 0:
        print("make_standin.py: error: the stand-in model run failed", file=sys.stderr)
        return 1
    rows = make_record(*rotor_phase(model))
    out = os.path.join(a.output, "standin_record.csv")
    write_csv(out, rows, "Generated from examples/measured/standin_model.yaml, a differently "
                         "parameterised model of the 12 mm rig.")
    print("make_standin.py: wrote %s (%d rows, STAND-IN)" % (out, len(rows[0])))
    return 0


if __name__ == "__main__":
    sys.exit(main())
