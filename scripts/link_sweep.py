#!/usr/bin/python3
"""The delay sweep of the press task with direct force reflection: runs
config/scenarios/link/press_force.yaml at round trips 0-500 ms with passivity none, tdpa and wave,
and writes the figures the README shows.

usage: /usr/bin/python3 scripts/link_sweep.py OUT_DIR [--set key=value ...]
  (PCAVR=path/to/pcavr overrides build/src/app/pcavr; extra --set options go to every run,
  e.g. --set cloud.source=kinect)
Writes OUT_DIR/link_sweep.csv (one row per run) and OUT_DIR/link_sweep.png (the observers'
minimum energy and the slave tool's rms speed while pressing, against the round trip).
"""
import csv
import json
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PCAVR = os.environ.get("PCAVR", os.path.join(ROOT, "build", "src", "app", "pcavr"))
ROUND_TRIPS_MS = [0, 25, 50, 100, 200, 300, 500]
METHODS = ["none", "tdpa", "wave"]


def run(out, rt_ms, method, extra):
    d = os.path.join(out, "runs", f"rt{rt_ms:03d}_{method}")
    cmd = [PCAVR, "run", "config/scenarios/link/press_force.yaml", "--out", d, "--no-plots",
           "--set", f"link.channel.delay_s={rt_ms / 2000.0}", "--set", f"link.passivity={method}"] + extra
    subprocess.run(cmd, cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(d, "metrics.json")) as f:
        m = json.load(f)
    link = m.get("link", {})
    ports = [link.get("master_port", {}), link.get("slave_port", {})]
    return {
        "round_trip_ms": rt_ms,
        "passivity": method,
        "reached": int(m["reached"]),
        "max_force_N": m["max_force_N"],
        "observer_min_J": min([p.get("observer_min_J", 0.0) for p in ports]),
        "dissipated_J": sum(p.get("dissipated_J", 0.0) for p in ports),
        "controller_ticks": sum(p.get("controller_ticks", 0) for p in ports),
        "press_speed_rms_m_per_s": link.get("press_speed_rms_m_per_s", 0.0),
        "drift_max_m": link.get("drift_max_m", 0.0),
        "rendered_force_rms_error_N": m.get("rendered_force_rms_error_N", 0.0),
    }


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    out, extra = sys.argv[1], sys.argv[2:]
    os.makedirs(out, exist_ok=True)
    rows = [run(out, rt, meth, extra) for meth in METHODS for rt in ROUND_TRIPS_MS]
    with open(os.path.join(out, "link_sweep.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 3.8))
    for meth, colour in zip(METHODS, ["#cc3311", "#0077bb", "#009988"]):
        r = [x for x in rows if x["passivity"] == meth]
        rt = [x["round_trip_ms"] for x in r]
        a.plot(rt, [x["observer_min_J"] for x in r], "o-", color=colour, label=meth)
        b.plot(rt, [1000 * x["press_speed_rms_m_per_s"] for x in r], "o-", color=colour, label=meth)
    a.axhline(0, color="k", lw=0.6)
    a.set_xlabel("round trip (ms)")
    a.set_ylabel("passivity observer, minimum (J)")
    a.set_title("energy the network generated (< 0)")
    b.set_xlabel("round trip (ms)")
    b.set_ylabel("slave tool rms speed while pressing (mm/s)")
    b.set_title("contact stability (a held press is still)")
    b.set_yscale("log")
    for ax in (a, b):
        ax.legend()
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "link_sweep.png"), dpi=110)
    print(f"wrote {out}/link_sweep.csv and {out}/link_sweep.png")


if __name__ == "__main__":
    main()
