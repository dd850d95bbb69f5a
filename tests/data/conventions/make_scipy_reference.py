#!/usr/bin/python3
"""make_scipy_reference.py — writes scipy_reference.jsonl, the values from an
independent implementation that tests/core/test_conventions_reference.cpp
checks core/conventions.h's scipy form (Tool::Scipy) against.

The values come from scipy.spatial.transform.Rotation (scipy 1.10.1, Debian
12's python3-scipy, so run it with /usr/bin/python3), radians throughout:
- "as_euler": a seeded random rotation given as scipy's quaternion
  (x, y, z, w), and Rotation.as_euler(seq) for all 24 sequences (uppercase
  intrinsic, lowercase extrinsic), with whether scipy warned of gimbal lock;
- "from_euler": random angles in one sequence and Rotation.from_euler(seq,
  angles).as_quat();
- "near_lock": rotations whose middle angle is 1e-3, 1e-6 or 0 rad from the
  lock, as_euler in that sequence (at the lock scipy sets the third angle to
  0 and warns, as gimbal-convert does).
Each line: {"case", "kind", "quat_xyzw", "seq", "angles_rad", "gimbal_lock"}.
The output is the same on every run. The tests read the committed file; CI
has no scipy and never runs this script.

Usage: /usr/bin/python3 tests/data/conventions/make_scipy_reference.py > tests/data/conventions/scipy_reference.jsonl
"""
import json
import math
import random
import warnings

from scipy.spatial.transform import Rotation

SEQUENCES = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]
SEQUENCES += [s.lower() for s in SEQUENCES]


def random_quat(rng):
    q = [rng.gauss(0.0, 1.0) for _ in range(4)]
    n = math.sqrt(sum(c * c for c in q))
    return [c / n for c in q]


def as_euler(rotation, seq):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        angles = rotation.as_euler(seq)
    return [float(a) for a in angles], bool(caught)


def euler_case(name, kind, rotation, seq):
    angles, lock = as_euler(rotation, seq)
    return {"case": name, "kind": kind, "quat_xyzw": [float(c) for c in rotation.as_quat()], "seq": seq,
            "angles_rad": angles, "gimbal_lock": lock}


def main():
    rng = random.Random(20261224)
    cases = []
    for n in range(40):
        rotation = Rotation.from_quat(random_quat(rng))
        for seq in SEQUENCES:
            cases.append(euler_case("random %d, %s" % (n, seq), "as_euler", rotation, seq))
    for n in range(96):
        seq = SEQUENCES[n % 24]
        angles = [rng.uniform(-math.pi, math.pi) for _ in range(3)]
        rotation = Rotation.from_euler(seq, angles)
        cases.append({"case": "from_euler %d, %s" % (n, seq), "kind": "from_euler",
                      "quat_xyzw": [float(c) for c in rotation.as_quat()], "seq": seq, "angles_rad": angles,
                      "gimbal_lock": False})
    for seq in SEQUENCES:
        proper = seq[0].lower() == seq[2].lower()
        for offset in (1e-3, 1e-6, 0.0):
            for lock in ((0.0, math.pi) if proper else (math.pi / 2, -math.pi / 2)):
                middle = lock + offset if lock < 1.0 else lock - offset  # from inside the range
                angles = [rng.uniform(-3.0, 3.0), middle, rng.uniform(-3.0, 3.0)]
                rotation = Rotation.from_euler(seq, angles)
                cases.append(euler_case("near lock %g, %s, middle %.17g" % (offset, seq, middle), "near_lock",
                                        rotation, seq))
    for case in cases:
        print(json.dumps(case))


if __name__ == "__main__":
    main()
