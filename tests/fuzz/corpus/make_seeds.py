#!/usr/bin/env python3
"""Writes the fuzzers' seed corpora (tests/fuzz/corpus/<fuzzer>/): a few valid inputs each, so libFuzzer
starts from well-formed replies and frames instead of discovering the framing itself. Rerun after a
protocol change: python3 tests/fuzz/corpus/make_seeds.py"""
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def reply(status, *words):
    """A Biclops reply: [status][checksum][words big-endian]; all bytes sum to 0 mod 256."""
    body = b"".join(struct.pack(">H", w) for w in words)
    return bytes([status, (0x100 - (status + sum(body)) % 256) % 256]) + body


# biclops_reply_fuzz: byte 0 plans the expected word counts (plan % 3 first, then 2-bit fields), the rest
# is the serial line.
biclops = {
    "noop_twice": bytes([0]) + reply(0) + reply(0),
    "version_2_words": bytes([2]) + reply(0, 0x0102, 0x0304),
    "position_1_word": bytes([1]) + reply(0, 0x0005),
    "error_status": bytes([0]) + reply(0x02) + reply(0x09),
    "garbage_then_reply": bytes([2]) + bytes([0x55, 0xAA, 0x07]) + reply(0, 0xFFFF, 0x8000),
    "mixed_sequence": bytes([0x26]) + reply(0, 0x0001, 0xFFFE) + reply(0, 0x1234) + reply(0, 0, 7) + reply(0),
}


def layout(frame_id, left, right):
    return struct.pack("<I", frame_id) + bytes([left, right])


def field(offset, nbytes, big=False, signed=False):
    return offset | ((nbytes - 1) << 3) | (0x20 if big else 0) | (0x40 if signed else 0)


def frame(can_id, data):
    """A 16-byte struct can_frame image (little-endian can_id, len, 3 pad bytes, 8 data bytes)."""
    return struct.pack("<IB3x", can_id, len(data)) + data.ljust(8, b"\0")


def ticks(fmt, left, right):
    return struct.pack(fmt, left, right)


CAN_ERR_FLAG, CAN_ERR_BUSOFF, CAN_ERR_CRTL, CAN_RTR_FLAG, CAN_EFF_FLAG = 0x20000000, 0x40, 0x04, 0x40000000, 0x80000000
le32 = layout(0x181, field(0, 4), field(4, 4))
be16s = layout(0x200, field(0, 2, big=True, signed=True), field(2, 2, big=True, signed=True))
can = {
    "le32_forward": le32 + b"".join(frame(0x181, ticks("<II", 100 * i, 101 * i)) for i in range(4)),
    "le32_wrap": le32 + frame(0x181, ticks("<II", 0xFFFFFF00, 0xFFFFFFF0)) + frame(0x181, ticks("<II", 0x40, 0x10)),
    "be16_signed_reverse": be16s + b"".join(frame(0x200, ticks(">hh", -50 * i, -48 * i)) for i in range(4)),
    "error_frames": le32 + frame(CAN_ERR_FLAG | CAN_ERR_BUSOFF, b"")
    + frame(CAN_ERR_FLAG | CAN_ERR_CRTL, bytes([0, 0x04, 0, 0, 0, 0, 0, 0]))
    + frame(0x181, ticks("<II", 1, 2)),
    "other_ids_remote_short": le32 + frame(0x182, ticks("<II", 5, 5)) + frame(0x181 | CAN_RTR_FLAG, b"")
    + frame(0x181, b"\1\2\3") + frame(0x181, ticks("<II", 9, 9)),
    "extended_id": layout(CAN_EFF_FLAG | 0x18FF0010, field(1, 3, big=True), field(5, 3, big=True))
    + frame(CAN_EFF_FLAG | 0x18FF0010, bytes(8)) + frame(CAN_EFF_FLAG | 0x18FF0010, bytes([0, 0, 1, 2, 0, 0, 3, 4])),
}

# protocol_request_fuzz: byte 0 sets the line limit ((b % 64 + 1) * 16) and the chunk size (b // 64 + 1); the
# rest is what a client sends.
LIMIT_4K_CHUNK_1, LIMIT_1K_CHUNK_3, LIMIT_64_CHUNK_2 = 63, 128 + 63, 64 + 3
protocol = {
    "every_command": bytes([LIMIT_1K_CHUNK_3]) + b'{"cmd":"watch","enable":true}\n{"cmd":"poll"}\n{"cmd":"status"}\n'
    b'{"cmd":"set_pose","x":1.5,"y":-2,"theta":0.3,"sigma_xy":0.5,"sigma_theta":0.1}\n{"cmd":"global"}\n',
    "set_pose_bad": bytes([LIMIT_1K_CHUNK_3]) + b'{"cmd":"set_pose","x":NaN,"y":"2"}\n{"cmd":"set_pose","x":1,"y":2,'
    b'"sigma_xy":-1}\n{"cmd":"set_pose","x":1e999,"y":0}\n',
    "overlong_then_poll": bytes([LIMIT_64_CHUNK_2]) + b"x" * 200 + b'\n{"cmd":"poll"}\n',
    "garbage": bytes([LIMIT_4K_CHUNK_1]) + bytes(range(256)) + b"\n\xff\xfe{\n[1,2]\n\"poll\"\n",
    "extra_keys_crlf": bytes([LIMIT_1K_CHUNK_3]) + b'{"cmd":"watch","enable":false,"v":[{"a":null}]}\r\n{"cmd":7}\n',
}

for name, seeds in (("biclops_reply_fuzz", biclops), ("can_decoder_fuzz", can), ("protocol_request_fuzz", protocol)):
    os.makedirs(os.path.join(HERE, name), exist_ok=True)
    for seed, data in seeds.items():
        with open(os.path.join(HERE, name, seed), "wb") as f:
            f.write(data)
