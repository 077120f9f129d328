"""Result files a user can trust (docs/hdf5-layout.md): `rubsim run` on the 12 mm rig scenarios.

  layout       every group and column label of a written file matches the table "Groups and
               columns" of docs/hdf5-layout.md; numeric attributes are numbers
  reproducible two runs of a scenario give byte-identical files (cmp)
  swmr         a reader opened during the run (SWMR) sees observers/rub_state grow
  sigint       SIGINT mid-run: exit 130, the message, a file that h5py opens without h5clear,
               rows monotone, the rub state's revolutions so far; SIGTERM: exit 143
  sigkill      SIGKILL: the file opens in SWMR mode, the streamed observers have rows up to the
               last flush
  twice        a second signal ends the run at once (killed by that signal)
  sweep        SIGINT during `rubsim sweep`: exit 130, only finished cases recorded, no partial
               file, no summary (a rerun resumes at the interrupted case)

Usage: test_result_files.py RUBSIM EXAMPLES_DIR LAYOUT_MD OUT_DIR [TEST...]
"""
import os
import re
import signal
import subprocess
import sys
import time

import h5py
import numpy as np

RUBSIM, EXAMPLES, LAYOUT, OUT = sys.argv[1:5]
ONLY = sys.argv[5:]
UNCONTROLLED = os.path.join(EXAMPLES, "rig12_500rpm_uncontrolled.yaml")  # dt 1.25e-5: slow
CONTROLLED = os.path.join(EXAMPLES, "rig12_500rpm_controlled.yaml")
FULL_ROTOR = os.path.join(EXAMPLES, "rig12.yaml")  # a rotor section: the full FE rotor
REVOLUTION = 60.0 / 500.0  # [s] at 500 rpm
failures = []


def check(ok, what):
    print(("ok:   " if ok else "FAIL: ") + what)
    if not ok:
        failures.append(what)


def text(x):
    return x.decode() if isinstance(x, bytes) else str(x)


def run(args, **kw):
    return subprocess.run([RUBSIM] + args, capture_output=True, text=True, **kw)


def layout_table():
    """(group regex, [label regexes]) from the table "Groups and columns" of the layout page."""
    md = open(LAYOUT, encoding="utf-8").read()
    part = md.split("## Groups and columns", 1)[1].split("\n## ", 1)[0]
    rows = []
    for line in part.splitlines():
        if not line.startswith("| `"):
            continue
        cells = re.split(r"(?<!\\)\|", line)[1:-1]
        group = cells[0].strip().strip("`")
        labels = [x.replace("\\|", "|") for x in re.findall(r"`((?:[^`])+)`", cells[1])]

        def rx(pattern, whole=True):
            parts = re.split(r"(<[^>]+>)", pattern)
            body = "".join(".+?" if p.startswith("<") else re.escape(p) for p in parts)
            return re.compile(body + "$" if whole else body)

        rows.append((group, rx(group), [rx(x) for x in labels], labels))
    return rows


def check_layout(path):
    rows = layout_table()
    check(len(rows) >= 20, "%s: the layout page lists %d groups" % (LAYOUT, len(rows)))
    seen = []
    with h5py.File(path, "r") as f:

        def visit(name, obj):
            if isinstance(obj, h5py.Dataset) and name.endswith("/data"):
                seen.append((name[:-5], [text(x) for x in obj.attrs["Column Label"]]))

        f.visititems(visit)
        for group, labels in seen:
            ok_unit = all(re.search(r"\[[^\]]+\]$", x) for x in labels[1:])
            check(labels[0] == "time" and ok_unit,
                  "%s: /%s: time first, every other label with a [unit]" % (path, group))
            # The documented row whose patterns explain every label (a group pattern may fit
            # several element kinds: links/<contact>, links/<actuator>, ...).
            fits = [r for r in rows if r[1].match(group)
                    and all(any(p.match(x) for p in r[2]) for x in labels[1:])]
            check(bool(fits), "%s: /%s with %s is documented in %s" %
                  (path, group, labels[1:4] + ["..."], os.path.basename(LAYOUT)))
        for name, attrs in [("links/rub", ("mu [-]", "e [-]")),
                            ("observers/rub_state", ("clearance [m]",)),
                            ("", ("dt [s]", "t_end [s]"))]:
            if name and name not in f:
                continue
            for a in attrs:
                v = f[name].attrs[a] if name else f.attrs[a]
                check(isinstance(v, (float, np.floating)), "%s: /%s@%s is a number (%r)"
                      % (path, name, a, v))
    return [g for g, _ in seen]


