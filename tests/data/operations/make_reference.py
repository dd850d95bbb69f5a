#!/usr/bin/python3
"""make_reference.py — writes reference.jsonl, the values from an independent
implementation that tests/cli/test_operations_reference.cpp checks
gimbal-convert's compose, apply and interp against.

The values come from scipy.spatial.transform.Rotation (scipy 1.10.1, Debian
12's python3-scipy, so run it with /usr/bin/python3):
- compose: Rotation products; scipy's p * q applies q first, so "A then B" is
  B * A and "B then A" is A * B; the angle between them is the magnitude of
  (B * A) * (A * B)⁻¹ as a rotation vector;
- apply: Rotation.apply;
- interp: scipy.spatial.transform.Slerp, which always takes the shorter arc;
  the long way round (shortest false, dot < 0) is A * from_rotvec(s · r) with
  r the rotation vector of A⁻¹ * B and s = t · (θ − 2π) / θ. scipy has no
  quaternion LERP or NLERP: they are written out here with numpy, on
  scipy's quaternions, after the same sign choice.
Quaternions are written (w, x, y, z); scipy stores (x, y, z, w).

Each line: {"case": what it is, "input": one gimbal-convert --batch line as an
object, "scipy": the values expected}. The cases are the lecture's worked
example (q0 = 90° about y, then q1 = −30° about x), keyframes 21° apart whose
quaternions have a negative dot (yaw 170° and yaw −169°) both ways round,
and seeded random ones over every input form and all 24 Euler sequences.
The output is the same on every run. The tests read the committed file; CI
has no scipy and never runs this script.

Usage: /usr/bin/python3 tests/data/operations/make_reference.py > tests/data/operations/reference.jsonl
"""
import json
import math
import random
import warnings

import numpy as np
from scipy.spatial.transform import Rotation, Slerp

SEQUENCES = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]
SEQUENCES += [s.lower() for s in SEQUENCES]
FORMS = ["euler", "quat", "matrix", "axis_angle", "rotvec"]


def wxyz(rotation):
    x, y, z, w = rotation.as_quat()
    return [float(w), float(x), float(y), float(z)]


def canonical(q):
    """gimbal-convert's printed sign: w ≥ 0; at w = 0 the first non-zero of x, y, z positive."""
    for c in q:
        if c != 0.0:
            return [float(v) for v in q] if c > 0 else [float(-v) for v in q]
    return [float(v) for v in q]


def from_wxyz(q):
    return Rotation.from_quat([q[1], q[2], q[3], q[0]])


def random_rotation(rng):
    q = [rng.gauss(0.0, 1.0) for _ in range(4)]
    n = math.sqrt(sum(c * c for c in q))
    return from_wxyz([c / n for c in q])


def operand(rotation, form, rng, sign=1.0):
    """The rotation as a batch operand in the given form; sign only matters for quat."""
    if form == "euler":
        seq = rng.choice(SEQUENCES)
        return {"euler": {"seq": seq, "deg": [float(a) for a in rotation.as_euler(seq, degrees=True)]}}
    if form == "quat":
        return {"quat": [sign * c for c in canonical(wxyz(rotation))]}
    if form == "matrix":
        return {"matrix": [[float(e) for e in row] for row in rotation.as_matrix()]}
    if form == "axis_angle":
        rotvec = rotation.as_rotvec()
        angle = float(np.linalg.norm(rotvec))
        return {"axis_angle": {"axis": [float(c / angle) for c in rotvec], "deg": math.degrees(angle)}}
    return {"rotvec": [float(c) for c in rotation.as_rotvec()]}


def rotation_of(op):
    """The rotation an operand stands for, and its quaternion as gimbal-convert uses it in interp:
    the sign given for quat, canonical otherwise."""
    kind, value = next(iter(op.items()))
    if kind == "euler":
        r = Rotation.from_euler(value["seq"], value["deg"], degrees=True)
    elif kind == "quat":
        n = math.sqrt(sum(c * c for c in value))
        return from_wxyz(value), [c / n for c in value]
    elif kind == "matrix":
        r = Rotation.from_matrix(value)
    elif kind == "axis_angle":
        r = Rotation.from_rotvec(math.radians(value["deg"]) * np.array(value["axis"]))
    else:
        r = Rotation.from_rotvec(value)
    return r, canonical(wxyz(r))


