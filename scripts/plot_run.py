#!/usr/bin/python3
"""Plots of a `pcavr run` output folder, after paper 000's Fig. 13 and Fig. 15.

usage: plot_run.py RUN_DIR [RUN_DIR_2 ...] [--out FILE.png]

With one folder: writes RUN_DIR/routes.png (HIP, proxy and slave tool routes seen from above and
from the side, with the device force as arrows; Z-axis traces of HIP, proxy and regional force,
as Fig. 13) and RUN_DIR/forces.png (distance to the goal, attractive and repulsive force
components over time, as Fig. 15 b, c). With several folders (e.g. the same task in
Environments I and II): one figure comparing their routes, written to --out.
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def load(run_dir):
    with open(os.path.join(run_dir, "trajectory.csv")) as f:
        rows = list(csv.reader(f))
    header, data = rows[0], np.array(rows[1:], dtype=float)
    cols = {name: data[:, i] for i, name in enumerate(header)}
    with open(os.path.join(run_dir, "metrics.json")) as f:
        metrics = json.load(f)
    return cols, metrics


def vec(c, name):
    return np.stack([c[name + "_x"], c[name + "_y"], c[name + "_z"]], axis=1)


def title_of(m):
    env = "Environment %s" % m["environment"]
    if m["environment"] == "II":
        env += " (%s)" % m["method"]
    t = m.get("time_to_target_s")
    reached = "reached in %.2f s" % t if t is not None else "not reached"
    return "%s, %s, %s: %s, %d collisions" % (m["scenario"], env, m["target"], reached, m["collisions"])


def routes(run_dir):
    c, m = load(run_dir)
    hip, proxy, ree, f = vec(c, "hip"), vec(c, "proxy"), vec(c, "ree"), vec(c, "f_total")
    goal = np.array(m["goal_m"])
    fig, ax = plt.subplots(1, 3, figsize=(16, 5))
    step = max(1, len(hip) // 60)
    for a, (i, j, label) in zip(ax[:2], [(0, 1, "top view (x, y)"), (0, 2, "side view (x, z)")]):
        a.plot(hip[:, i], hip[:, j], "--", color="tab:orange", label="HIP")
        a.plot(proxy[:, i], proxy[:, j], ":", color="tab:blue", lw=2, label="proxy (REE shown)")
        a.plot(ree[:, i], ree[:, j], "-", color="tab:green", lw=1, label="slave tool centre")
        a.quiver(proxy[::step, i], proxy[::step, j], f[::step, i], f[::step, j], color="tab:red", width=0.003,
                 scale=20, label="device force")
        a.plot(goal[i], goal[j], "k*", ms=12, label="goal")
        a.set_xlabel("xyz"[i] + " (m)")
        a.set_ylabel("xyz"[j] + " (m)")
        a.set_title(label)
        a.axis("equal")
    ax[0].legend(fontsize=8)
    t = c["t"]
    ax[2].plot(t, hip[:, 2], "--", color="tab:orange", label="HIP z")
    ax[2].plot(t, proxy[:, 2], ":", color="tab:blue", lw=2, label="proxy z")
    ax[2].set_xlabel("t (s)")
    ax[2].set_ylabel("z (m)")
    ax2 = ax[2].twinx()
    ax2.plot(t, c["f_regional_z"], color="tab:red", lw=1, label="regional force z")
    ax2.set_ylabel("force (N)")
    ax[2].legend(loc="upper left", fontsize=8)
    ax2.legend(loc="upper right", fontsize=8)
    ax[2].set_title("Z axis (Fig. 13 b)")
    fig.suptitle(title_of(m))
    fig.tight_layout()
    fig.savefig(os.path.join(run_dir, "routes.png"), dpi=90)
    plt.close(fig)


def forces(run_dir):
    c, m = load(run_dir)
    t = c["t"]
    goal = np.array(m["goal_m"])
    fig, ax = plt.subplots(3, 1, figsize=(10, 8), sharex=True)
    ax[0].plot(t, np.linalg.norm(vec(c, "ree") - goal, axis=1), label="slave tool centre")
    ax[0].plot(t, np.linalg.norm(vec(c, "proxy") - goal, axis=1), ":", label="proxy")
    ax[0].set_ylabel("distance to goal (m)")
    ax[0].legend(fontsize=8)
    for a, name in zip(ax[1:], ["f_attractive", "f_repulsive"]):
        for k, col in zip("xyz", ["tab:red", "tab:green", "tab:blue"]):
            a.plot(t, c[name + "_" + k], color=col, lw=1, label=k)
        a.set_ylabel(name[2:] + " force (N)")
        a.legend(fontsize=8, loc="upper right")
    ax[2].set_xlabel("t (s)")
    fig.suptitle(title_of(m))
    fig.tight_layout()
    fig.savefig(os.path.join(run_dir, "forces.png"), dpi=90)
    plt.close(fig)


def compare(run_dirs, out):
    fig, ax = plt.subplots(1, 2, figsize=(13, 5.5))
    for d in run_dirs:
        c, m = load(d)
        ree = vec(c, "ree")
        label = "Env %s %s" % (m["environment"], "(%s)" % m["method"] if m["environment"] == "II" else "")
        ax[0].plot(ree[:, 0], ree[:, 1], label=label)
        ax[1].plot(ree[:, 0], ree[:, 2], label=label)
        goal = np.array(m["goal_m"])
    for a, (i, j) in zip(ax, [(0, 1), (0, 2)]):
        a.plot(goal[i], goal[j], "k*", ms=12)
        a.set_xlabel("xyz"[i] + " (m)")
        a.set_ylabel("xyz"[j] + " (m)")
        a.axis("equal")
        a.legend(fontsize=8)
    fig.suptitle("slave tool routes (Fig. 15 a, d, g)")
    fig.tight_layout()
    fig.savefig(out, dpi=90)
    plt.close(fig)


def main(argv):
    out = None
    if "--out" in argv:
        i = argv.index("--out")
        out = argv[i + 1]
        argv = argv[:i] + argv[i + 2:]
    if not argv:
        print(__doc__, file=sys.stderr)
        return 2
    if len(argv) == 1:
        routes(argv[0])
        forces(argv[0])
    else:
        compare(argv, out or "compare.png")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
