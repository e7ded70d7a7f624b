#!/usr/bin/env python3
"""Writes a seeded CSV table of ROWS x COLS doubles (t first) in shortest round-trip text,
the input of bench/csv-io.sh.  usage: make-csv.py ROWS COLS"""
import random
import sys

rows, cols = int(sys.argv[1]), int(sys.argv[2])
rng = random.Random(12345)


def shortest(v):
    # repr is the shortest round-trip text; rig (fmt) writes integers without ".0"
    s = repr(v)
    return s[:-2] if s.endswith(".0") else s


out = sys.stdout
out.write(",".join(["t"] + [f"c{i}" for i in range(1, cols)]) + "\n")
for r in range(rows):
    vals = [shortest(r * 0.001)] + [shortest(rng.uniform(-10, 10)) for _ in range(cols - 1)]
    out.write(",".join(vals) + "\n")
