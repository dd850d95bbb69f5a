#include "core/interpolation.h"

#include <cmath>

namespace gimbal {

namespace {

// sin(x·Ω)/sin(Ω) for x in [0, 1], by its Taylor series where Ω is so small
// that the quotient would lose digits (error below 1e-17 there).
double sinRatio(double x, double omega) {
    if (omega < 1e-5) return x * (1.0 + (1.0 - x * x) * omega * omega / 6.0);
    return std::sin(x * omega) / std::sin(omega);
}

}  // namespace

Quat quatLerp(const Quat& q0, const Quat& q1, double t) { return (1.0 - t) * q0 + t * q1; }

Quat nlerp(const Quat& q0, const Quat& q1, double t) {
    const Quat target = glm::dot(q0, q1) < 0.0 ? -q1 : q1;
    const Quat q = quatLerp(q0, target, t);
    return q / norm(q);
}

Quat slerp(const Quat& q0, const Quat& q1, double t) {
    const Quat target = glm::dot(q0, q1) < 0.0 ? -q1 : q1;
    // Ω, the angle between the two as unit 4-vectors, from the chord lengths:
    // accurate for nearly equal inputs, where acos(dot) loses half the digits.
    const double omega = 2.0 * std::atan2(norm(target - q0), norm(target + q0));
    return sinRatio(1.0 - t, omega) * q0 + sinRatio(t, omega) * target;
}

}  // namespace gimbal
