// interpolation.h — interpolating between two orientations.
//
// All of these take the same two keyframes (DESIGN.md):
// - quatLerp: (1 − t)·q0 + t·q1, the lecture's formula, not normalised and not
//   sign-corrected, so it shows the shrink of the 4-vector;
// - nlerp: the same along the shorter arc, then normalised;
// - slerp: along the shorter arc at constant angular speed, with exact ends,
//   and stable when q0 and q1 are nearly equal.
// Euler-LERP lives in euler.h and matrix LERP in matrix.h.
// Depends on GLM only.
#pragma once

#include "core/quaternion.h"

namespace gimbal {

Quat quatLerp(const Quat& q0, const Quat& q1, double t);
Quat nlerp(const Quat& q0, const Quat& q1, double t);
Quat slerp(const Quat& q0, const Quat& q1, double t);

}  // namespace gimbal
