// interpolation.h — interpolating between two orientations.
//
// All of these take the same two keyframes (DESIGN.md):
// - quatLerp: (1 − t)·q0 + t·q1, the lecture's formula, not normalised and not
//   sign-corrected, so it shows the shrink of the 4-vector;
// - nlerp: the same along the shorter arc, then normalised;
// - slerp: along the shorter arc at constant angular speed, with exact ends,
//   and stable when q0 and q1 are nearly equal.
// q1 and −q1 are the same rotation but lie at opposite ends of the 4-sphere:
// going to q1 turns by 2·arcAngle(q0, q1), going to −q1 by 2π minus that. The
// shorter arc goes to whichever of the two has dot(q0, ·) ≥ 0
// (shorterArcTarget); Arc::AsGiven goes to q1 as it is, the longer arc when
// dot(q0, q1) < 0, to show what the sign test is for.
// Euler-LERP lives in euler.h and matrix LERP in matrix.h.
// Depends on GLM only.
#pragma once

#include "core/quaternion.h"

namespace gimbal {

enum class Arc {
    Shorter,  // to q1 or −q1, whichever is nearer q0: at most π of rotation
    AsGiven,  // to q1 as given: more than π of rotation when dot(q0, q1) < 0
};

// Below this ‖q0 + q1‖ the keyframes count as opposite (q1 ≈ −q0): the same
// rotation, but every great circle through them is as short as any other, so
// an AsGiven interpolation between them has no one path. Above it, SLERP's
// weights, which grow as 1/‖q0 + q1‖, lose at most about 1e-10 to round-off.
inline constexpr double kOppositeKeyframeChord = 1e-6;

// q1, or −q1 when dot(q0, q1) < 0: the end of the shorter arc from q0.
Quat shorterArcTarget(const Quat& q0, const Quat& q1);

// The angle in [0, π] between unit q0 and q1 as 4-vectors; the rotation along
// the great arc between them turns by twice it. Well conditioned everywhere,
// also for nearly equal and for nearly opposite inputs (acos(dot) is not).
double arcAngle(const Quat& q0, const Quat& q1);

// The lecture's formula as it stands with Arc::AsGiven; with Arc::Shorter
// towards shorterArcTarget(q0, q1). Either way not normalised: for unit
// keyframes an angle Ω apart (arcAngle), ‖q_t‖² = 1 − 2t(1 − t)(1 − cos Ω).
Quat quatLerp(const Quat& q0, const Quat& q1, double t, Arc arc = Arc::AsGiven);
// With Arc::AsGiven, q1 must not be opposite q0 (kOppositeKeyframeChord).
Quat nlerp(const Quat& q0, const Quat& q1, double t, Arc arc = Arc::Shorter);
Quat slerp(const Quat& q0, const Quat& q1, double t, Arc arc = Arc::Shorter);

// How far a path from unit q0 has turned when it stands at q (any non-zero
// length; its direction counts): 2·arcAngle(q0, q/‖q‖), in [0, 2π]. Past π
// the path has gone more than half a turn, as the long way round does; the
// rotation between the two is 2π minus that.
double turnedAngle(const Quat& q0, const Quat& q);

}  // namespace gimbal
