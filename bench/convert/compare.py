#!/usr/bin/python3
"""compare.py — checks that gimbal-convert and scipy_convert.py agree, line by line.

Quaternions are compared up to sign (both are canonical, but at w = 0 the two
tools may pick different representatives), matrices, axis-angle and rotation
vectors entry by entry, and the gimbal-lock flags. Euler angles are checked as
rotations: each tool's angles, recomposed by scipy, against the rotation
itself, so a difference says which tool is off (scipy 1.10 loses about 1e-8
rad in the middle angle at the lock, where ours is exact). Raw angles are
compared too, for information only (at the lock the tools may split the
free angle differently). Prints a summary; exits 1, and says so on its last
line, if the files differ in length or any line disagrees in its
quaternion, matrix, axis-angle, rotation vector, Euler angles as a rotation
or lock flag. Axis-angle and rotation vector at 180° compare up to the
axis's sign (u and −u are the same half turn).

Usage: compare.py OURS.jsonl SCIPY.jsonl
"""
import itertools
import json
import sys

import numpy as np
from scipy.spatial.transform import Rotation

TOLERANCE = 1e-9          # unit quantities and radians
ANGLE_TOLERANCE = 1e-7    # degrees
RECOMPOSED_TOLERANCE = 1e-7  # max matrix entry difference of recomposed Euler angles
RAW_ANGLE_TOLERANCE = 1e-5   # degrees; scipy's middle angle at the lock is off by ~1e-6


def wrapped_difference_deg(a, b):
    return abs((np.asarray(a) - np.asarray(b) + 180.0) % 360.0 - 180.0).max()


def main():
    ours_path, scipy_path = sys.argv[1], sys.argv[2]
    counts = dict(lines=0, errors=0, quat=0, matrix=0, axis_angle=0, rotvec=0, euler_rotation=0,
                  euler_angles=0, lock_flag=0, locked=0)
    worst = dict(quat=0.0, matrix=0.0, ours_euler=0.0, scipy_euler=0.0)
    bad = []
    with open(ours_path) as ours_file, open(scipy_path) as scipy_file:
        for number, (ours_line, scipy_line) in enumerate(itertools.zip_longest(ours_file, scipy_file), start=1):
            counts["lines"] += 1
            if ours_line is None or scipy_line is None:
                bad.append((number, "missing line", ours_line or "(none)", scipy_line or "(none)"))
                continue
            ours, theirs = json.loads(ours_line), json.loads(scipy_line)
            if "error" in ours or "error" in theirs:
                counts["errors"] += 1
                bad.append((number, "error", ours.get("error"), theirs.get("error")))
                continue
            q, p = np.array(ours["quat"]), np.array(theirs["quat"])
            dq = min(abs(q - p).max(), abs(q + p).max())
            worst["quat"] = max(worst["quat"], dq)
            counts["quat"] += dq <= TOLERANCE
            dm = abs(np.array(ours["matrix"]) - np.array(theirs["matrix"])).max()
            worst["matrix"] = max(worst["matrix"], dm)
            counts["matrix"] += dm <= TOLERANCE
            u, v = np.array(ours["axis_angle"]["axis"]), np.array(theirs["axis_angle"]["axis"])
            half_turn = abs(ours["axis_angle"]["deg"] - 180.0) <= ANGLE_TOLERANCE
            da = min(abs(u - v).max(), abs(u + v).max()) if half_turn else abs(u - v).max()
            axis_angle_ok = da <= TOLERANCE and abs(ours["axis_angle"]["deg"] - theirs["axis_angle"]["deg"]) <= ANGLE_TOLERANCE
            counts["axis_angle"] += axis_angle_ok
            r, s = np.array(ours["rotvec"]), np.array(theirs["rotvec"])
            dr = min(abs(r - s).max(), abs(r + s).max()) if half_turn else abs(r - s).max()
            rotvec_ok = dr <= TOLERANCE
            counts["rotvec"] += rotvec_ok
            e, f = ours["euler"], theirs["euler"]
            rotation = np.array(ours["matrix"])
            errors = [abs(Rotation.from_euler(x["seq"], x["deg"], degrees=True).as_matrix() - rotation).max()
                      for x in (e, f)]
            worst["ours_euler"] = max(worst["ours_euler"], errors[0])
            worst["scipy_euler"] = max(worst["scipy_euler"], errors[1])
            euler_ok = e["seq"] == f["seq"] and max(errors) <= RECOMPOSED_TOLERANCE
            counts["euler_rotation"] += euler_ok
            counts["euler_angles"] += wrapped_difference_deg(e["deg"], f["deg"]) <= RAW_ANGLE_TOLERANCE
            counts["lock_flag"] += e["gimbal_lock"] == f["gimbal_lock"]
            counts["locked"] += e["gimbal_lock"]
            if (dq > TOLERANCE or dm > TOLERANCE or not axis_angle_ok or not rotvec_ok or not euler_ok
                    or e["gimbal_lock"] != f["gimbal_lock"]):
                bad.append((number, "rotation", ours_line.strip(), scipy_line.strip()))

    n = counts["lines"] - counts["errors"]
    print("compared %d lines (%d with an error on either side)" % (counts["lines"], counts["errors"]))
    for key, label in [("quat", "quaternion, up to sign, within 1e-9"), ("matrix", "matrix within 1e-9"),
                       ("axis_angle", "axis-angle within 1e-9 / 1e-7 deg"), ("rotvec", "rotation vector within 1e-9"),
                       ("euler_rotation", "Euler angles recompose within 1e-7 (both)"),
                       ("euler_angles", "Euler angles as numbers within 1e-5 deg"),
                       ("lock_flag", "gimbal-lock flag equal")]:
        print("  %-44s %d / %d" % (label, counts[key], n))
    print("  lines at gimbal lock (ours): %d" % counts["locked"])
    print("  worst differences between the tools: quaternion %.2g, matrix %.2g"
          % (worst["quat"], worst["matrix"]))
    print("  worst recomposed Euler angles against the rotation: ours %.2g, scipy %.2g"
          % (worst["ours_euler"], worst["scipy_euler"]))
    for item in bad[:5]:
        print("  line %d disagrees (%s):\n    ours:  %s\n    scipy: %s" % item)
    if bad:
        print("FAILED: %d of %d lines disagree" % (len(bad), counts["lines"]))
        sys.exit(1)
    print("agreement: every line")


if __name__ == "__main__":
    main()