def test_layout():
    reduced = os.path.join(OUT, "layout_controlled.h5")
    r = run(["run", CONTROLLED, "-o", reduced, "--t-end", "0.05", "--quiet"])
    check(r.returncode == 0, "controlled run: exit 0 (%s)" % r.stderr.strip())
    groups = check_layout(reduced)
    for g in ("objects/rotor", "observers/rub_state", "observers/rotor_phase",
              "observers/sensors", "observers/signals", "solver"):
        check(g in groups, "%s: has /%s" % (reduced, g))
    with h5py.File(reduced, "r") as f:
        labels = [text(x) for x in f["objects/rotor/data"].attrs["Column Label"]]
        check("node15 u_x [m]" in labels and any(x.startswith("mode bending") for x in labels),
              "reduced rotor: node and mode columns (%s ...)" % labels[1:4])
        nodes = [text(x) for x in f["observers/rotor/nodes/data"].attrs["Column Label"]]
        check(any(re.match(r"node\d+ u_x \[m\]$", x) for x in nodes),
              "reduced rotor: its interior disk nodes' displacements (%s)" % nodes[1:])
        sensors = [text(x) for x in f["observers/sensors/data"].attrs["Column Label"]]
        check(all(x.endswith("]") for x in sensors[1:]), "sensors carry units: %s" % sensors[1:4])
    full = os.path.join(OUT, "layout_full.h5")
    r = run(["run", FULL_ROTOR, "-o", full, "--t-end", "0.01", "--quiet"])
    check(r.returncode == 0, "full rotor run: exit 0 (%s)" % r.stderr.strip())
    check_layout(full)
    with h5py.File(full, "r") as f:
        labels = [text(x) for x in f["objects/rotor/data"].attrs["Column Label"]]
        check(labels[1:6] == ["node0 u_x [m]", "node0 u_y [m]", "node0 beta_x [rad]",
                              "node0 beta_y [rad]", "node0 theta_z [rad]"] and
              "node6 v_x [m/s]" in labels and "node6 omega_z [rad/s]" in labels,
              "full rotor: per-node columns with units (%s)" % labels[1:6])


def test_reproducible():
    a, b = os.path.join(OUT, "repro_a.h5"), os.path.join(OUT, "repro_b.h5")
    for p in (a, b):
        r = run(["run", CONTROLLED, "-o", p, "--t-end", "0.3", "--quiet"])
        check(r.returncode == 0, "run to %s: exit 0 (%s)" % (p, r.stderr.strip()))
        time.sleep(1.1)  # a timestamp in the file would differ by at least a second
    c = subprocess.run(["cmp", a, b], capture_output=True, text=True)
    check(c.returncode == 0, "cmp %s %s: identical (%s)" % (a, b, c.stdout.strip()))


