#!/usr/bin/env python3
# The pyserial peer of bench-link-roundtrip: the same binary exchange with the emulated main
# board, framed here from doc/design.md's wire schema (header, CRC-32C, COBS, 0x00): HELLO once,
# then N pings of 4 bytes, each to its pong; the same count, warm-up and percentiles.
# Usage: link_roundtrip.py PORT N SCHEMA_VERSION SCHEMA_HASH  (the hash as bus-send identity prints it)
import struct
import sys
import time

import serial

port, n = sys.argv[1], int(sys.argv[2])
schema_version, schema_hash = int(sys.argv[3]), int(sys.argv[4], 16)

# CRC-32C, reflected polynomial 0x82F63B78, by table
TABLE = []
for b in range(256):
    c = b
    for _ in range(8):
        c = (c >> 1) ^ 0x82F63B78 if c & 1 else c >> 1
    TABLE.append(c)


def crc32c(data):
    c = 0xFFFFFFFF
    for b in data:
        c = TABLE[(c ^ b) & 0xFF] ^ (c >> 8)
    return c ^ 0xFFFFFFFF


def cobs(data):
    out, block = bytearray(), bytearray()
    for b in data:
        if b == 0:
            out += bytes([len(block) + 1]) + block
            block = bytearray()
        else:
            block.append(b)
            if len(block) == 254:
                out += b"\xff" + block
                block = bytearray()
    return bytes(out + bytes([len(block) + 1]) + block)


def uncobs(data):
    out, i = bytearray(), 0
    while i < len(data):
        code = data[i]
        out += data[i + 1:i + code]
        i += code
        if code < 255 and i < len(data):
            out.append(0)
    return bytes(out)


MAIN, HOST = 0x00, 0x01
HELLO, PING, PONG = 0x01, 0x02, 0x03


def frame(session, seq, msg, payload, flags=1):
    body = struct.pack("<BBHHBBBB", 1, flags, session, seq, MAIN, HOST, msg, len(payload)) + payload
    return cobs(body + struct.pack("<I", crc32c(body))) + b"\x00"


def receive(link):
    # the next good frame for the host: (msg, payload)
    while True:
        raw = link.read_until(b"\x00")
        if not raw.endswith(b"\x00"):
            sys.exit("no answer from the main board")
        f = uncobs(raw[:-1])
        if len(f) < 14 or struct.unpack("<I", f[-4:])[0] != crc32c(f[:-4]):
            continue
        _, _, _, _, dst, src, msg, length = struct.unpack("<BBHHBBBB", f[:10])
        if dst == HOST and src == MAIN:
            return msg, f[10:10 + length]


link = serial.Serial(port, 115200, timeout=1)
link.reset_input_buffer()
session = 0x3A5C
link.write(frame(session, 0, HELLO, struct.pack("<HIHHH", schema_version, schema_hash, session, 0, 1), flags=0))
while True:
    msg, payload = receive(link)
    if msg == HELLO and struct.unpack("<HIHHH", payload)[3] == session:
        break
us = []
stamp = b"\x01\x02\x03\x04"
for i in range(n + 100):
    t0 = time.perf_counter()
    link.write(frame(session, i + 1, PING, stamp))
    while True:
        msg, payload = receive(link)
        if msg == PONG:
            break
    t1 = time.perf_counter()
    if payload != stamp:
        sys.exit("the pong did not echo the ping")
    if i >= 100:
        us.append((t1 - t0) * 1e6)
us.sort()
at = lambda q: us[int(q * (len(us) - 1))]
print(f"{n} {at(0.5):.1f} {at(0.99):.1f} {us[-1]:.1f}")
