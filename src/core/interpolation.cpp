#include "core/interpolation.h"

#include "core/angles.h"

#include <cassert>
#include <cmath>

namespace gimbal {

namespace {

double chord(const Quat& d) { return std::sqrt(glm::dot(d, d)); }

Quat targetOf(const Quat& q0, const Quat& q1, Arc arc) {
    assert(arc == Arc::Shorter || chord(q0 + q1) >= kOppositeKeyframeChord);
    return arc == Arc::Shorter ? shorterArcTarget(q0, q1) : q1;
}

}  // namespace

Quat shorterArcTarget(const Quat& q0, const Quat& q1) { return glm::dot(q0, q1) < 0.0 ? -q1 : q1; }

double arcAngle(const Quat& q0, const Quat& q1) {
    // For unit 4-vectors at angle Ω, ‖q1 − q0‖ = 2 sin(Ω/2) and
    // ‖q1 + q0‖ = 2 cos(Ω/2). Take asin of the smaller half-chord, at most
    // sin(π/4), where asin is well conditioned.
    const double difference = chord(q1 - q0);
    const double sum = chord(q1 + q0);
    if (difference <= sum) return 2.0 * std::asin(0.5 * difference);
    return kPi - 2.0 * std::asin(0.5 * sum);
}

Quat quatLerp(const Quat& q0, const Quat& q1, double t, Arc arc) {
    const Quat target = arc == Arc::Shorter ? shorterArcTarget(q0, q1) : q1;
    return (1.0 - t) * q0 + t * target;
}

Quat nlerp(const Quat& q0, const Quat& q1, double t, Arc arc) {
    const Quat q = quatLerp(q0, targetOf(q0, q1, arc), t, Arc::AsGiven);
    return q / norm(q);
}

Quat slerp(const Quat& q0, const Quat& q1, double t, Arc arc) {
    const Quat target = targetOf(q0, q1, arc);
    const double omega = arcAngle(q0, target);
    double w0, w1;
    if (omega < 1e-5) {
        // sin(xΩ)/sin Ω by its Taylor series, where the quotient would lose
        // digits (the next term is below 1e-20 here).
        const double s = 1.0 - t;
        w0 = s * (1.0 + (1.0 - s * s) * omega * omega / 6.0);
        w1 = t * (1.0 + (1.0 - t * t) * omega * omega / 6.0);
    } else {
        // Dividing by the same sin Ω keeps the ends exact: w0 = 1 at t = 0.
        const double sinOmega = std::sin(omega);
        w0 = std::sin((1.0 - t) * omega) / sinOmega;
        w1 = std::sin(t * omega) / sinOmega;
    }
    return w0 * q0 + w1 * target;
}

double turnedAngle(const Quat& q0, const Quat& q) { return 2.0 * arcAngle(q0, q / norm(q)); }

}  // namespace gimbal