def euler_of(rotation, seq):
    """scipy's Euler angles in seq, and whether scipy found them at gimbal lock (it warns)."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        deg = rotation.as_euler(seq, degrees=True)
    return {"seq": seq, "deg": [float(a) for a in deg], "gimbal_lock": bool(caught)}


def conversion(rotation, seq):
    return {
        "quat": canonical(wxyz(rotation)),
        "matrix": [[float(e) for e in row] for row in rotation.as_matrix()],
        "rotvec": [float(c) for c in rotation.as_rotvec()],
        "euler": euler_of(rotation, seq),
    }


def compose_case(name, a, b, to_seq=None):
    line = {"compose": {"a": a, "b": b}}
    if to_seq:
        line["to_seq"] = to_seq
    ra, _ = rotation_of(a)
    rb, _ = rotation_of(b)
    # The default sequence: the first Euler operand's, else XYZ (docs/gimbal-convert.md).
    seq = to_seq or next((op["euler"]["seq"] for op in (a, b) if "euler" in op), "XYZ")
    a_then_b = rb * ra
    b_then_a = ra * rb
    between = float(np.linalg.norm((a_then_b * b_then_a.inv()).as_rotvec()))
    expected = {
        "a_then_b": conversion(a_then_b, seq),
        "b_then_a": conversion(b_then_a, seq),
        "angle_between_deg": math.degrees(between),
    }
    return {"case": name, "input": line, "scipy": expected}


def apply_case(name, rotation, vector):
    line = {"apply": {"rotation": rotation, "vector": vector}}
    r, _ = rotation_of(rotation)
    return {"case": name, "input": line, "scipy": {"rotated": [float(c) for c in r.apply(vector)]}}


def turned_deg(qa, q):
    """The rotation along the path from qa to unit q: twice their 4D angle, which is
    2·atan2(‖q − qa‖, ‖q + qa‖) (acos of the dot product loses digits near 0)."""
    return math.degrees(4.0 * math.atan2(float(np.linalg.norm(q - qa)), float(np.linalg.norm(q + qa))))


def interp_case(name, a, b, t, shortest):
    line = {"interp": {"a": a, "b": b, "t": t}}
    if not shortest:
        line["interp"]["shortest"] = False
    ra, qa = rotation_of(a)
    rb, qb = rotation_of(b)
    qa, qb = np.array(qa), np.array(qb)
    dot = float(np.dot(qa, qb))
    negated = shortest and dot < 0.0
    target = -qb if negated else qb
    delta = (ra.inv() * rb).as_rotvec()
    shorter = float(np.linalg.norm(delta))
    longer = 2.0 * math.pi - shorter
    long_way = dot < 0.0 and not shortest
    if long_way:
        slerp = ra * Rotation.from_rotvec(t * (shorter - 2.0 * math.pi) / shorter * delta)
    else:
        slerp = Slerp([0.0, 1.0], Rotation.concatenate([ra, rb]))([t])[0]
    lerp = (1.0 - t) * qa + t * target
    nlerp = lerp / np.linalg.norm(lerp)
    path = longer if long_way else shorter
    expected = {
        "dot": dot,
        "negated": negated,
        "arc_deg": {"shorter": math.degrees(shorter), "longer": math.degrees(longer), "path": math.degrees(path)},
        "lerp": {"quat": [float(c) for c in lerp], "norm": float(np.linalg.norm(lerp))},
        "nlerp": {"quat": [float(c) for c in nlerp], "turned_deg": turned_deg(qa, nlerp)},
        "slerp": {"rotation": canonical(wxyz(slerp)), "turned_deg": t * math.degrees(path)},
    }
    return {"case": name, "input": line, "scipy": expected}


def main():
    rng = random.Random(20240915)
    cases = []

    q0 = {"axis_angle": {"axis": [0.0, 1.0, 0.0], "deg": 90.0}}
    q1 = {"axis_angle": {"axis": [1.0, 0.0, 0.0], "deg": -30.0}}
    cases.append(compose_case("lecture: q0 = 90 deg about y, then q1 = -30 deg about x", q0, q1))
    cases.append(compose_case("lecture, written in zyx", q0, q1, "zyx"))
    for n in range(24):
        to_seq = SEQUENCES[n] if n % 3 else None
        a = operand(random_rotation(rng), rng.choice(FORMS), rng)
        b = operand(random_rotation(rng), rng.choice(FORMS), rng)
        cases.append(compose_case("compose, random %d" % n, a, b, to_seq))

    cases.append(apply_case("lecture: 90 deg about y takes x to -z", q0, [1.0, 0.0, 0.0]))
    cases.append(apply_case("the zero vector", q1, [0.0, 0.0, 0.0]))
    for n in range(20):
        scale = 10.0 ** rng.randint(-3, 6)
        vector = [scale * rng.uniform(-1.0, 1.0) for _ in range(3)]
        cases.append(apply_case("apply, random %d" % n, operand(random_rotation(rng), rng.choice(FORMS), rng), vector))

    yaw_a = {"axis_angle": {"axis": [0.0, 0.0, 1.0], "deg": 170.0}}
    yaw_b = {"axis_angle": {"axis": [0.0, 0.0, 1.0], "deg": -169.0}}
    for t in (0.25, 0.5, 1.0):
        for shortest in (True, False):
            way = "the shorter arc, 21 deg" if shortest else "as given, the long way, 339 deg"
            cases.append(interp_case("yaw 170 to -169 deg at t = %g, %s" % (t, way), yaw_a, yaw_b, t, shortest))
    for n in range(24):
        forms = ["quat", "quat"] if n % 2 else [rng.choice(FORMS), rng.choice(FORMS)]
        a = operand(random_rotation(rng), forms[0], rng, rng.choice([1.0, -1.0]))
        b = operand(random_rotation(rng), forms[1], rng, rng.choice([1.0, -1.0]))
        t = rng.choice([0.0, 1.0, rng.random()])
        cases.append(interp_case("interp, random %d" % n, a, b, t, n % 4 < 2))

    for case in cases:
        print(json.dumps(case, ensure_ascii=False))


if __name__ == "__main__":
    main()
