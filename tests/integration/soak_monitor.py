#!/usr/bin/env python3
"""Issue 5, acceptance 6: watches a linelocd soak run and judges it.

Every PERIOD seconds it reads the daemon's resident set size from /proc/PID/status (VmRSS, measured from
outside, so the daemon cannot misreport it) and its scan count from a STATUS request on the socket, until the
process exits. Then: RSS growth after warm-up = the median RSS over the last loop of the replayed session
against the median over the first loop that starts after the warm-up (maps, caches and pools filling up);
the maximum is reported beside it. Prints the samples' table to --csv for a plot.
Exit 0 when the growth is within --max-growth, 1 otherwise (2: the run could not be watched)."""
import argparse
import json
import os
import socket
import statistics
import sys
import time


def rss_kb(pid):
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1])
    except OSError:
        return None
    return None


def status_scans(path):
    try:
        with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as s:
            s.settimeout(2.0)
            s.connect(path)
            f = s.makefile("rwb")
            f.readline()  # VERSION
            f.write(b'{"cmd":"status"}\n')
            f.flush()
            for _ in range(1000):  # a watch would interleave POSEs; this connection does not watch
                line = f.readline()
                if not line:
                    return None
                m = json.loads(line)
                if m.get("class") == "STATUS":
                    return m
    except (OSError, ValueError):
        return None
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("pid", type=int)
    ap.add_argument("socket")
    ap.add_argument("--scans", type=int, required=True, help="scans the run will localize")
    ap.add_argument("--warmup", type=int, default=100, help="scans before RSS is compared (default 100)")
    ap.add_argument("--loop-scans", type=int, required=True, help="scans per loop of the replayed session")
    ap.add_argument("--period", type=float, default=0.5)
    ap.add_argument("--max-growth", type=float, default=0.05)
    ap.add_argument("--csv", help="write t_s,scans,rss_kb here")
    a = ap.parse_args()

    samples = []  # (t, scans, rss)
    last = None
    t0 = time.monotonic()
    next_report = 0
    while True:
        rss = rss_kb(a.pid)
        if rss is None:
            break  # exited
        st = status_scans(a.socket)
        if st is not None:
            last = st
            samples.append((time.monotonic() - t0, st.get("scans", 0), rss))
            if st.get("scans", 0) >= next_report:
                print(f"soak: {st.get('scans', 0)} scans, RSS {rss / 1024:.1f} MiB", flush=True)
                next_report += max(1, a.scans // 10)
        time.sleep(a.period)
    if a.csv:
        with open(a.csv, "w") as f:
            f.write("t_s,scans,rss_kb\n")
            for t, n, r in samples:
                f.write(f"{t:.2f},{n},{r}\n")
    if not samples:
        print("soak: no STATUS answered before the daemon exited", file=sys.stderr)
        return 2
    # Loops against loops: the session is played over and over, and RSS rises and falls within a loop (a
    # whole-map recovery search's temporaries at the same scans each time), so the first loop after the
    # warm-up is compared with the last one, each by its median, which see the same phases.
    seen = samples[-1][1]
    loop_of = lambda n: n // a.loop_scans
    first = -(-a.warmup // a.loop_scans)  # the first loop that starts after the warm-up
    last = loop_of(seen)
    if last <= first:
        print(f"soak: too few loops after the warm-up to judge (last scan count {seen} of {a.scans}, "
              f"{a.loop_scans} per loop, warm-up {a.warmup})", file=sys.stderr)
        return 2
    early = [r for _, n, r in samples if loop_of(n) == first]
    late = [r for _, n, r in samples if loop_of(n) == last]
    if len(late) < 3:  # the daemon may have exited early in its last loop: take the one before
        last -= 1
        late = [r for _, n, r in samples if loop_of(n) == last]
    if last <= first or not early or not late:
        print(f"soak: too few samples to compare loops {first} and {last}", file=sys.stderr)
        return 2
    base, end = statistics.median(early), statistics.median(late)
    peak = max(r for _, n, r in samples if n >= a.warmup)
    growth = (end - base) / base
    print(f"soak: RSS median over loop {first} (scans {first * a.loop_scans}-{(first + 1) * a.loop_scans - 1}) "
          f"{base / 1024:.1f} MiB, over loop {last} {end / 1024:.1f} MiB: growth {100 * growth:+.2f}% (limit "
          f"{100 * a.max_growth:.0f}%); peak {peak / 1024:.1f} MiB ({100 * (peak - base) / base:+.2f}%); "
          f"{len(samples)} samples over {samples[-1][0]:.0f} s")
    return 0 if growth <= a.max_growth else 1


if __name__ == "__main__":
    sys.exit(main())
