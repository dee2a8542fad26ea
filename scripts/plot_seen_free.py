#!/usr/bin/python3
"""Seen free space of a Kinect run: the camera's last depth view with what it could not see and
the run's proxy and HIP routes projected into it.

Usage: /usr/bin/python3 scripts/plot_seen_free.py RUN_DIR [--out FILE.png]

Reads RUN_DIR/seen_free_range.png, seen_free_class.png, seen_free_view.json (written by
`pcavr run` with cloud.source: kinect) and trajectory.csv; writes RUN_DIR/seen_free.png.
Grey: the measured range along each pixel's ray (everything before it was seen free, everything
behind it is forbidden); red: rays without a reading (unseen from the camera on, forbidden);
blue: the arm's own pixels, which impose nothing. The proxy route is coloured by how far in front
of the measured surface it stayed along its own ray (its margin); the HIP route is dashed.
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def load(run):
    rng = mpimg.imread(os.path.join(run, "seen_free_range.png"))
    cls = mpimg.imread(os.path.join(run, "seen_free_class.png"))
    # matplotlib reads 16-bit PNGs as floats in [0, 1]
    range_m = np.round(rng * 65535.0) / 5000.0
    klass = np.round(cls * 65535.0).astype(int) - 1
    view = json.load(open(os.path.join(run, "seen_free_view.json")))
    with open(os.path.join(run, "trajectory.csv")) as f:
        rows = list(csv.DictReader(f))
    return range_m, klass, view, rows


def project(view, p_base):
    T = np.array(view["T_base_cam"])
    R, t = T[:3, :3], T[:3, 3]
    c = (p_base - t) @ R  # camera frame: R^T (p - t)
    u = view["fx_px"] * c[:, 0] / c[:, 2] + view["cx_px"]
    v = view["fy_px"] * c[:, 1] / c[:, 2] + view["cy_px"]
    return u, v, np.linalg.norm(c, axis=1)


def main(argv):
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    run = argv[1]
    out = argv[argv.index("--out") + 1] if "--out" in argv else os.path.join(run, "seen_free.png")
    range_m, klass, view, rows = load(run)
    rgb = np.dstack([np.clip(1.0 - range_m / 3.0, 0, 1)] * 3)
    rgb[klass == 1] = (0.85, 0.1, 0.1)
    rgb[klass == 2] = (0.2, 0.35, 0.9)
    col = lambda k: np.array([[float(r[k + "_x"]), float(r[k + "_y"]), float(r[k + "_z"])] for r in rows[::10]])
    proxy, hip = col("proxy"), col("hip")
    u, v, r = project(view, proxy)
    H, W = range_m.shape
    iu, iv = np.clip(np.round(u).astype(int), 0, W - 1), np.clip(np.round(v).astype(int), 0, H - 1)
    margin = range_m[iv, iu] - r
    margin[(klass[iv, iu] != 0)] = np.nan
    hu, hv, _ = project(view, hip)
    fig, ax = plt.subplots(figsize=(9, 7))
    ax.imshow(rgb)
    ax.plot(hu, hv, "--", color="orange", lw=1, label="HIP")
    sc = ax.scatter(u, v, c=1000 * margin, cmap="viridis", s=4, vmin=0, vmax=50, label="proxy")
    fig.colorbar(sc, ax=ax, fraction=0.035, label="proxy in front of the measured surface along its ray (mm)")
    ax.set_title("Seen free space: grey measured range, red no reading (unseen), blue the arm (imposes nothing)", fontsize=9)
    ax.legend(loc="lower right", fontsize=8)
    ax.set_xlim(0, W)
    ax.set_ylim(H, 0)
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
