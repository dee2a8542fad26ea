#!/usr/bin/python3
"""The UDP master on the loopback interface, against `pcavr run --master udp://...` (ctest).

usage: tests/teleop/udp_loopback.py PCAVR_EXE CHECK WORKDIR
  match       the example master replays config/paths/free_loop.csv through
              config/scenarios/link/udp_free_env1.yaml; the slave tool's trajectory is the
              in-process run's within TOLERANCE_M, with the same collisions
  bad_input   garbage, wrong-version, bit-flipped and truncated datagrams (malformed), a replayed
              old one (out of order) and a repeated one (duplicate) are counted exactly as sent and
              dropped; the run completes and the arm follows the path as without them
  master_loss the master falls silent at 2 s: one silent interval from 2 s, the slave holds still,
              the run ends 2 s later, exit 0, master_lost in metrics.json
  no_master   nobody sends: exit 3 after --master-timeout, naming the address
  bad_url     a malformed --master URL or port: exit 2 with a message naming it
Every process has a timeout; the whole check stays well under 60 s.

The tolerance: the path moves at up to 0.11 m/s and the two processes' clocks both pace 1 ms
ticks to the wall clock, the slave using the newest command that has arrived; a tick's command is
normally 1-2 ms old, and a late wake-up on a loaded machine makes it older. 5 mm is 45 ms of lag
at the path's top speed (measured on an idle machine: under 1 mm).
"""
import csv
import json
import math
import os
import shutil
import socket
import subprocess
import sys

SCENARIO = "config/scenarios/link/udp_free_env1.yaml"
PATH = "config/paths/free_loop.csv"
MASTER = "scripts/udp_master.py"
TOLERANCE_M = 0.005
DURATION_S = 6.5
PROC_TIMEOUT_S = 30
MATCH_ATTEMPTS = 3


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def free_port():
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def trajectory(run_dir):
    """{tick: (ree_x, ree_y, ree_z)} of a run's trajectory.csv."""
    with open(os.path.join(run_dir, "trajectory.csv")) as f:
        return {round(float(r["t"]) * 1000): (float(r["ree_x"]), float(r["ree_y"]), float(r["ree_z"])) for r in csv.DictReader(f)}


def metrics(run_dir):
    with open(os.path.join(run_dir, "metrics.json")) as f:
        return json.load(f)


def run_in_process(exe, work):
    out = os.path.join(work, "in_process")
    subprocess.run([exe, "run", SCENARIO, "--out", out, "--no-plots"], check=True, timeout=PROC_TIMEOUT_S,
                   stdout=subprocess.DEVNULL)
    return out


