#!/usr/bin/python3
"""An example pcavr master over UDP: replays a HIP path to a slave and prints what comes back.

usage: scripts/udp_master.py PATH.csv --slave udp://HOST:PORT [--print-every S] [--hold S]
                             [--timeout S] [--stop-after S] [--inject-faults] [--report FILE]

PATH.csv has rows t, x, y, z (s, m; the robot base frame, as config/paths/*.csv and the hip_*
columns of a run's trajectory.csv; by name when the header has them). This master has no
constraint engine and no device: its proxy is its HIP, the path interpolated at t, so use it on
an Environment I scenario or a path that touches nothing (`pcavr run ... --master udp://...`).

  1. handshake: sends the path's first point at 1 kHz until the slave's first feedback arrives
     (at most --timeout s, default 15; none: exit 3), then starts its clock at t = 0;
  2. sends one command datagram per 1 ms of wall clock, paced to absolute deadlines, and reads
     the feedback, printing every --print-every s (default 0.1) the slave tool position and the
     wrist and contact forces;
  3. holds the last point for --hold s (default 1) after the path ends, then exits; it exits
     earlier when the slave has fallen silent for 0.5 s (its run is over).

--stop-after S falls silent at t = S (a device loss, for testing the slave's fault handling).
--inject-faults sends, every 0.25 s while the path runs, one bad datagram among the good ones,
in turn: random bytes, a wrong version, a flipped bit, a truncation (all malformed), a replay of
an old datagram (out of order) and the last one again (duplicate); the counts go to the report.
--report FILE writes a JSON summary (sent, feedback counts, injected faults, the last feedback).

The wire format is docs/wire-format.md (version 1); this file implements it with struct alone.
"""
import argparse
import json
import os
import random
import socket
import struct
import sys
import time

MAGIC = b"PCVR"
VERSION = 1
TYPE_COMMAND = 1
TYPE_FEEDBACK = 2
HEADER = struct.Struct("<4sHHQd")           # magic, version, type, sequence, timestamp (24 bytes)
COMMAND_BODY = struct.Struct("<3d3dd3d")     # proxy, hip, energy_in_J, wave_u (80 bytes)
FEEDBACK_BODY = struct.Struct("<3d3dqdII3d3dd3d")  # ree, f_wrist, onsets, z0, flags, reserved, theta, f_env, energy, wave_v
CRC = struct.Struct("<I")
COMMAND_BYTES = HEADER.size + COMMAND_BODY.size + CRC.size    # 108
FEEDBACK_BYTES = HEADER.size + FEEDBACK_BODY.size + CRC.size  # 180
FLAG_TOUCHING, FLAG_IN_CONTACT = 1, 2
TICK_S = 0.001
SILENT_SLAVE_S = 0.5


def _crc_table():
    table = []
    for i in range(256):
        c = i
        for _ in range(8):
            c = 0xEDB88320 ^ (c >> 1) if c & 1 else c >> 1
        table.append(c)
    return table


_TABLE = _crc_table()


def crc32(data):
    """CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320), as the C++ side and zlib compute it."""
    c = 0xFFFFFFFF
    for b in data:
        c = _TABLE[(c ^ b) & 0xFF] ^ (c >> 8)
    return c ^ 0xFFFFFFFF


def seal(body):
    return body + CRC.pack(crc32(body))


def encode_command(seq, t_s, proxy_m, hip_m, energy_in_J=0.0, wave_u=(0.0, 0.0, 0.0), version=VERSION):
    body = HEADER.pack(MAGIC, version, TYPE_COMMAND, seq, t_s) + COMMAND_BODY.pack(*proxy_m, *hip_m, energy_in_J, *wave_u)
    return seal(body)


def encode_feedback(seq, fb):
    flags = (FLAG_TOUCHING if fb["touching"] else 0) | (FLAG_IN_CONTACT if fb["in_contact"] else 0)
    body = HEADER.pack(MAGIC, VERSION, TYPE_FEEDBACK, seq, fb["t_s"]) + FEEDBACK_BODY.pack(
        *fb["ree_base_m"], *fb["f_wrist_base_N"], fb["onsets"], fb["z0_m"], flags, 0, *fb["theta_hat"],
        *fb["f_env_base_N"], fb["energy_in_J"], *fb["wave_v"])
    return seal(body)


def _finite(xs):
    return all(x == x and abs(x) != float("inf") for x in xs)


def _header(data, kind_expected, size):
    """(seq, t_s, None) when the header, length and checksum are valid, else (None, None, reason)."""
    if len(data) < HEADER.size + CRC.size:
        return None, None, "short"
    magic, version, kind, seq, t_s = HEADER.unpack_from(data, 0)
    if magic != MAGIC:
        return None, None, "bad magic"
    if version != VERSION:
        return None, None, "unsupported version"
    if kind != kind_expected:
        return None, None, "wrong type"
    if len(data) != size:
        return None, None, "bad length"
    if CRC.unpack_from(data, len(data) - CRC.size)[0] != crc32(data[:-CRC.size]):
        return None, None, "bad checksum"
    return seq, t_s, None


