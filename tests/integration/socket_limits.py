#!/usr/bin/env python3
"""Acceptance 3 of issue 5, measured against a RUNNING linelocd (or any protocol v1 server that publishes
POSE lines): 64 watching clients each get VERSION; a 65th gets ERROR and EOF; one watcher stops reading and
must be dropped without delaying the other 63.

The delay of a POSE is its arrival (CLOCK_MONOTONIC) minus its t_mono, for odom POSEs (a scan POSE carries
the time of the scan's data, so its delay is the localization's; printed, not judged). It is recorded in
three phases of one run: a control while all 64 read (--control seconds), the slow phase from when client 0
stops reading until the server drops it (up to --drop-timeout), and a control after the drop (--control
seconds). Prints each phase's distribution (median, p99, max), the fan-out spread between clients and the
time to the drop. Exit 0 when the slow phase's p99 is within --max-extra-ms (10) of the controls' p99, no
reading client missed a POSE or was closed, and the slow client was dropped; 1 otherwise; 2 on bad
arguments or no server. Judging the slow phase against controls measured beside it keeps the host's own
stalls (20-50 ms now and then on a shared VM) out of the verdict. The clients ask for SCHED_FIFO
(--client-priority, default 10; see client_priority.py). Standard library only.

    python3 tests/integration/socket_limits.py /run/lineloc/lineloc.sock [--control 4]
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
    parser.add_argument("--control", type=float, default=4.0,
                        help="seconds of each control window, before the slow client stops reading and after it "
                             "is dropped")
    parser.add_argument("--drop-timeout", type=float, default=60.0,
                        help="seconds to wait for the slow client to be dropped once it stops reading")
    parser.add_argument("--warm-up", type=float, default=1.0,
                        help="seconds at the start whose POSE delays are not counted (still checked for gaps)")
    parser.add_argument("--max-extra-ms", type=float, default=10.0,
                        help="delay the slow client may add to the others, at p99")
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

    # Three phases, one run: every client reads for --control seconds (the control before); then client 0
    # stops reading until the server drops it (the slow phase); then --control seconds more (the control
    # after). The slow client's cost to the others is what the slow phase adds to the controls' delays: on a
    # shared VM the host alone stalls a process for 20-50 ms now and then, with or without a slow client, so
    # an absolute bound on every single line would judge the host, not the server.
    slow = clients[0]
    readers = clients[1:]
    selector = selectors.DefaultSelector()
    for i, s in enumerate(clients):
        s.setblocking(False)
        selector.register(s, selectors.EVENT_READ, i)
    odom = []  # (t_mono, delay in ms) of each odom POSE at a reading client
    last_seq = {}
    gaps = {}
    closed = set()
    slow_reading = True
    slow_dropped = False
    slow_stop_time = drop_time = None
    first_arrival = {}  # seq -> the earliest arrival at any reading client
    spreads = []  # arrival minus that earliest arrival: how much later one client got a line than another
    scan_delays = []
    start = time.monotonic()
    measure_from = start + args.warm_up
    while True:
        now = time.monotonic()
        if slow_reading and now >= measure_from + args.control:
            selector.unregister(slow)  # client 0 stops reading from here on
            slow_reading = False
            slow_stop_time = now
        if slow_dropped and now - drop_time >= args.control:
            break
        if not slow_dropped and slow_stop_time is not None and now - slow_stop_time >= args.drop_timeout:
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
                if message.get("class") != "POSE" or i == 0:
                    continue  # client 0 is drained while it reads, not measured
                seq = message["seq"]
                if i in last_seq and seq != last_seq[i] + 1:
                    gaps[i] = gaps.get(i, 0) + 1
                last_seq[i] = seq
                if message["t_mono"] < measure_from:
                    continue  # published while this script was still setting up: its delay is ours
                first_arrival.setdefault(seq, arrival)
                spreads.append((arrival - first_arrival[seq]) * 1000.0)
                if message.get("source") == "scan":
                    # A scan pose carries the time of the scan's data, seconds before the scan is localized:
                    # its arrival - t_mono is the localization's latency, not the socket's.
                    scan_delays.append((arrival - message["t_mono"]) * 1000.0)
                    continue
                odom.append((message["t_mono"], (arrival - message["t_mono"]) * 1000.0))
        if not slow_reading and not slow_dropped:
            slow_dropped = _peer_closed(slow)
            if slow_dropped:
                drop_time = time.monotonic()
    elapsed = time.monotonic() - start

    # A line belongs to the phase it was published in (its t_mono on the same CLOCK_MONOTONIC), so a line
    # held up in the slow phase counts there even when it arrives after the drop.
    phases = {"before": [], "slow": [], "after": []}
    for t_mono, delay in odom:
        if slow_stop_time is None or t_mono < slow_stop_time:
            phases["before"].append(delay)
        elif drop_time is None or t_mono < drop_time:
            phases["slow"].append(delay)
        else:
            phases["after"].append(delay)

    delays = sorted(phases["before"] + phases["slow"] + phases["after"])
    control = sorted(phases["before"] + phases["after"])
    slow_phase = sorted(phases["slow"])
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
    print("slow client dropped: " + (f"yes, {drop_time - slow_stop_time:.1f} s after it stopped reading"
                                      if slow_dropped else "no"))
    median = statistics.median(delays) if delays else float("nan")
    print(f"odom POSE delay (arrival - t_mono), median over all {median:.3f} ms:")
    for name, values in (("all phases", delays), ("control before (all 64 read)", sorted(phases["before"])),
                         ("slow phase (client 0 not reading)", slow_phase),
                         ("control after (client 0 dropped)", sorted(phases["after"]))):
        if values:
            late = sum(1 for d in values if d > median + args.max_extra_ms)
            print(f"  {name}: {len(values)} lines, median {statistics.median(values):.3f} ms, "
                  f"p99 {percentile(values, 0.99):.3f} ms, max {values[-1]:.3f} ms, "
                  f"{late} beyond median + {args.max_extra_ms:g} ms")
    if len(control) < 100 or len(slow_phase) < 100:
        failures.append(f"too few odom POSE lines to judge: {len(control)} in the controls, "
                        f"{len(slow_phase)} in the slow phase (at least 100 each)")
    else:
        added = percentile(slow_phase, 0.99) - percentile(control, 0.99)
        print(f"delay the slow client added at p99 (slow phase minus the controls): {added:+.3f} ms "
              f"(allowed {args.max_extra_ms:g} ms)")
        if added > args.max_extra_ms:
            failures.append(f"the slow client delayed the others: p99 {percentile(slow_phase, 0.99):.3f} ms while "
                            f"it was connected and not reading, {percentile(control, 0.99):.3f} ms in the controls")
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
