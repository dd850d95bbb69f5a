#!/usr/bin/python3
"""scipy_convert.py — the per-line Python equivalent of gimbal-convert --batch.

The baseline of the speed comparison (bench/convert/run.sh): each line is read
with json.loads, turned into scipy.spatial.transform.Rotation from its input
kind, and written back with json.dumps with the same keys as gimbal-convert
(quat canonical (w, x, y, z), matrix rows, axis_angle, rotvec, euler with the
lock flag). scipy flags gimbal lock only by a warning, so the warning is
caught per line. Needs Debian's /usr/bin/python3 (scipy 1.10.1, whose as_quat
has no canonical form yet: it is made canonical here).

Usage: scipy_convert.py < input.jsonl > output.jsonl
"""
import json
import math
import sys
import warnings

import numpy as np
from scipy.spatial.transform import Rotation


def canonical(q):
    # (w, x, y, z) with w > 0, or the first non-zero of x, y, z positive.
    for c in q:
        if c != 0.0:
            return q if c > 0.0 else [-v for v in q]
    return q


def rotation_of(obj):
    if "euler" in obj:
        e = obj["euler"]
        return Rotation.from_euler(e["seq"], e["deg"], degrees=True), e["seq"]
    if "quat" in obj:
        w, x, y, z = obj["quat"]
        return Rotation.from_quat([x, y, z, w]), None
    if "matrix" in obj:
        return Rotation.from_matrix(obj["matrix"]), None
    if "axis_angle" in obj:
        a = np.asarray(obj["axis_angle"]["axis"], dtype=float)
        return Rotation.from_rotvec(a / np.linalg.norm(a) * math.radians(obj["axis_angle"]["deg"])), None
    if "rotvec" in obj:
        return Rotation.from_rotvec(obj["rotvec"]), None
    raise ValueError("no rotation given")


def convert(obj):
    rotation, input_seq = rotation_of(obj)
    seq = obj.get("to_seq") or input_seq or "XYZ"
    x, y, z, w = rotation.as_quat().tolist()
    rotvec = rotation.as_rotvec()
    angle = float(np.linalg.norm(rotvec))
    axis = (rotvec / angle).tolist() if angle > 0.0 else [1.0, 0.0, 0.0]
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        euler = rotation.as_euler(seq, degrees=True).tolist()
    return {
        "quat": canonical([w, x, y, z]),
        "matrix": rotation.as_matrix().tolist(),
        "axis_angle": {"axis": axis, "deg": math.degrees(angle)},
        "rotvec": rotvec.tolist(),
        "euler": {"seq": seq, "deg": euler, "gimbal_lock": any("Gimbal lock" in str(c.message) for c in caught)},
    }


def main():
    out = sys.stdout
    for number, line in enumerate(sys.stdin, start=1):
        try:
            result = convert(json.loads(line))
        except Exception as error:  # a bad line is answered, as gimbal-convert does
            result = {"error": "line %d: %s" % (number, error)}
        out.write(json.dumps(result))
        out.write("\n")


if __name__ == "__main__":
    main()
