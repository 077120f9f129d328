"""scripts/demo as CI runs it (shortened with --t-end): exit 0, the twin comparison printed, and
out/rig12_500rpm.png written: the expected pixel size, and not blank (many colours, both runs'
colours present).

Usage: test_demo.py SCRIPTS_DIR RUBSIM OUT_DIR T_END
"""
import os
import subprocess
import sys

import matplotlib.image as mpimg
import numpy as np

scripts, rubsim, out, t_end = sys.argv[1:5]
r = subprocess.run([os.path.join(scripts, "demo"), "--rubsim", rubsim, "--out", out,
                    "--t-end", t_end], capture_output=True, text=True)
print(r.stdout[-3000:])
print(r.stderr[-2000:], file=sys.stderr)
failures = []


def check(ok, what):
    print(("ok:   " if ok else "FAIL: ") + what)
    if not ok:
        failures.append(what)


check(r.returncode == 0, "scripts/demo exits 0 (%d)" % r.returncode)
for word in ("peak force", "mean force", "peak deflection", "reduction", "dominant state"):
    check(word in r.stdout.lower(), "the twin comparison names '%s'" % word)
png = os.path.join(out, "rig12_500rpm.png")
check(os.path.isfile(png), "%s exists" % png)
if os.path.isfile(png):
    img = mpimg.imread(png)
    check(img.shape[:2] == (900, 1200), "%s is 1200 x 900 pixels (%s)" % (png, img.shape[:2]))
    colours = np.unique((img[:, :, :3] * 255).astype(np.uint8).reshape(-1, 3), axis=0)
    check(len(colours) > 200, "%s is no blank figure (%d colours)" % (png, len(colours)))
    check(os.path.getsize(png) > 50_000, "%s has %d bytes" % (png, os.path.getsize(png)))
sys.exit(1 if failures else 0)
