#!/usr/bin/env python3
"""Issue 5, acceptance 2, against a RUNNING linelocd: the latency from a CAN frame to the POSE it causes.
Each `source: "odom"` POSE carries in t_mono the CLOCK_MONOTONIC time the odometry driver received the CAN
frame it integrates; the latency is this client's CLOCK_MONOTONIC at the line's arrival minus t_mono (the bus
simulator hands the frame to the kernel a few microseconds before that receipt). Prints the distribution over
--duration seconds; exit 1 when p99 exceeds --p99-ms (2.0), 2 when there is no server or no odom POSE.
The client asks for SCHED_FIFO (--client-priority, default 10; see client_priority.py). Standard library only.

    python3 tests/integration/pose_latency.py SOCKET [--duration 20] [--p99-ms 2] [--client-priority 10]
"""
import argparse
import json
import socket
import sys
import time

import client_priority


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("socket")
    ap.add_argument("--duration", type=float, default=20.0)
    ap.add_argument("--p99-ms", type=float, default=2.0)
    client_priority.add_argument(ap)
    a = ap.parse_args()
    sched = client_priority.apply(a.client_priority)
    try:
        s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        s.connect(a.socket)
    except OSError as e:
        print(f"pose_latency: cannot connect to {a.socket}: {e}", file=sys.stderr)
        return 2
    f = s.makefile("rb")
    json.loads(f.readline())  # VERSION
    s.sendall(b'{"cmd":"watch","enable":true}\n')
    delays = []
    end = time.monotonic() + a.duration
    while time.monotonic() < end:
        line = f.readline()
        now = time.monotonic()
        if not line:
            break
        m = json.loads(line)
        if m.get("class") == "POSE" and m.get("source") == "odom":
            delays.append((now - m["t_mono"]) * 1000.0)
    if not delays:
        print("pose_latency: no odom POSE received", file=sys.stderr)
        return 2
    d = sorted(delays)
    q = lambda p: d[min(len(d) - 1, int(p * (len(d) - 1) + 0.5))]
    print(f"pose_latency: {len(d)} odom POSEs over {a.duration:.0f} s: median {q(0.5):.3f} ms, p90 {q(0.9):.3f} ms, "
          f"p99 {q(0.99):.3f} ms, p99.9 {q(0.999):.3f} ms, max {d[-1]:.3f} ms; client {sched}")
    ok = q(0.99) <= a.p99_ms
    print("pose_latency:", "ok" if ok else f"FAILED (p99 above {a.p99_ms} ms)")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