def decode_feedback(data):
    """(seq, feedback dict) of a valid feedback datagram, or (None, reason)."""
    seq, t_s, why = _header(data, TYPE_FEEDBACK, FEEDBACK_BYTES)
    if why:
        return None, why
    v = FEEDBACK_BODY.unpack_from(data, HEADER.size)
    numbers = (t_s,) + v[0:6] + (v[7],) + v[10:]
    if not _finite(numbers):
        return None, "non-finite field"
    onsets, flags, reserved = v[6], v[8], v[9]
    if flags & ~(FLAG_TOUCHING | FLAG_IN_CONTACT) or reserved or onsets < 0:
        return None, "bad field"
    return seq, {
        "t_s": t_s, "ree_base_m": list(v[0:3]), "f_wrist_base_N": list(v[3:6]), "onsets": onsets, "z0_m": v[7],
        "touching": bool(flags & FLAG_TOUCHING), "in_contact": bool(flags & FLAG_IN_CONTACT),
        "theta_hat": list(v[10:13]), "f_env_base_N": list(v[13:16]), "energy_in_J": v[16], "wave_v": list(v[17:20]),
    }


def decode_command(data):
    """(seq, command dict) of a valid command datagram, or (None, reason)."""
    seq, t_s, why = _header(data, TYPE_COMMAND, COMMAND_BYTES)
    if why:
        return None, why
    v = COMMAND_BODY.unpack_from(data, HEADER.size)
    if not _finite((t_s,) + v):
        return None, "non-finite field"
    return seq, {"t_s": t_s, "proxy_base_m": list(v[0:3]), "hip_base_m": list(v[3:6]), "energy_in_J": v[6],
                 "wave_u": list(v[7:10])}


def read_path(file):
    """[(t, (x, y, z))] from a CSV of t, x, y, z rows (columns by name when the header names them)."""
    rows, cols = [], (0, 1, 2, 3)
    with open(file) as f:
        for line in f:
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            cells = [c.strip() for c in line.split(",")]
            try:
                values = [float(c) for c in cells]
            except ValueError:
                if rows:
                    sys.exit(f"{file}: a non-numeric row after the data: {line!r}")
                names = cells
                for t, x, y, z in (("t", "x", "y", "z"), ("t", "hip_x", "hip_y", "hip_z")):
                    if all(n in names for n in (t, x, y, z)):
                        cols = tuple(names.index(n) for n in (t, x, y, z))
                continue
            if len(values) <= max(cols) or not _finite(values):
                sys.exit(f"{file}: expected finite t, x, y, z in every row, got {line!r}")
            rows.append((values[cols[0]], tuple(values[c] for c in cols[1:])))
    if not rows or any(b[0] <= a[0] for a, b in zip(rows, rows[1:])):
        sys.exit(f"{file}: expected rows of t, x, y, z with increasing t")
    return rows


def at(path, t):
    """The path at t, linear between rows, held before the first and after the last (as ToolPath::at)."""
    if t <= path[0][0]:
        return path[0][1]
    if t >= path[-1][0]:
        return path[-1][1]
    lo, hi = 0, len(path) - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if path[mid][0] <= t:
            lo = mid
        else:
            hi = mid
    (t0, p0), (t1, p1) = path[lo], path[hi]
    a = (t - t0) / (t1 - t0)
    return tuple((1 - a) * u + a * v for u, v in zip(p0, p1))


def parse_url(url):
    if not url.startswith("udp://") or ":" not in url[6:]:
        sys.exit(f"--slave {url}: expected udp://HOST:PORT")
    host, port = url[6:].rsplit(":", 1)
    if not host or not port.isdigit() or not 1 <= int(port) <= 65535:
        sys.exit(f"--slave {url}: expected udp://HOST:PORT with PORT 1-65535")
    return host, int(port)


class Master:
    def __init__(self, sock, slave):
        self.sock, self.slave = sock, slave
        self.seq = 0
        self.sent = 0
        self.history = []  # recent datagrams, for the injected replay
        self.fb_valid = self.fb_malformed = self.fb_stale = 0
        self.last_fb_seq = -1
        self.last_fb = None
        self.last_fb_wall = None
        self.injected = {"malformed": 0, "out_of_order": 0, "duplicate": 0}

    def send(self, t_s, p):
        d = encode_command(self.seq, t_s, p, p)
        self.seq += 1
        self.sock.sendto(d, self.slave)
        self.sent += 1
        self.history = (self.history + [d])[-20:]

    def receive(self):
        while True:
            try:
                data = self.sock.recv(1024)
            except BlockingIOError:
                return
            seq, fb = decode_feedback(data)
            if seq is None:
                self.fb_malformed += 1
            elif seq <= self.last_fb_seq:
                self.fb_stale += 1
            else:
                self.fb_valid += 1
                self.last_fb_seq, self.last_fb, self.last_fb_wall = seq, fb, time.monotonic()

    def inject(self, k, rng):
        """One bad datagram, the k-th of the cycle."""
        kind = k % 6
        last = self.history[-1]
        if kind == 0:
            d = bytes(rng.randrange(256) for _ in range(rng.randrange(1, 200)))
        elif kind == 1:
            _, _, _, seq, t_s = HEADER.unpack_from(last, 0)
            proxy = COMMAND_BODY.unpack_from(last, HEADER.size)[0:3]
            d = encode_command(seq + 1000, t_s, proxy, proxy, version=VERSION + 1)
        elif kind == 2:
            b = bytearray(last)
            b[rng.randrange(8, len(b))] ^= 1 << rng.randrange(8)
            d = bytes(b)
        elif kind == 3:
            d = last[:rng.randrange(0, len(last))]
        elif kind == 4:
            d = self.history[0]  # sent up to 20 ms ago: older than what the slave has taken
        else:
            d = last
        self.sock.sendto(d, self.slave)
        self.injected["malformed" if kind <= 3 else "out_of_order" if kind == 4 else "duplicate"] += 1


