"""Measured records for plot.py and compare.py, read by `rubsim measured` (the one reader of the
column map, app/measurement.h; docs/measurement-format.md).

import_record(map, file) runs `rubsim measured MAP --file FILE -o TMP.h5` (with --rubstate and
its options when asked) and returns the export's path; Record reads the export (measured/data,
SI units) and the simulation-side signals come from signals_of_run. The rubsim executable:
$RUBSIM_EXE (set by `rubsim plot` / `rubsim compare`), else --rubsim, else `rubsim` on the PATH,
else the build trees next to this script (build/app/rubsim, build-*/app/rubsim).
"""
import glob
import os
import shutil
import subprocess
import tempfile

import h5py
import numpy as np

import signals

HERE = os.path.dirname(os.path.abspath(__file__))


class MeasuredError(Exception):
    """A user-facing error (the reader's message, naming file, column and row)."""


def find_rubsim(given=None):
    for cand in (given, os.environ.get("RUBSIM_EXE"), shutil.which("rubsim")):
        if cand and os.access(cand, os.X_OK):
            return cand
    for cand in sorted(glob.glob(os.path.join(HERE, "..", "build*", "app", "rubsim"))):
        if os.access(cand, os.X_OK):
            return os.path.abspath(cand)
    raise MeasuredError("measured records are read by `rubsim measured`: rubsim not found "
                        "(set RUBSIM_EXE, give --rubsim, or build it: scripts/build)")


def is_export(path):
    """Whether path is a `rubsim measured` export (an HDF5 file with measured/data)."""
    try:
        with h5py.File(path, "r") as f:
            return "measured/data" in f
    except Exception:  # noqa: BLE001 - not HDF5, or not readable: not an export
        return False


def import_record(map_path, file=None, rubstate=None, rubsim=None, work=None, shift=0.0):
    """The export of `rubsim measured` for (map, file), its times shifted by `shift` [s];
    rubstate: None or a dict of clearance [m], contact_force [N], contact_radius [m]."""
    exe = find_rubsim(rubsim)
    work = work or tempfile.mkdtemp(prefix="rubsim_measured_")
    out = os.path.join(work, "measured_%d.h5" % len(os.listdir(work)))
    cmd = [exe, "measured", map_path, "-o", out, "--quiet"]
    if file:
        cmd += ["--file", file]
    if shift:
        cmd += ["--time-shift", repr(float(shift))]
    if rubstate:
        cmd += ["--rubstate", "--clearance", repr(rubstate["clearance"])]
        if rubstate.get("contact_force") is not None:
            cmd += ["--contact-force", repr(rubstate["contact_force"])]
        if rubstate.get("contact_radius") is not None:
            cmd += ["--contact-radius", repr(rubstate["contact_radius"])]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        msg = p.stderr.strip().splitlines()
        msg = msg[-1] if msg else "exit status %d" % p.returncode
        raise MeasuredError(msg.replace("rubsim: error: ", "", 1))
    return out


class Record:
    """measured/data of an export: t [s] and the quantities in SI units."""

    def __init__(self, path):
        with h5py.File(path, "r") as f:
            d = f["measured/data"]
            labels = [x.decode() if isinstance(x, bytes) else str(x) for x in d.attrs["Column Label"]]
            data = d[:]
            self.source = f.attrs.get("measured file", path)
            if isinstance(self.source, bytes):
                self.source = self.source.decode()
        self.path = path
        self.t = data[:, 0]
        self.q = {}
        for i, lab in enumerate(labels[1:], start=1):
            self.q[lab.split(" [")[0]] = data[:, i]

    def get(self, name):
        if name == "force" and "force" not in self.q and "force_x" in self.q and "force_y" in self.q:
            return np.hypot(self.q["force_x"], self.q["force_y"])
        return self.q.get(name)

    def spin_angle(self):
        """gamma [rad]: the angle, else the trapezoidal integral of the speed (RS2); or None."""
        if "angle" in self.q:
            return self.q["angle"]
        if "speed" in self.q:
            w = self.q["speed"]
            return np.concatenate([[0.0], np.cumsum(0.5 * (w[1:] + w[:-1]) * np.diff(self.t))])
        return None


def alignment(ref, rec, spec):
    """(shift [s] to add to the record's times, how it was found) for --align SPEC against the
    reference signals `ref` (plot.Signals of the simulation): SHIFT, xcorr:SIGNAL[:MAX_SHIFT]
    (SA3) or event:SIGNAL:THRESHOLD (SA4)."""
    parts = spec.split(":")
    try:
        if len(parts) == 1:
            return float(parts[0]), "given (--align %s)" % spec
        kind, name = parts[0], parts[1]
        if kind not in ("xcorr", "event") or name not in ("x", "y", "force"):
            raise ValueError
        a = {"x": ref.x, "y": ref.y, "force": ref.force}[name]
        b = rec.get(name)
        if a is None or b is None:
            raise MeasuredError("--align %s: %s has no signal '%s'"
                                % (spec, "the simulation" if a is None else rec.source, name))
        if kind == "xcorr":
            max_shift = float(parts[2]) if len(parts) > 2 else None
            s, dt = signals.shift_by_xcorr(ref.t, a, rec.t, b, max_shift)
            return s, "cross-correlation of %s (grid step %.3g s)" % (name, dt)
        if len(parts) != 3:
            raise ValueError
        thr = float(parts[2])
        return signals.shift_by_event(ref.t, a, rec.t, b, thr), \
            "first %s above %g (first impact)" % (name, thr)
    except ValueError:
        raise MeasuredError("--align takes SHIFT [s], xcorr:SIGNAL[:MAX_SHIFT] or "
                            "event:SIGNAL:THRESHOLD with SIGNAL x, y or force; got '%s'" % spec)