def start(path, scenario=UNCONTROLLED):
    if os.path.exists(path):
        os.remove(path)
    return subprocess.Popen([RUBSIM, "run", scenario, "-o", path],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def rub_rows(path):
    """Rows of observers/rub_state read with SWMR while the writer runs (None: not yet)."""
    try:
        with h5py.File(path, "r", swmr=True) as f:
            if "observers/rub_state/data" not in f:
                return None
            return f["observers/rub_state/data"].shape[0]
    except (OSError, KeyError):
        return None


def wait_rows(proc, path, rows, timeout=240.0):
    """Polls the live file until observers/rub_state has `rows` rows; the counts seen."""
    seen = []
    t0 = time.time()
    while time.time() - t0 < timeout and proc.poll() is None:
        n = rub_rows(path)
        if n is not None and (not seen or n != seen[-1]):
            seen.append(n)
        if n is not None and n >= rows and len(seen) >= 2:  # grown while we watched
            break
        time.sleep(0.2)
    return seen


def check_closed_file(path, swmr):
    """Rows monotone, observers up to the last row; returns (t_last, revolutions)."""
    with h5py.File(path, "r", swmr=swmr) as f:
        t = f["objects/rotor/data"][:, 0]
        check(len(t) > 10 and np.all(np.diff(t) > 0), "%s: objects/rotor time rows increase "
              "(%d rows)" % (path, len(t)))
        ph = f["observers/rotor_phase/data"][:, 0]
        check(len(ph) > 0 and np.all(np.diff(ph) > 0) and ph[-1] <= t[-1] + 1e-12,
              "%s: observers/rotor_phase rows increase up to the rows of the run (%d rows, "
              "to %.4f s)" % (path, len(ph), ph[-1] if len(ph) else -1))
        rs = f["observers/rub_state/data"][:]
        n_full = int(np.floor(ph[-1] / REVOLUTION + 1e-9)) if len(ph) else 0
        check(len(rs) >= max(1, n_full - 1) and (len(rs) == 0 or rs[-1, 1] <= ph[-1] + 1e-12),
              "%s: observers/rub_state has the revolutions so far (%d rows, %d complete "
              "revolutions to %.4f s)" % (path, len(rs), n_full, ph[-1]))
        return t[-1], len(rs)


def test_sigint(sig=signal.SIGINT, code=130):
    path = os.path.join(OUT, "interrupt_%d.h5" % sig)
    p = start(path)
    seen = wait_rows(p, path, 2)
    check(len(seen) >= 2 and seen[-1] >= 2 and seen == sorted(seen),
          "live SWMR reader: observers/rub_state grows during the run (%s)" % seen)
    p.send_signal(sig)
    out, err = p.communicate(timeout=120)
    check(p.returncode == code, "signal %d: exit %d (got %s)" % (sig, code, p.returncode))
    m = re.search(r"interrupted at t = ([0-9.e+-]+) s \((\d+) steps\); file complete up to "
                  r"t = ([0-9.e+-]+) s", err)
    check(m is not None, "the message 'interrupted at t = ... s (k steps); file complete up to "
          "t = ...' (stderr: %s)" % err.strip()[-300:])
    if p.returncode != code:
        return
    t_last, _ = check_closed_file(path, swmr=False)  # plain h5py: no h5clear needed
    if m:
        check(abs(float(m.group(3)) - t_last) < 1e-9 and float(m.group(1)) >= t_last - 1e-9,
              "the message's times match the file (%s s, %s s; last row %.6f s)"
              % (m.group(1), m.group(3), t_last))
    check("rub state:" in out, "the summary so far is printed with the rub state")


def test_sigterm():
    test_sigint(signal.SIGTERM, 143)


def test_sigkill():
    path = os.path.join(OUT, "killed.h5")
    p = start(path)
    seen = wait_rows(p, path, 2)
    check(bool(seen) and seen[-1] >= 2, "rows before the kill: %s" % seen)
    p.kill()
    p.communicate(timeout=60)
    check(p.returncode == -signal.SIGKILL, "killed by SIGKILL (%s)" % p.returncode)
    check_closed_file(path, swmr=True)
    png = os.path.join(OUT, "killed_orbit.png")
    r = run(["plot", path, "--what", "orbit,rubstate", "-o", png])
    check(r.returncode == 0 and os.path.getsize(png) > 10000,
          "rubsim plot --what orbit,rubstate on the killed file (%s)" % r.stderr.strip()[-200:])


def test_twice():
    path = os.path.join(OUT, "twice.h5")
    p = start(path)
    wait_rows(p, path, 1)
    # A second signal before the run could end: SIGTERM right after SIGINT (two SIGINTs sent at
    # once may merge into one pending signal). The process dies by the second, no clean exit.
    p.send_signal(signal.SIGINT)
    p.send_signal(signal.SIGTERM)
    _, err = p.communicate(timeout=60)
    check(p.returncode in (-signal.SIGINT, -signal.SIGTERM) and "interrupted at" not in err,
          "a second signal ends the run at once (killed by a signal: %s)" % p.returncode)


def test_sweep():
    """SIGINT during `rubsim sweep`: exit 130, the finished cases recorded, the running one not
    (no record, no partial file), no summary; the records are what a resumed sweep reads."""
    folder = os.path.join(OUT, "sweep_out")
    subprocess.run(["rm", "-rf", folder])
    sweep = os.path.join(OUT, "interrupt.sweep.yaml")
    with open(sweep, "w") as f:
        f.write("base: %s\nparameters:\n  - name: t_end\n    unit: s\n"
                "    values: [0.3, 1.6, 1.6, 1.6]\n    path: options.t_end\n" % os.path.abspath(UNCONTROLLED))
    p = subprocess.Popen([RUBSIM, "sweep", sweep, "-o", folder, "-j", "1"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    first = os.path.join(folder, "cases", "case_0000.done")
    t0 = time.time()
    while not os.path.exists(first) and p.poll() is None and time.time() - t0 < 240:
        time.sleep(0.05)
    time.sleep(0.05)  # case 1 is running (it takes seconds)
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=120)
    check(p.returncode == 130, "sweep: SIGINT exits 130 (%s; %s)" % (p.returncode, err.strip()[-200:]))
    check("interrupted" in err and "resume" in err, "sweep: says it was interrupted and how to "
          "resume")
    cases = sorted(os.listdir(os.path.join(folder, "cases")))
    done = [c for c in cases if c.endswith(".done")]
    check(done == ["case_0000.done"], "sweep: only the finished case is recorded (%s)" % cases)
    check(not any(c.endswith(".part") for c in cases), "sweep: no partial case file left")
    check(not os.path.exists(os.path.join(folder, "summary.h5")), "sweep: no summary written")
    r = subprocess.run([RUBSIM, "sweep", sweep, "-o", folder, "-j", "1", "--quiet"],
                       capture_output=True, text=True)
    check(r.returncode == 0 and os.path.exists(os.path.join(folder, "summary.h5")),
          "sweep: the rerun resumes and completes (exit %d; %s)" % (r.returncode,
                                                                    r.stderr.strip()[-200:]))
    with h5py.File(os.path.join(folder, "summary.h5"), "r") as f:
        status = [text(x) for x in f["summary/status"][:]]
        check(status == ["ok"] * 4, "sweep: every case ok after the resume (%s)" % status)


TESTS = {"layout": test_layout, "reproducible": test_reproducible, "sigint": test_sigint,
         "sigterm": test_sigterm, "sigkill": test_sigkill, "twice": test_twice, "sweep": test_sweep}

os.makedirs(OUT, exist_ok=True)
for name in ONLY or TESTS:
    print("== %s" % name)
    TESTS[name]()
print("%d failure(s)" % len(failures))
sys.exit(1 if failures else 0)
