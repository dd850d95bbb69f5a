#!/usr/bin/env python3
"""make_input.py — writes N lines of mixed gimbal-convert --batch input.

Every input kind in equal shares (euler in all 24 conventions, quat, matrix,
axis_angle, rotvec), a to_seq on a third of the lines, and one Euler line in
fifty placed exactly at gimbal lock, so both tools meet every path. Seeded:
the same N gives the same file. Standard library only.

Usage: make_input.py [N] > input.jsonl       (N defaults to 100000)
"""
import json
import math
import random
import sys

SEQUENCES = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]
SEQUENCES += [s.lower() for s in SEQUENCES]


def unit_quat(rng):
    q = [rng.gauss(0.0, 1.0) for _ in range(4)]
    n = math.sqrt(sum(c * c for c in q))
    return [c / n for c in q]


def quat_to_rows(q):
    w, x, y, z = q
    return [
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ]


def euler_line(rng):
    seq = rng.choice(SEQUENCES)
    deg = [rng.uniform(-180, 180), rng.uniform(-90, 90), rng.uniform(-180, 180)]
    if seq[0].lower() == seq[2].lower():
        deg[1] = rng.uniform(0, 180)
    if rng.random() < 0.1:
        # Exactly at the lock: ±90° for Tait–Bryan, 0° or 180° for proper.
        deg[1] = rng.choice([0.0, 180.0]) if seq[0].lower() == seq[2].lower() else rng.choice([-90.0, 90.0])
    return {"euler": {"seq": seq, "deg": deg}}


def line(rng, n):
    kind = n % 5
    if kind == 0:
        obj = euler_line(rng)
    elif kind == 1:
        obj = {"quat": unit_quat(rng)}
    elif kind == 2:
        obj = {"matrix": quat_to_rows(unit_quat(rng))}
    elif kind == 3:
        axis = [rng.uniform(-2, 2) for _ in range(3)]  # not unit: both tools normalise
        obj = {"axis_angle": {"axis": axis, "deg": rng.uniform(0, 180)}}
    else:
        q = unit_quat(rng)
        angle = rng.uniform(0, math.pi)
        s = math.sqrt(q[1] ** 2 + q[2] ** 2 + q[3] ** 2)
        obj = {"rotvec": [angle * c / s for c in q[1:]]}
    if rng.random() < 1 / 3:
        obj["to_seq"] = rng.choice(SEQUENCES)
    return json.dumps(obj)


def main():
    count = int(sys.argv[1]) if len(sys.argv) > 1 else 100000
    rng = random.Random(20240601)
    out = sys.stdout
    for n in range(count):
        out.write(line(rng, n))
        out.write("\n")


if __name__ == "__main__":
    main()
