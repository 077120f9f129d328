"""Shared pieces of the Python tests that CTest runs (tests/scripts/test_plots.py,
tests/app/test_regime_map.py, tests/app/test_script_commands.py): named checks that are
counted, PNG pixel sizes read from the file header, the module check.

    sys.path.insert(0, <tests/support>); import check_helpers as h
    h.require_modules()                       # exit 1 naming a missing Debian package
    h.check(cond, "what was checked")         # prints ok/FAIL, counts failures
    h.check_png(path, (1000, 700), "orbit")   # exists, non-empty, exactly W x H pixels
    sys.exit(h.finish())                      # 0 when every check passed

A missing python3-h5py, python3-matplotlib or python3-numpy is a FAILURE (install them with
scripts/setup), never a skip.
"""
import os
import struct
import subprocess
import sys

PYTHON = "/usr/bin/python3"
MODULES = (("numpy", "python3-numpy"), ("h5py", "python3-h5py"),
           ("matplotlib", "python3-matplotlib"))

failures = []


def require_modules():
    """Exit with status 1 and a message when a module the scripts need cannot be imported."""
    missing = []
    for module, package in MODULES:
        try:
            __import__(module)
        except ImportError as e:
            missing.append("%s (Debian package %s): %s" % (module, package, e))
    if missing:
        print("FAIL: %s cannot import %s. Install them with scripts/setup."
              % (sys.executable, "; ".join(missing)), file=sys.stderr)
        sys.exit(1)


def check(cond, what):
    """Print `ok` or `FAIL` with the text; a failure is counted for finish()."""
    print("%s: %s" % ("ok  " if cond else "FAIL", what))
    if not cond:
        failures.append(what)
    return cond


def png_size(path):
    """(width, height) from the PNG signature and IHDR chunk, or None for no PNG."""
    with open(path, "rb") as fh:
        head = fh.read(24)
    if len(head) < 24 or head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        return None
    return struct.unpack(">II", head[16:24])


def check_png(path, size, what):
    """The PNG exists, is not empty and is exactly size = (W, H) pixels."""
    if check(os.path.isfile(path) and os.path.getsize(path) > 0,
             "%s: %s exists, non-empty" % (what, path)):
        got = png_size(path)
        check(got == size, "%s: PNG is %s pixels (expected %s)" % (what, got, size))


def run(argv, env=None):
    """(exit code, stdout, stderr) of a program."""
    full_env = None
    if env:
        full_env = dict(os.environ)
        full_env.update(env)
    p = subprocess.run([str(x) for x in argv], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True, env=full_env)
    return p.returncode, p.stdout, p.stderr


def finish():
    """Exit status of the test: 0 when every check passed, 1 otherwise (with the count)."""
    if failures:
        print("%d check(s) FAILED" % len(failures), file=sys.stderr)
        return 1
    print("all checks passed")
    return 0