def print_feedback(t, fb):
    r, fw, fe = fb["ree_base_m"], fb["f_wrist_base_N"], fb["f_env_base_N"]
    norm = lambda v: sum(x * x for x in v) ** 0.5
    print(f"t = {t:6.3f} s  slave t = {fb['t_s']:6.3f} s  tool [{r[0]:+.4f} {r[1]:+.4f} {r[2]:+.4f}] m  "
          f"|f_wrist| {norm(fw):.3f} N  |f_contact| {norm(fe):.3f} N{'  in contact' if fb['in_contact'] else ''}",
          flush=True)


def sleep_until(deadline):
    dt = deadline - time.monotonic()
    if dt > 0:
        time.sleep(dt)


def handshake(m, path, timeout_s):
    """Sends the first point at 1 kHz until the slave answers; False after timeout_s."""
    start = time.monotonic()
    k = 0
    while m.last_fb is None:
        if time.monotonic() - start > timeout_s:
            return False
        m.send(0.0, path[0][1])
        k += 1
        sleep_until(start + k * TICK_S)
        m.receive()
    return True


def run(m, path, args):
    """The replay, paced to the wall clock; returns the missed send deadlines."""
    rng = random.Random(1)
    end_s = path[-1][0] + args.hold
    stop_s = args.stop_after if args.stop_after is not None else float("inf")
    every = max(1, round(args.print_every / TICK_S))
    inject_every = round(0.25 / TICK_S)
    t0 = time.monotonic()
    k, missed, injected = 0, 0, 0
    while k * TICK_S <= end_s:
        t = k * TICK_S
        if time.monotonic() > t0 + t + TICK_S:
            missed += 1
        sleep_until(t0 + t)
        if t < stop_s:
            m.send(t, at(path, t))
            if args.inject_faults and 0 < t < path[-1][0] and k % inject_every == 0:
                m.inject(injected, rng)
                injected += 1
        m.receive()
        if k % every == 0 and m.last_fb is not None:
            print_feedback(t, m.last_fb)
        if time.monotonic() - m.last_fb_wall > SILENT_SLAVE_S:
            print(f"t = {t:6.3f} s  the slave has been silent for {SILENT_SLAVE_S} s: its run is over", flush=True)
            break
        k += 1
    return missed


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("path")
    ap.add_argument("--slave", required=True, help="udp://HOST:PORT of `pcavr run ... --master`")
    ap.add_argument("--print-every", type=float, default=0.1)
    ap.add_argument("--hold", type=float, default=1.0)
    ap.add_argument("--timeout", type=float, default=15.0)
    ap.add_argument("--stop-after", type=float, default=None)
    ap.add_argument("--inject-faults", action="store_true")
    ap.add_argument("--report", default=None)
    args = ap.parse_args()
    path = read_path(args.path)
    host, port = parse_url(args.slave)
    try:
        slave = (socket.gethostbyname(host), port)
    except OSError as e:
        sys.exit(f"--slave {args.slave}: cannot resolve {host}: {e}")
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sock.setblocking(False)
    m = Master(sock, slave)
    if not handshake(m, path, args.timeout):
        print(f"udp_master: no feedback from {args.slave} within {args.timeout} s", file=sys.stderr)
        return 3
    missed = run(m, path, args)
    print(f"sent {m.sent} commands; feedback: {m.fb_valid} valid, {m.fb_malformed} malformed, {m.fb_stale} stale; "
          f"{missed} missed send deadlines; injected {m.injected}", flush=True)
    if args.report:
        with open(args.report + ".tmp", "w") as f:
            json.dump({"sent": m.sent, "feedback_valid": m.fb_valid, "feedback_malformed": m.fb_malformed,
                       "feedback_stale": m.fb_stale, "missed_deadlines": missed, "injected": m.injected,
                       "last_feedback": m.last_fb}, f, indent=1)
        os.replace(args.report + ".tmp", args.report)
    return 0


if __name__ == "__main__":
    sys.exit(main())
