#!/usr/bin/python3
"""Force-quality figures of a run's trajectory.csv (docs/closed-loop.md, "Force quality").

usage: scripts/force_quality.py RUN_DIR_OR_CSV [--from T_S] [--to T_S]

Prints, for the ticks in [from, to]: the share of ticks in contact, the number of one-tick
contact episodes, the tick-to-tick jumps of the regional force |F(k) - F(k-1)| over 0.1 N and
over 0.5 N, the largest jump, and the regional force's mean and peak-to-peak magnitude over the
ticks in contact.
"""
import argparse
import csv
import math
import os


def load(path):
    if os.path.isdir(path):
        path = os.path.join(path, "trajectory.csv")
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("run")
    ap.add_argument("--from", dest="t0", type=float, default=-1e9)
    ap.add_argument("--to", dest="t1", type=float, default=1e9)
    a = ap.parse_args()
    rows = [r for r in load(a.run) if a.t0 <= float(r["t"]) <= a.t1]
    f = [tuple(float(r["f_regional_" + c]) for c in "xyz") for r in rows]
    contact = [r["in_contact"] == "1" for r in rows]
    jumps = [math.dist(f[k], f[k - 1]) for k in range(1, len(f))]
    one_tick = sum(1 for k in range(1, len(contact) - 1) if contact[k] and not contact[k - 1] and not contact[k + 1])
    mags = [math.hypot(*v) for v, c in zip(f, contact) if c]
    n = max(1, len(rows))
    print(f"ticks {len(rows)}  t {rows[0]['t']}..{rows[-1]['t']} s")
    print(f"in contact {100.0 * sum(contact) / n:.1f} %  one-tick contact episodes {one_tick}")
    print(f"jumps > 0.1 N {sum(j > 0.1 for j in jumps)}  > 0.5 N {sum(j > 0.5 for j in jumps)}  "
          f"max jump {max(jumps, default=0):.3f} N")
    if mags:
        mean = sum(mags) / len(mags)
        print(f"in-contact |F_regional| mean {mean:.3f} N  peak-to-peak {max(mags) - min(mags):.3f} N")


if __name__ == "__main__":
    main()
