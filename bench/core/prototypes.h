// prototypes.h — measured prototypes of changes recommended for the core.
//
// Each is the core function with one change, compiled in its own translation
// unit (prototypes.cpp) with the core's flags, so it is called the way the
// core is and the timing difference is the change alone. equivalence.cpp
// checks each against the core function it would replace. Nothing here is
// used outside the benchmark; the recommendations are in docs/performance.md.
#pragma once

#include "core/euler.h"

namespace gimbal::bench::proto {

// quatToEuler with the two final std::remainder calls (wrapAngleRad) replaced
// by one conditional ±2π: the angles leave the extraction in [−2π, 2π], so one
// step always suffices. The lock path is unchanged.
EulerAngles quatToEulerWrapOnce(const EulerSeq& seq, const Quat& unitQ);
// quatToEulerWrapOnce with the middle angle from one atan of a quotient
// instead of an atan2 of two square roots (see Method in prototypes.cpp).
EulerAngles quatToEulerAtanMiddle(const EulerSeq& seq, const Quat& unitQ);
// matrixToEuler = matrixToQuatReciprocal, then the quatToEuler prototype.
EulerAngles matrixToEulerWrapOnce(const EulerSeq& seq, const glm::dmat3& rotation);
EulerAngles matrixToEulerAtanMiddle(const EulerSeq& seq, const glm::dmat3& rotation);

// slerp taking sin Ω from the two chords it already has
// (sin Ω = ‖q1 − q0‖·‖q1 + q0‖ / 2) instead of calling sin: two sines instead
// of three (GCC already shares sin Ω between the core's two sinRatio calls),
// one division instead of two, the norms inline. Ω still from atan2.
Quat slerpOneSin(const Quat& q0, const Quat& q1, double t);
// As slerpOneSin, with Ω = 2·asin(‖q1 − q0‖/2) instead of the atan2: on the
// shorter arc the argument is at most √2/2, where asin is well conditioned,
// and glibc's asin costs a fraction of its atan2.
Quat slerpOneSinAsin(const Quat& q0, const Quat& q1, double t);

// matrixToQuat multiplying by 1/(4·largest) and by 1/‖q‖ instead of seven
// divisions.
Quat matrixToQuatReciprocal(const glm::dmat3& rotation);

}  // namespace gimbal::bench::proto
