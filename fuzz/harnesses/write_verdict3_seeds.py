#!/usr/bin/env python3
"""Writes the seed corpus of verdict3_agreement_fuzzer in the byte format of
grasp3_line_from_bytes.hpp: readable Text-mode seeds (byte 0x80, then the
line) and a few binary ones per number mode.

    python3 fuzz/harnesses/write_verdict3_seeds.py corpus/fuzz_seeds/verdict3_agreement
"""
import os
import struct
import sys

DENOMS = [1, 1, 1, 1, 1, 1, 1, 1, 2, 2, 2, 3, 3, 4, 5, 8]
DENOM_INDEX = {1: 0, 2: 8, 3: 11, 4: 13, 5: 14, 8: 15}


def small(n, d=1):
    assert -8 <= n <= 7
    return bytes([((n + 8) << 4) | DENOM_INDEX[d]])


def header(mode, edges=0, spelling=0):
    # mode: 0 raw, 1 small, 2 mixed, 3 scaled; edges = K (0: circular line)
    kind = 4 | ((edges - 1) << 3) if edges else 0
    return bytes([mode | kind | (spelling << 5)])


def text(line):
    return b"\x80" + line.encode()


# A triangle of contacts in z = 0 with normals to its centre, mu = 1; and the
# same contacts with 4-edge pyramids and with 1 edge (frictionless).
TRI = [((1, 1), (0, 1), (0, 1)), ((-1, 2), (7, 8), (0, 1)), ((-1, 2), (-7, 8), (0, 1))]
CIRC_SMALL = [(1, 1), (0, 1), (0, 1), (-1, 1), (0, 1), (0, 1),
              (-1, 2), (7, 8), (0, 1), (1, 2), (-7, 8), (0, 1),
              (-1, 2), (-7, 8), (0, 1), (1, 2), (7, 8), (0, 1), (1, 1)]
seeds = {
    "text_circular_triangle": text("1 0 0 -1 0 0  -1/2 7/8 0 1/2 -7/8 0  -1/2 -7/8 0 1/2 7/8 0  1"),
    "text_circular_spread": text("1 0 0 -1 0 0  0 1 0 0 -1 0  0 0 1 0 0 -1  0.5"),
    "text_circular_collinear": text("0 0 0 0 0 1  1 0 0 0 0 -1  2 0 0 0 1 0  3/2"),
    "text_edges4_pyramids": text(
        "edges 4  1 0 0 -1 1 1 -1 -1 1 -1 -1 -1 -1 1 -1"
        "  0 1 0 1 -1 1 -1 -1 1 -1 -1 -1 1 -1 -1"
        "  0 0 1 1 1 -1 -1 1 -1 -1 -1 -1 1 -1 -1"),
    "text_edges1_frictionless": text("edges 1  1 0 0 -1 0 0  -1/2 7/8 0 1/2 -7/8 0  -1/2 -7/8 0 1/2 7/8 0"),
    "text_edges2_not_pointed": text("edges 2  1 0 0 -1 0 0 1 0 0  0 1 0 0 -1 0 0 -1 1  0 0 1 0 0 -1 1 0 -1"),
    "text_numbers_every_form": text(
        "0x1.8p-1 -0X.8P3 1e-400  -1.5e-3 .5 5.  1120/6351 -2/4 007  +7 0x10 1e300  "
        "-1 1e-1074 2  0 0 -1  3/2"),
    "text_nan_refused": text("nan 0 0 -1 0 0  -1/2 7/8 0 1/2 -7/8 0  -1/2 -7/8 0 1/2 7/8 0  inf"),
    "text_huge_exponents": text("1e99999 0 0 -1 0 0  -1e99999 1 0 1 -1e-99999 0  0 -1 1e9999 0x1p-400000 1 0  1"),
    "small_circular_triangle": header(1) + b"\x35" + b"".join(small(n, d) for n, d in CIRC_SMALL),
    "small_edges2": header(1, edges=2) + b"\x35" + b"".join(
        small(n, d) for n, d in [(1, 1), (0, 1), (0, 1), (-1, 1), (1, 2), (0, 1), (-1, 1), (-1, 2), (1, 1),
                                 (-1, 2), (7, 8), (0, 1), (1, 2), (-7, 8), (1, 1), (1, 1), (-1, 1), (-1, 2),
                                 (-1, 2), (-7, 8), (0, 1), (1, 2), (7, 8), (-1, 1), (0, 1), (1, 1), (1, 1)]),
    "scaled_circular_big_small": header(3) + b"\x35" + struct.pack("<hh", 700, -900) + b"".join(
        small(n, d) for n, d in CIRC_SMALL),
    "scaled_edges1_tiny": header(3, edges=1) + b"\x35" + struct.pack("<hh", -1050, 1000) + b"".join(
        small(n, d) for n, d in [(1, 1), (0, 1), (0, 1), (-1, 1), (0, 1), (0, 1),
                                 (-1, 2), (7, 8), (0, 1), (1, 2), (-7, 8), (0, 1),
                                 (-1, 2), (-7, 8), (0, 1), (1, 2), (7, 8), (0, 1)]),
    "raw_circular_doubles": header(0, spelling=3) + b"\x35" + b"".join(
        struct.pack("<d", x) for x in [1.0, 0.1, -0.0, -1.0, 0.3, 1e-310, -0.5, 0.875, 2.0**-60, 0.5, -0.875,
                                       1e300, -0.5, -0.875, 0.0, 0.5, 0.875, 5e-324, 1.0]),
    # Mixed: every tag once, then small fractions.
    "mixed_every_tag": header(2, spelling=1) + b"\x35" + b"".join([
        b"\x00" + small(1), b"\x01" + struct.pack("<d", 0.1), b"\x02" + struct.pack("<H", 1074 + 600),
        b"\x03" + small(-1) + b"\x05", b"\x04" + b"\x07" + struct.pack("<h", -1500),
        b"\x05" + b"\x18" + struct.pack("<h", 4000), b"\x07" + small(-3, 8), b"\x07" + small(1, 3),
        b"\x0a" + struct.pack("<H", 1074 - 1000), b"\x00" + small(1, 2), b"\x00" + small(-7, 8),
        b"\x00" + small(0), b"\x00" + small(-1, 2), b"\x00" + small(-7, 8), b"\x00" + small(0),
        b"\x00" + small(1, 2), b"\x00" + small(7, 8), b"\x00" + small(0), b"\x07" + small(1)]),
    "mixed_refused_token": header(2) + b"\x35" + b"\x06\x03" + b"".join(b"\x00" + small(n, d) for n, d in CIRC_SMALL[1:]),
}

out = sys.argv[1]
os.makedirs(out, exist_ok=True)
for name, data in seeds.items():
    with open(os.path.join(out, name), "wb") as f:
        f.write(data)
print(f"wrote {len(seeds)} seeds to {out}")
