#!/usr/bin/env python3
"""A minimal linelocd client (protocol v1, DESIGN.md section 5), Python 3 standard library only.

Connects to the daemon's UNIX socket, reads its VERSION line, asks for the pose stream (`watch`) and
prints each POSE as it arrives. Angles on the wire are radians; this prints degrees.

    python3 docs/python_client.py [--socket /run/lineloc/lineloc.sock] [-n COUNT]
"""
import argparse
import json
import math
import os
import socket
import sys


def lines(sock):
    """Yields the server's lines, one JSON object each."""
    buffer = b""
    while True:
        chunk = sock.recv(65536)
        if not chunk:
            return
        buffer += chunk
        while b"\n" in buffer:
            line, buffer = buffer.split(b"\n", 1)
            yield json.loads(line)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--socket", default=os.environ.get("LINELOC_SOCKET", "/run/lineloc/lineloc.sock"))
    parser.add_argument("-n", "--count", type=int, default=0, help="stop after COUNT poses (0: never)")
    args = parser.parse_args()

    sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    try:
        sock.connect(args.socket)
    except OSError as e:
        sys.exit(f"cannot connect to linelocd at {args.socket}: {e.strerror} (is the daemon running?)")
    stream = lines(sock)
    version = next(stream)
    if version.get("class") != "VERSION" or version.get("proto_major") != 1:
        sys.exit(f"not a protocol 1 server: {version}")
    print(f"linelocd {version['release']}, protocol {version['proto_major']}.{version['proto_minor']}")

    sock.sendall(json.dumps({"cmd": "watch", "enable": True}).encode() + b"\n")
    printed = 0
    for message in stream:
        if message["class"] == "ERROR":  # e.g. a bad request; the connection stays open
            print("linelocd:", message["message"], file=sys.stderr)
            continue
        if message["class"] != "POSE":
            continue
        cov = message["cov"]
        print(
            f"{message['seq']:8d} x {message['x']:9.3f} y {message['y']:9.3f} "
            f"theta {math.degrees(message['theta']):7.2f} deg  "
            f"sigma {math.sqrt(max(cov[0], 0)) * 100:.1f}/{math.sqrt(max(cov[4], 0)) * 100:.1f} cm  "
            f"{message['source']}{'  converged' if message['converged'] else ''}",
            flush=True,
        )
        printed += 1
        if args.count and printed >= args.count:
            return
    sys.exit("linelocd closed the connection")


if __name__ == "__main__":
    main()
