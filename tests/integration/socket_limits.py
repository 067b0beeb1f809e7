#!/usr/bin/env python3
"""Acceptance 3 of issue 5, measured against a RUNNING linelocd (or any protocol v1 server that publishes
POSE lines): 64 watching clients each get VERSION; a 65th gets ERROR and EOF; one watcher stops reading and
must be dropped; for the 63 others the delay of every POSE (arrival CLOCK_MONOTONIC minus the POSE's t_mono)
is recorded for --duration seconds (odom POSEs: a scan POSE carries the time of the scan's data, so its
delay is the localization's; the fan-out spread between clients is printed for every POSE) (longer, up to --drop-timeout, until the slow one is dropped).

Prints the delay distribution (median, p99, max), per-client gaps in seq, and whether the slow client was
dropped. Exit 0 when no POSE to a reading client was delayed more than --max-extra-ms (10) beyond the
median, none was missed, and the slow client was dropped; 1 otherwise; 2 on bad arguments or no server.
The clients ask for SCHED_FIFO (--client-priority, default 10; see client_priority.py). Standard library only.

    python3 tests/integration/socket_limits.py /run/lineloc/lineloc.sock [--duration 20]
"""
import argparse
import json
import select
import selectors
import socket
import statistics
import sys
import time

import client_priority

MAX_CLIENTS = 64


def read_line(sock, buffer, timeout):
    """The next line from a blocking socket (with `buffer`, a bytearray kept per socket); None on EOF."""
    sock.settimeout(timeout)
    while b"\n" not in buffer:
        chunk = sock.recv(65536)
        if not chunk:
            return None
        buffer += chunk
    line, _, rest = bytes(buffer).partition(b"\n")
    buffer[:] = rest
    return json.loads(line)


def percentile(sorted_values, q):
    if not sorted_values:
        return float("nan")
    index = min(len(sorted_values) - 1, max(0, round(q * (len(sorted_values) - 1))))
    return sorted_values[index]


