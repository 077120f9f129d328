#!/usr/bin/python3
"""Orbit movies of scripts/plot.py --movie (CTest scripts_movie).

    /usr/bin/python3 test_movie.py SCRIPTS_DIR RUB_U.h5 OUT

RUB_U.h5: examples/rig12_500rpm_uncontrolled.yaml to 1.45 s. Checks:
  - a GIF (Pillow) and an MP4 (Debian's ffmpeg) of 1.0..1.2 s with --every 20 have
    ceil(rows / 20) frames and exactly the --size pixels (the GIF read with Pillow, the MP4 counted
    by ffprobe, which decodes every frame);
  - the default --every keeps the movie at most plot.MOVIE_FRAMES frames;
  - bad requests (--movie with another figure, an .avi, an odd MP4 size) exit 1 with one line.
Without ffmpeg (scripts/setup installs it when it can) the MP4 checks print SKIPPED, the GIF ones
still run, and the test exits 77 (CTest: skipped) when they pass.
"""
import math
import os
import shutil
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
import check_helpers as h  # noqa: E402
from check_helpers import check  # noqa: E402

h.require_modules()

import h5py  # noqa: E402
import numpy as np  # noqa: E402
from PIL import Image  # noqa: E402

if len(sys.argv) != 4:
    print(__doc__, file=sys.stderr)
    sys.exit(2)
scripts, rub_u, out = sys.argv[1:]
os.makedirs(out, exist_ok=True)
sys.path.insert(0, scripts)
import plot  # noqa: E402

PLOT = os.path.join(scripts, "plot.py")
with h5py.File(rub_u, "r") as f:
    t = f["observers/rotor_phase/data"][:, 0]
rows = int(np.count_nonzero((t >= 1.0) & (t <= 1.2)))
expected = math.ceil(rows / 20)


def movie(path, *extra):
    return h.run([h.PYTHON, PLOT, rub_u, "--what", "orbit", "--movie", path, "--t-range",
                  "1.0,1.2", "--every", "20", "--size", "320,240"] + list(extra))


gif = os.path.join(out, "orbit.gif")
code, so, se = movie(gif)
if check(code == 0 and os.path.isfile(gif), "GIF written (%s%s)" % (so.strip(), se.strip())):
    with Image.open(gif) as im:
        frames, size = im.n_frames, im.size
    check(frames == expected and size == (320, 240),
          "GIF: %d frames of %s (expected %d of (320, 240): ceil(%d rows / 20))"
          % (frames, size, expected, rows))
check(len(plot.movie_rows(5001)) == 295 and len(plot.movie_rows(300)) == 300 and
      len(plot.movie_rows(301)) == 151 and max(len(plot.movie_rows(n)) for n in range(1, 2000, 37)) <= plot.MOVIE_FRAMES,
      "default --every: at most %d frames, every row when there are fewer" % plot.MOVIE_FRAMES)
for args, what in (((os.path.join(out, "x.mp4"), "--what", "force"), "--movie with --what force"),
                   ((os.path.join(out, "x.avi"),), "an .avi"),
                   ((os.path.join(out, "x.mp4"), "--size", "321,240"), "an odd MP4 width")):
    code, so, se = h.run([h.PYTHON, PLOT, rub_u, "--what", "orbit", "--movie"] + list(args))
    check(code == 1 and "Traceback" not in se and "error" in se, "%s: exit 1 (%s)" % (what, se.strip()))

if shutil.which("ffprobe") is None or shutil.which("ffmpeg") is None:
    print("SKIPPED: the MP4 checks: ffmpeg not installed (Debian package ffmpeg; scripts/setup "
          "installs it when it can)")
    sys.exit(77 if h.finish() == 0 else 1)
mp4 = os.path.join(out, "orbit.mp4")
code, so, se = movie(mp4)
if check(code == 0 and os.path.isfile(mp4), "MP4 written (%s%s)" % (so.strip(), se.strip())):
    code, so, se = h.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
                          "-show_entries", "stream=nb_read_frames,width,height", "-of", "csv=p=0", mp4])
    width, height, frames = (int(v) for v in so.strip().split(","))
    check(code == 0 and frames == expected and (width, height) == (320, 240),
          "MP4 (ffprobe): %d frames of %d x %d (expected %d of 320 x 240)"
          % (frames, width, height, expected))
sys.exit(h.finish())
