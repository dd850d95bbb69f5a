#include "prototypes.h"

#include <cmath>

#include "core/angles.h"

namespace gimbal::bench::proto {

namespace {

// Which angle functions the extraction uses. Atan2 is the core's method;
// the others replace some of its three atan2 calls by one asin each
// (glibc 2.36's atan2 costs about four of its asin: Libm/* rows).
enum class Method {
    Atan2,       // the core
    AsinMiddle,  // a2 from asin, a1 and a3 still from atan2
    AsinAll,     // all three from asin
};

// atan2(√b2, √a2) for a2, b2 ≥ 0, a2 + b2 > 0: the angle in [0, π/2] of the
// point (√a2, √b2). asin takes the smaller of the two coordinates over the
// radius, at most √2/2, where it is well conditioned (error within a few ulps
// of the angle); the larger angle is π/2 minus it. Written as selects, not
// branches, because random rotations make the choice unpredictable.
double quarterAngle(double a2, double b2) {
    const double phi = std::asin(std::sqrt(std::fmin(a2, b2) / (a2 + b2)));
    return b2 <= a2 ? phi : 0.5 * kPi - phi;
}

// atan2(y, x) through quarterAngle, with atan2's quadrants and signs.
// (0, 0) is handed to atan2 itself; it occurs only at the lock, whose path
// discards a1 and a3 anyway.
double atan2ViaAsin(double y, double x) {
    const double x2 = x * x;
    const double y2 = y * y;
    if (x2 + y2 == 0.0) return std::atan2(y, x);
    const double firstQuadrant = quarterAngle(x2, y2);
    const double upperHalf = std::signbit(x) ? kPi - firstQuadrant : firstQuadrant;
    return std::copysign(upperHalf, y);
}

// Copied from src/core/euler.cpp (file-local there), so that each prototype
// differs from the core only in what `method` selects.
template <Method method>
glm::dvec3 extrinsicAnglesFromQuat(int i, int j, int kSeq, const Quat& q) {
    const bool proper = i == kSeq;
    const int k = proper ? 3 - i - j : kSeq;
    const double sign = static_cast<double>((i - j) * (j - k) * (k - i) / 2);
    double a, b, c, d;
    if (proper) {
        a = q.w;
        b = q[i];
        c = q[j];
        d = q[k] * sign;
    } else {
        a = q.w - q[j];
        b = q[i] + q[k] * sign;
        c = q[j] + q.w;
        d = q[k] * sign - q[i];
    }
    double e2, halfSum, halfDiff;
    if constexpr (method == Method::Atan2) {
        e2 = 2.0 * std::atan2(std::sqrt(c * c + d * d), std::sqrt(a * a + b * b));
    } else {
        e2 = 2.0 * quarterAngle(a * a + b * b, c * c + d * d);
    }
    if constexpr (method == Method::AsinAll) {
        halfSum = atan2ViaAsin(b, a);
        halfDiff = atan2ViaAsin(d, c);
    } else {
        halfSum = std::atan2(b, a);
        halfDiff = std::atan2(d, c);
    }
    glm::dvec3 angles(halfSum - halfDiff, e2, halfSum + halfDiff);
    if (!proper) {
        angles.z *= sign;
        angles.y -= 0.5 * kPi;
    }
    return angles;
}

std::optional<double> nearestLockAngle(bool proper, double a2) {
    if (proper) {
        if (a2 <= kGimbalLockToleranceRad) return 0.0;
        if (kPi - a2 <= kGimbalLockToleranceRad) return kPi;
    } else {
        if (0.5 * kPi - std::abs(a2) <= kGimbalLockToleranceRad) return std::copysign(0.5 * kPi, a2);
    }
    return std::nullopt;
}

double twistAngle(const Quat& q, Axis axis) {
    return wrapAngleRad(2.0 * std::atan2(q[axisIndex(axis)], q.w));
}

// The change: the sum and difference of two atan2 results lie in [−2π, 2π],
// so one conditional step lands in (−π, π]. The subtraction is exact
// (Sterbenz: |x| and 2π are within a factor of two), so the result equals
// std::remainder's bit for bit.
double wrapOnce(double angleRad) {
    if (angleRad > kPi) return angleRad - 2.0 * kPi;
    if (angleRad <= -kPi) return angleRad + 2.0 * kPi;
    return angleRad;
}

double chord(const Quat& d) { return std::sqrt(glm::dot(d, d)); }

// The shared tail of both SLERP prototypes: weights sin(xΩ)/sin Ω, with the
// core's Taylor series below 1e-5 rad.
Quat slerpWeights(const Quat& q0, const Quat& target, double t, double omega, double chordMinus,
                  double chordPlus) {
    double w0, w1;
    if (omega < 1e-5) {
        const double s = 1.0 - t;
        w0 = s * (1.0 + (1.0 - s * s) * omega * omega / 6.0);
        w1 = t * (1.0 + (1.0 - t * t) * omega * omega / 6.0);
    } else {
        // ‖q1 − q0‖ = 2 sin(Ω/2), ‖q1 + q0‖ = 2 cos(Ω/2).
        const double invSinOmega = 2.0 / (chordMinus * chordPlus);
        w0 = std::sin((1.0 - t) * omega) * invSinOmega;
        w1 = std::sin(t * omega) * invSinOmega;
    }
    return w0 * q0 + w1 * target;
}

// The core's quatToEuler with wrapOnce for the final wrap; the lock path is
// the core's.
template <Method method>
EulerAngles quatToEulerWith(const EulerSeq& seq, const Quat& unitQ) {
    const EulerSeq extrinsic = seq.isIntrinsic() ? seq.reversed() : seq;
    glm::dvec3 angles = extrinsicAnglesFromQuat<method>(
        axisIndex(extrinsic.axis(0)), axisIndex(extrinsic.axis(1)), axisIndex(extrinsic.axis(2)), unitQ);
    if (seq.isIntrinsic()) angles = reverseAngles(angles);

    EulerAngles result;
    const auto lockAngle = nearestLockAngle(seq.isProper(), angles.y);
    if (lockAngle) {
        const Quat q2 = quatAbout(seq.axis(1), *lockAngle);
        const Quat q1 = seq.isIntrinsic() ? unitQ * conjugate(q2) : conjugate(q2) * unitQ;
        result.anglesRad = glm::dvec3(twistAngle(q1, seq.axis(0)), *lockAngle, 0.0);
        result.gimbalLock = true;
        return result;
    }
    result.anglesRad = glm::dvec3(wrapOnce(angles.x), angles.y, wrapOnce(angles.z));
    return result;
}

}  // namespace

EulerAngles quatToEulerWrapOnce(const EulerSeq& seq, const Quat& unitQ) {
    return quatToEulerWith<Method::Atan2>(seq, unitQ);
}

EulerAngles quatToEulerAsinMiddle(const EulerSeq& seq, const Quat& unitQ) {
    return quatToEulerWith<Method::AsinMiddle>(seq, unitQ);
}

EulerAngles quatToEulerAsinAll(const EulerSeq& seq, const Quat& unitQ) {
    return quatToEulerWith<Method::AsinAll>(seq, unitQ);
}

EulerAngles matrixToEulerWrapOnce(const EulerSeq& seq, const glm::dmat3& rotation) {
    return quatToEulerWrapOnce(seq, matrixToQuatReciprocal(rotation));
}

EulerAngles matrixToEulerAsinMiddle(const EulerSeq& seq, const glm::dmat3& rotation) {
    return quatToEulerAsinMiddle(seq, matrixToQuatReciprocal(rotation));
}

Quat slerpOneSin(const Quat& q0, const Quat& q1, double t) {
    const Quat target = glm::dot(q0, q1) < 0.0 ? -q1 : q1;
    const double chordMinus = chord(target - q0);
    const double chordPlus = chord(target + q0);
    const double omega = 2.0 * std::atan2(chordMinus, chordPlus);
    return slerpWeights(q0, target, t, omega, chordMinus, chordPlus);
}

Quat slerpOneSinAsin(const Quat& q0, const Quat& q1, double t) {
    const Quat target = glm::dot(q0, q1) < 0.0 ? -q1 : q1;
    const double chordMinus = chord(target - q0);
    const double chordPlus = chord(target + q0);
    // Shorter arc: Ω ≤ π/2, so the argument is at most sin(π/4).
    const double omega = 2.0 * std::asin(0.5 * chordMinus);
    return slerpWeights(q0, target, t, omega, chordMinus, chordPlus);
}

Quat matrixToQuatReciprocal(const glm::dmat3& m) {
    auto e = [&m](int r, int c) { return m[c][r]; };
    const double trace = e(0, 0) + e(1, 1) + e(2, 2);
    const double fourW2 = 1.0 + trace;
    const double fourX2 = 1.0 + e(0, 0) - e(1, 1) - e(2, 2);
    const double fourY2 = 1.0 - e(0, 0) + e(1, 1) - e(2, 2);
    const double fourZ2 = 1.0 - e(0, 0) - e(1, 1) + e(2, 2);
    Quat q;
    // The change: r = 1/s once, then products, where the core divides by s
    // three times; below, one 1/‖q‖ where the core divides four times.
    if (fourW2 >= fourX2 && fourW2 >= fourY2 && fourW2 >= fourZ2) {
        const double s = 2.0 * std::sqrt(fourW2);
        const double r = 1.0 / s;
        q = Quat(0.25 * s, (e(2, 1) - e(1, 2)) * r, (e(0, 2) - e(2, 0)) * r, (e(1, 0) - e(0, 1)) * r);
    } else if (fourX2 >= fourY2 && fourX2 >= fourZ2) {
        const double s = 2.0 * std::sqrt(fourX2);
        const double r = 1.0 / s;
        q = Quat((e(2, 1) - e(1, 2)) * r, 0.25 * s, (e(0, 1) + e(1, 0)) * r, (e(0, 2) + e(2, 0)) * r);
    } else if (fourY2 >= fourZ2) {
        const double s = 2.0 * std::sqrt(fourY2);
        const double r = 1.0 / s;
        q = Quat((e(0, 2) - e(2, 0)) * r, (e(0, 1) + e(1, 0)) * r, 0.25 * s, (e(1, 2) + e(2, 1)) * r);
    } else {
        const double s = 2.0 * std::sqrt(fourZ2);
        const double r = 1.0 / s;
        q = Quat((e(1, 0) - e(0, 1)) * r, (e(0, 2) + e(2, 0)) * r, (e(1, 2) + e(2, 1)) * r, 0.25 * s);
    }
    return canonical(q * (1.0 / std::sqrt(glm::dot(q, q))));
}

}  // namespace gimbal::bench::proto