def main():
    parser = argparse.ArgumentParser(description="measure the socket limits of a running linelocd")
    parser.add_argument("socket", help="the daemon's socket path")
    parser.add_argument("--duration", type=float, default=20.0, help="seconds of POSE delays to record")
    parser.add_argument("--drop-timeout", type=float, default=60.0,
                        help="seconds to wait in all for the slow client to be dropped")
    parser.add_argument("--warm-up", type=float, default=1.0,
                        help="seconds at the start whose POSE delays are not counted (still checked for gaps)")
    parser.add_argument("--max-extra-ms", type=float, default=10.0, help="allowed delay beyond the median")
    client_priority.add_argument(parser)
    args = parser.parse_args()
    print(f"socket_limits: client {client_priority.apply(args.client_priority)}")
    failures = []

    def connect():
        s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        s.connect(args.socket)
        return s

    # 64 watchers, each must open with VERSION.
    try:
        clients = [connect() for _ in range(MAX_CLIENTS)]
    except OSError as e:
        print(f"socket_limits: cannot connect to {args.socket}: {e}", file=sys.stderr)
        return 2
    buffers = [bytearray() for _ in clients]
    for i, (s, b) in enumerate(zip(clients, buffers)):
        first = read_line(s, b, 10)
        if not first or first.get("class") != "VERSION":
            print(f"socket_limits: client {i + 1} of {MAX_CLIENTS} got {first} instead of VERSION; the test "
                  f"needs all {MAX_CLIENTS} client slots of a server nobody else is connected to", file=sys.stderr)
            return 1
        s.sendall(b'{"cmd":"watch","enable":true}\n')

    # The 65th: ERROR, then EOF.
    extra = connect()
    extra_buffer = bytearray()
    refused = read_line(extra, extra_buffer, 10)
    if not refused or refused.get("class") != "ERROR":
        failures.append(f"65th client: expected ERROR, got {refused}")
    try:
        tail = read_line(extra, extra_buffer, 10)
        if tail is not None:
            failures.append(f"65th client: expected EOF after the ERROR, got {tail}")
    except socket.timeout:
        failures.append("65th client: not closed after its ERROR")
    extra.close()
    print(f"65th client: {refused.get('message') if refused else None!r}, then closed")

    # Client 0 stops reading; the others are read until the end.
    slow = clients[0]
    readers = clients[1:]
    selector = selectors.DefaultSelector()
    for i, s in enumerate(readers, start=1):
        s.setblocking(False)
        selector.register(s, selectors.EVENT_READ, i)
    slow.setblocking(False)
    delays = []
    last_seq = {}
    gaps = {}
    closed = set()
    slow_dropped = False
    before_drop, after_drop = [], []  # delays while the slow client was connected, and after it was dropped
    drop_time = None
    first_arrival = {}  # seq -> the earliest arrival at any reading client
    spreads = []  # arrival minus that earliest arrival: how much later one client got a line than another
    scan_delays = []
    start = time.monotonic()
    while True:
        now = time.monotonic()
        if now - start >= args.duration and (slow_dropped or now - start >= args.drop_timeout):
            break
        for key, _ in selector.select(timeout=0.1):
            i = key.data
            try:
                chunk = key.fileobj.recv(65536)
            except BlockingIOError:
                continue
            arrival = time.monotonic()
            if not chunk:
                closed.add(i)
                selector.unregister(key.fileobj)
                continue
            buffers[i] += chunk
            while b"\n" in buffers[i]:
                line, _, rest = bytes(buffers[i]).partition(b"\n")
                buffers[i][:] = rest
                message = json.loads(line)
                if message.get("class") != "POSE":
                    continue
                seq = message["seq"]
                if i in last_seq and seq != last_seq[i] + 1:
                    gaps[i] = gaps.get(i, 0) + 1
                last_seq[i] = seq
                if message["t_mono"] < start + args.warm_up:
                    continue  # published while this script was still setting up: its delay is ours
                first_arrival.setdefault(seq, arrival)
                spreads.append((arrival - first_arrival[seq]) * 1000.0)
                if message.get("source") == "scan":
                    # A scan pose carries the time of the scan's data, seconds before the scan is localized:
                    # its arrival - t_mono is the localization's latency, not the socket's.
                    scan_delays.append((arrival - message["t_mono"]) * 1000.0)
                    continue
                delays.append((arrival - message["t_mono"]) * 1000.0)
                (after_drop if slow_dropped else before_drop).append(delays[-1])
        if not slow_dropped:
            slow_dropped = _peer_closed(slow)
            if slow_dropped:
                drop_time = time.monotonic() - start
    elapsed = time.monotonic() - start

    delays.sort()
    median = statistics.median(delays) if delays else float("nan")
    p99 = percentile(delays, 0.99)
    worst = delays[-1] if delays else float("nan")
    late = sum(1 for d in delays if d > median + args.max_extra_ms)
    print(f"{len(delays)} odom POSE lines and {len(scan_delays)} scan POSE lines to {len(readers)} reading "
          f"clients over {elapsed:.1f} s")
    spreads.sort()
    if spreads:
        print(f"fan-out spread (arrival minus the first client's arrival of the same seq): median "
              f"{statistics.median(spreads):.3f} ms, p99 {percentile(spreads, 0.99):.3f} ms, max {spreads[-1]:.3f} ms")
    if scan_delays:
        scan_delays.sort()
        print(f"scan POSE arrival - t_mono (the localization's latency, not judged): median "
              f"{statistics.median(scan_delays):.1f} ms, max {scan_delays[-1]:.1f} ms")
    print(f"odom POSE delay (arrival - t_mono): median {median:.3f} ms, p99 {p99:.3f} ms, max {worst:.3f} ms, "
          f"{late} beyond median + {args.max_extra_ms:g} ms")
    print(f"slow client dropped: " + (f"yes, after {drop_time:.1f} s" if slow_dropped else "no"))
    for name, values in (("while the slow client was connected", before_drop), ("after it was dropped", after_drop)):
        values.sort()
        if values:
            print(f"  {name}: {len(values)} POSE lines, median {statistics.median(values):.3f} ms, "
                  f"p99 {percentile(values, 0.99):.3f} ms, max {values[-1]:.3f} ms")
    if not delays:
        failures.append("no odom POSE arrived")
    if late:
        failures.append(f"{late} POSE lines delayed more than {args.max_extra_ms:g} ms beyond the median")
    if gaps:
        failures.append(f"seq gaps at reading clients: {gaps}")
    if closed:
        failures.append(f"reading clients closed by the server: {sorted(closed)}")
    if not slow_dropped:
        failures.append("the client that stopped reading was not dropped")
    for s in clients:
        s.close()
    for f in failures:
        print("FAIL:", f)
    print("socket_limits:", "ok" if not failures else "FAILED")
    return 1 if failures else 0


def _peer_closed(sock):
    """True when the server has closed `sock`, seen WITHOUT reading it (reading would make it a reader):
    poll reports POLLHUP/POLLRDHUP for a UNIX socket whose peer is gone even while data is still queued."""
    poller = select.poll()
    poller.register(sock, select.POLLRDHUP | select.POLLHUP)
    return any(events & (select.POLLRDHUP | select.POLLHUP) for _, events in poller.poll(0))


if __name__ == "__main__":
    sys.exit(main())
