#!/usr/bin/python3
"""Plots of a finished `pcavr study` like paper 000's Fig. 16 (collisions) and Fig. 17 (time per
target): one group of bars per target, one bar per environment, error bars = sample sd; Fig. 17
also marks the papers' published means (human subjects) for comparison.

usage: /usr/bin/python3 scripts/plot_study.py DIR   (reads DIR/summary.csv, DIR/comparison.csv)
Writes DIR/fig16_collisions.png and DIR/fig17_time.png.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def num(s):
    return float(s) if s not in ("", None) else float("nan")


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def bars(ax, groups, envs, value, err, ylabel, title):
    width = 0.8 / max(1, len(envs))
    colours = ["#bbbbbb", "#3377bb", "#ee8833", "#44aa66", "#aa4499"]
    for i, env in enumerate(envs):
        xs, ys, es = [], [], []
        for g, (label, rows) in enumerate(groups):
            r = rows.get(env)
            xs.append(g + (i - (len(envs) - 1) / 2) * width)
            ys.append(num(r[value]) if r else float("nan"))
            es.append(num(r[err]) if r and err else 0.0)
        # sd error bars, cut at zero below (times and counts are not negative)
        lo = [min(e, y) if y == y else 0.0 for e, y in zip(es, ys)]
        ax.bar(xs, ys, width * 0.95, yerr=[lo, es], capsize=3, label=f"simulated, environment {env}",
               color=colours[i % len(colours)], edgecolor="black", linewidth=0.5)
    ax.set_xticks(range(len(groups)))
    ax.set_xticklabels([g[0] for g in groups])
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(axis="y", alpha=0.3)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    d = sys.argv[1]
    summary = [r for r in read(os.path.join(d, "summary.csv")) if r["profile"] == "all"]
    comparison = read(os.path.join(d, "comparison.csv"))
    envs = []
    for r in summary:
        if r["environment"] not in envs:
            envs.append(r["environment"])

    def grouped(task):
        out = []
        for r in summary:
            if r["task"] != task:
                continue
            label = r["target"] if task == "reach" else "Task I"
            if not out or out[-1][0] != label:
                out.append((label, {}))
            out[-1][1][r["environment"]] = r
        # one group per target, in first-seen order
        merged = {}
        order = []
        for label, rows in out:
            if label not in merged:
                merged[label] = {}
                order.append(label)
            merged[label].update(rows)
        return [(label, merged[label]) for label in order]

    reach = grouped("reach")
    free = grouped("free")

    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    bars(ax, reach + free, envs, "collisions_mean", "collisions_sd", "tool collisions per trial (mean ± sd)",
         "Collisions per target and environment (cf. paper 000 Fig. 16)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(d, "fig16_collisions.png"), dpi=120, metadata={"Software": None})
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    bars(ax, reach, envs, "time_mean_s", "time_sd_s", "time to target (s, mean ± sd)",
         "Time per target and environment (cf. paper 000 Fig. 17)")
    marks = {("paper000", "without"): ("v", "black", "paper 000 humans, env. I"),
             ("paper000", "with"): ("^", "black", "paper 000 humans, env. II"),
             ("paper001", "without"): ("v", "red", "paper 001 humans, without VF"),
             ("paper001", "with"): ("^", "red", "paper 001 humans, with VF")}
    labels = [g[0] for g in reach]
    for (src, env), (m, c, lab) in marks.items():
        xs, ys = [], []
        for r in comparison:
            if r["source"] == src and r["environment"] == env and r["target"] in labels:
                xs.append(labels.index(r["target"]))
                ys.append(num(r["time_mean_s"]))
        if xs:
            ax.scatter(xs, ys, marker=m, color=c, zorder=3, label=lab, s=30)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(d, "fig17_time.png"), dpi=120, metadata={"Software": None})
    plt.close(fig)


if __name__ == "__main__":
    main()
