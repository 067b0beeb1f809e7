#!/usr/bin/env python3
"""Protocol v1.1 against a RUNNING linelocd: a watcher that asks for particles and grid gets a PARTICLES line
(at most the asked-for samples, weights summing to 1) and a GRID line (an 8-bit grayscale PNG of at most
256 x 256 whose size matches the message), while a v1.0 watcher on the same daemon gets neither. VERSION must
say proto_minor 1. Exit 0 when all holds, 1 otherwise, 2 when no daemon answers. Standard library only.

    python3 tests/integration/live_view_check.py /run/lineloc/lineloc.sock [--particles 300] [--timeout 45]
"""
import argparse
import base64
import json
import math
import socket
import struct
import sys
import time


def connect(path):
    s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    s.connect(path)
    return s, s.makefile("rb")


def png_header(data):
    """(width, height, bit depth, colour type) from a PNG's IHDR chunk; raises ValueError when it is no PNG."""
    if data[:8] != b"\x89PNG\r\n\x1a\n" or data[12:16] != b"IHDR":
        raise ValueError("not a PNG (signature or IHDR missing)")
    width, height, depth, colour = struct.unpack(">IIBB", data[16:26])
    return width, height, depth, colour


def check_particles(m, asked):
    n = len(m["x"])
    problems = []
    if not all(len(m[k]) == n for k in ("y", "theta", "w")):
        problems.append("x, y, theta, w differ in length")
    if n > asked:
        problems.append(f"{n} samples, more than the {asked} asked for")
    if n > m["total"]:
        problems.append(f"{n} samples of a filter of {m['total']}")
    if n > 0 and abs(sum(m["w"]) - 1) > 1e-6:
        problems.append(f"weights sum to {sum(m['w'])}")
    return problems


def check_grid(m):
    problems = []
    png = base64.b64decode(m["png"], validate=True)
    width, height, depth, colour = png_header(png)
    if (width, height) != (m["width"], m["height"]):
        problems.append(f"PNG is {width} x {height}, the message says {m['width']} x {m['height']}")
    if width > 256 or height > 256:
        problems.append(f"{width} x {height} is larger than 256 x 256")
    if (depth, colour) != (8, 0):
        problems.append(f"PNG bit depth {depth}, colour type {colour}: not 8-bit grayscale")
    ox, oy = m["origin"]
    # The robot sits inside the image: origin is its top-left corner in the robot frame.
    if not (ox < 0 < ox + width * m["cell"] and oy - height * m["cell"] < 0 < oy):
        problems.append(f"the robot (0, 0) is outside the image (origin {ox}, {oy}, cell {m['cell']})")
    for key in ("x", "y", "theta"):
        if not math.isfinite(m["pose"][key]):
            problems.append(f"pose {key} is not finite")
    return problems, len(png)


def main():
    parser = argparse.ArgumentParser(description="check PARTICLES and GRID of a running linelocd")
    parser.add_argument("socket")
    parser.add_argument("--particles", type=int, default=300)
    parser.add_argument("--timeout", type=float, default=45.0)
    args = parser.parse_args()
    try:
        live, live_file = connect(args.socket)
        plain, plain_file = connect(args.socket)
    except OSError as e:
        print(f"live_view_check: cannot connect to {args.socket}: {e}", file=sys.stderr)
        return 2
    failures = []
    for f in (live_file, plain_file):
        version = json.loads(f.readline())
        if version.get("class") != "VERSION" or version.get("proto_minor") != 1:
            failures.append(f"first line is not a VERSION with proto_minor 1: {version}")
    live.sendall(json.dumps({"cmd": "watch", "enable": True, "particles": args.particles, "grid": True}).encode()
                 + b"\n")
    plain.sendall(b'{"cmd":"watch","enable":true}\n')

    deadline = time.monotonic() + args.timeout
    live.settimeout(args.timeout)
    particles = grid = None
    poses = 0
    while (particles is None or grid is None) and time.monotonic() < deadline:
        line = live_file.readline()
        if not line:
            failures.append("the daemon closed the live watcher's connection")
            break
        m = json.loads(line)
        if m["class"] == "PARTICLES" and len(m["x"]) > 0 and particles is None:
            particles = m
            problems = check_particles(m, args.particles)
            failures += [f"PARTICLES: {p}" for p in problems]
            print(f"PARTICLES scan {m['scan']}: {len(m['x'])} samples of {m['total']}, "
                  f"{len(line)} bytes{'' if not problems else ' (BAD)'}")
        elif m["class"] == "GRID" and grid is None:
            grid = m
            problems, png_bytes = check_grid(m)
            failures += [f"GRID: {p}" for p in problems]
            print(f"GRID scan {m['scan']}: {m['width']} x {m['height']} px of {m['cell']:.2f} m, PNG {png_bytes} "
                  f"bytes, origin {m['origin']}{'' if not problems else ' (BAD)'}")
        elif m["class"] == "POSE":
            poses += 1
        elif m["class"] == "ERROR":
            failures.append(f"ERROR to the live watcher: {m['message']}")
    if particles is None:
        failures.append(f"no PARTICLES with samples within {args.timeout} s")
    if grid is None:
        failures.append(f"no GRID within {args.timeout} s")
    print(f"the live watcher also got {poses} POSE lines")

    # The v1.0 watcher has been watching all along: only POSE lines (and its STATUS reply) for it.
    plain.sendall(b'{"cmd":"status"}\n')
    plain.settimeout(10)
    plain_poses = 0
    while True:
        m = json.loads(plain_file.readline())
        if m["class"] in ("PARTICLES", "GRID"):
            failures.append(f"the v1.0 watcher got a {m['class']} line")
        if m["class"] == "POSE":
            plain_poses += 1
        if m["class"] == "STATUS":
            break
    print(f"the v1.0 watcher got {plain_poses} POSE lines and no PARTICLES or GRID")
    for f in failures:
        print(f"live_view_check: {f}", file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