def run_udp(exe, work, name, master_args=(), slave_args=()):
    """The slave and the example master on a free loopback port (a port taken meanwhile: retried)."""
    out = os.path.join(work, name)
    for attempt in range(3):
        port = free_port()
        url = f"udp://127.0.0.1:{port}"
        slave = subprocess.Popen([exe, "run", SCENARIO, "--out", out, "--no-plots", "--master", url, *slave_args],
                                 stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        report = os.path.join(work, name + "_master.json")
        master = subprocess.run([sys.executable, MASTER, PATH, "--slave", url, "--print-every", "1", "--report", report,
                                 *master_args], capture_output=True, text=True, timeout=PROC_TIMEOUT_S)
        slave_out, slave_err = slave.communicate(timeout=PROC_TIMEOUT_S)
        if slave.returncode == 3 and "cannot bind" in slave_err and attempt < 2:
            continue
        print(f"--- slave ({name}), exit {slave.returncode}\n{slave_out}{slave_err}--- master, exit {master.returncode}\n"
              f"{master.stdout}{master.stderr}", end="")
        if slave.returncode != 0:
            fail(f"the slave exited with {slave.returncode}")
        if master.returncode != 0:
            fail(f"the master exited with {master.returncode}")
        with open(report) as f:
            return out, json.load(f)
    fail("no free port")


def max_difference_m(a, b, until_tick=None):
    ticks = [k for k in sorted(set(a) & set(b)) if until_tick is None or k < until_tick]
    if len(ticks) < 0.9 * min(len(a), len(b)):
        fail(f"the runs share only {len(ticks)} ticks")
    worst = max(ticks, key=lambda k: math.dist(a[k], b[k]))
    return math.dist(a[worst], b[worst]), worst


def check_match(exe, work):
    ref = run_in_process(exe, work)
    # A master the loaded machine stalls for 100 ms is a device loss: the slave holds (correctly),
    # and the runs part. That says nothing of the link, so such a pair is run again, at most twice.
    for attempt in range(MATCH_ATTEMPTS):
        udp, _ = run_udp(exe, work, "udp")
        m = metrics(udp)
        if m["udp"]["silent_intervals"] == 0:
            break
        print(f"attempt {attempt + 1}: the master fell silent {m['udp']['silent_intervals']} time(s) (machine load)")
    else:
        fail(f"the master fell silent in each of {MATCH_ATTEMPTS} runs")
    m_ref = metrics(ref)
    d, at = max_difference_m(trajectory(ref), trajectory(udp))
    u = m["udp"]
    print(f"max slave tool difference {d * 1e3:.3f} mm (tick {at}), tolerance {TOLERANCE_M * 1e3:.0f} mm; "
          f"{m['missed_deadlines']} missed deadlines; {u['accepted']} commands accepted, {u['held_ticks']} ticks held")
    if d > TOLERANCE_M:
        fail(f"the UDP run's slave tool is {d * 1e3:.2f} mm from the in-process run's at tick {at}")
    for key in ("collisions", "link_collisions"):
        if m[key] != m_ref[key]:
            fail(f"{key}: {m[key]} over UDP, {m_ref[key]} in-process")
    if abs(m["duration_s"] - DURATION_S) > 1e-9 or u["master_lost"] or u["malformed"] != 0:
        fail(f"expected a complete run with no malformed datagrams, got {json.dumps(u)}")


def check_bad_input(exe, work):
    ref = run_in_process(exe, work)
    udp, report = run_udp(exe, work, "udp_faults", ["--inject-faults"])
    m = metrics(udp)
    u, injected = m["udp"], report["injected"]
    print(f"injected {injected}; the slave counted malformed {u['malformed']}, out_of_order {u['out_of_order']}, "
          f"duplicate {u['duplicate']}, accepted {u['accepted']} of {report['sent']} sent")
    if min(injected.values()) < 3:
        fail("too few faults injected to test")
    for key in ("malformed", "out_of_order", "duplicate"):
        if u[key] != injected[key]:
            fail(f"{key}: the slave counted {u[key]}, the master injected {injected[key]}")
    if u["foreign"] != 0 or u["master_lost"] or abs(m["duration_s"] - DURATION_S) > 1e-9:
        fail(f"expected a complete run, got {json.dumps(u)}")
    d, at = max_difference_m(trajectory(ref), trajectory(udp))
    print(f"max slave tool difference {d * 1e3:.3f} mm (tick {at})")
    if d > TOLERANCE_M:
        fail(f"with bad datagrams the slave tool is {d * 1e3:.2f} mm from the in-process run's at tick {at}")


def check_master_loss(exe, work):
    udp, _ = run_udp(exe, work, "udp_loss", ["--stop-after", "2.0"])
    m = metrics(udp)
    u = m["udp"]
    print(f"udp block: {json.dumps(u)}; duration {m['duration_s']} s")
    if not u["master_lost"] or u["silent_intervals"] != 1:
        fail("expected the master lost after one silent interval")
    if abs(u["first_silent_s"] - 2.0) > 0.1:
        fail(f"the silence began at {u['first_silent_s']} s, not at the master's stop (2 s)")
    if abs(m["duration_s"] - (2.0 + 2.0)) > 0.3:
        fail(f"the run lasted {m['duration_s']} s: expected to end 2 s after the silence was noticed")
    traj = trajectory(udp)
    held = [p for k, p in traj.items() if k >= 2600]  # 0.5 s after the stop: the arm has reached the held point
    spread = max(math.dist(held[0], p) for p in held)
    print(f"the slave tool moved {spread * 1e3:.3f} mm while held")
    if spread > 0.001:
        fail(f"the slave moved {spread * 1e3:.2f} mm after the master was lost")


def check_no_master(exe, work):
    r = subprocess.run([exe, "run", SCENARIO, "--out", os.path.join(work, "none"), "--no-plots", "--master",
                        f"udp://127.0.0.1:{free_port()}", "--master-timeout", "0.5"], capture_output=True, text=True,
                       timeout=PROC_TIMEOUT_S)
    print(r.stderr, end="")
    if r.returncode != 3 or "no master" not in r.stderr:
        fail(f"expected exit 3 naming the missing master, got {r.returncode}")


def check_bad_url(exe, work):
    for url, words in (("udp://127.0.0.1:99999", "out of range"), ("http://127.0.0.1:5000", "not a udp://"),
                       ("udp://127.0.0.1", "no port"), ("udp://:5000", "no host"), ("udp://127.0.0.1:5x", "not a number")):
        r = subprocess.run([exe, "run", SCENARIO, "--out", os.path.join(work, "bad"), "--master", url], capture_output=True,
                           text=True, timeout=PROC_TIMEOUT_S)
        print(r.stderr, end="")
        if r.returncode != 2 or words not in r.stderr or url not in r.stderr:
            fail(f"--master {url}: expected exit 2 with '{words}', got {r.returncode}")


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    exe, check, work = sys.argv[1:]
    checks = {"match": check_match, "bad_input": check_bad_input, "master_loss": check_master_loss,
              "no_master": check_no_master, "bad_url": check_bad_url}
    if check not in checks:
        sys.exit(f"unknown check {check}: one of {', '.join(checks)}")
    work = os.path.join(work, check)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    checks[check](exe, work)
    print("PASS")


if __name__ == "__main__":
    main()
