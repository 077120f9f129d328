#!/usr/bin/python3
"""Campbell diagram and standing mode shapes from a `rubsim modal` HDF5 file, as PNG.

    /usr/bin/python3 scripts/plot_campbell.py rig12_modal.h5 [-o PREFIX] [--shapes N]

writes PREFIX_campbell.png (damped frequency [Hz] of each tracked mode over the spin speed [rpm],
the 1x line, F/B/T labels, the synchronous critical speeds) and PREFIX_shapes.png (the first N
standing mode shapes over z). PREFIX defaults to the HDF5 path without its extension. Layout:
app/modal_command.h. Needs Debian's python3-matplotlib and python3-h5py.
"""
import argparse
import os

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def labels_of(dataset):
    return [x.decode() if isinstance(x, bytes) else str(x) for x in dataset.attrs["Column Label"]]


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("h5", help="HDF5 file of rubsim modal")
    p.add_argument("-o", "--prefix", help="output prefix (default: the HDF5 path without .h5)")
    p.add_argument("--shapes", type=int, default=4, help="mode shapes to draw (default 4)")
    a = p.parse_args()
    prefix = a.prefix or os.path.splitext(a.h5)[0]
    with h5py.File(a.h5, "r") as f:
        camp = f["modal/campbell/data"][()]
        tracks = [x.decode() if isinstance(x, bytes) else str(x)
                  for x in f["modal/campbell"].attrs["Track Label"]]
        crit = f["modal/critical/data"][()]
        shapes = f["modal/shapes/data"][()]
        shape_labels = labels_of(f["modal/shapes/data"])

    rpm = camp[:, 1]
    fig, ax = plt.subplots(figsize=(8, 6))
    for j, label in enumerate(tracks):
        freq = camp[:, 2 + 3 * j]
        style = ":" if label.endswith("T") else ("-" if label.endswith("F") else "--")
        line, = ax.plot(rpm, freq, style, label=label)
        ok = np.isfinite(freq)
        if ok.any():
            k = np.flatnonzero(ok)[-1]
            ax.annotate(label[-1], (rpm[k], freq[k]), textcoords="offset points", xytext=(4, 0),
                        color=line.get_color(), fontsize=9)
    ax.plot(rpm, rpm / 60.0, "k-", lw=0.8, label="1x")
    for row in crit:
        ax.plot(row[1], row[1] / 60.0, "ko", ms=4)
        ax.annotate("%.0f rpm" % row[1], (row[1], row[1] / 60.0), textcoords="offset points",
                    xytext=(5, -10), fontsize=8)
    top = np.nanmax(camp[:, 2::3]) if camp.shape[1] > 2 else 1.0
    ax.set_ylim(0.0, 1.1 * top)
    ax.set_xlim(rpm[0], rpm[-1])
    ax.set_xlabel("spin speed [rpm]")
    ax.set_ylabel("damped natural frequency [Hz]")
    ax.set_title("Campbell diagram (F forward, B backward, T torsion)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, ncol=2)
    fig.tight_layout()
    fig.savefig(prefix + "_campbell.png", dpi=120)

    fig, ax = plt.subplots(figsize=(8, 5))
    z = shapes[:, 0]
    # Elastic modes first (skip the rigid torsion mode at 0 Hz), in the order of the table.
    n = 0
    for c in range(1, shapes.shape[1]):
        if n >= a.shapes:
            break
        label = shape_labels[c].replace(" [-]", "")
        if " 0 Hz" in label:
            continue
        ax.plot(z, shapes[:, c], "-o", ms=3, label=label)
        n += 1
    ax.axhline(0.0, color="k", lw=0.6)
    ax.set_xlabel("z [m]")
    ax.set_ylabel("normalised displacement [-]")
    ax.set_title("standing mode shapes")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(prefix + "_shapes.png", dpi=120)
    print(prefix + "_campbell.png", prefix + "_shapes.png")


if __name__ == "__main__":
    main()
