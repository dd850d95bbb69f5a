#include "prototypes.h"

#include <cmath>

#include "core/angles.h"

namespace gimbal::bench::proto {

namespace {

// How the extraction computes its middle angle e2 = 2·atan2(√B, √A), with
// A = a² + b², B = c² + d².
enum class Method {
    Atan2,  // the core: two square roots and an atan2
    Atan,   // 2·atan(√(B/A)): one division, one square root and an atan, which
            // glibc computes faster than atan2 (Libm/* rows). B/A is accurate
            // to a few ulps and atan is well conditioned on all of [0, ∞], so
            // accuracy is kept up to the lock, where A = 0 gives atan(∞) = π/2.
};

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
    double e2;
    if constexpr (method == Method::Atan2) {
        e2 = 2.0 * std::atan2(std::sqrt(c * c + d * d), std::sqrt(a * a + b * b));
    } else {
        e2 = 2.0 * std::atan(std::sqrt((c * c + d * d) / (a * a + b * b)));
    }
    const double halfSum = std::atan2(b, a);
    const double halfDiff = std::atan2(d, c);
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

EulerAngles quatToEulerAtanMiddle(const EulerSeq& seq, const Quat& unitQ) {
    return quatToEulerWith<Method::Atan>(seq, unitQ);
}

EulerAngles matrixToEulerWrapOnce(const EulerSeq& seq, const glm::dmat3& rotation) {
    return quatToEulerWrapOnce(seq, matrixToQuatReciprocal(rotation));
}

EulerAngles matrixToEulerAtanMiddle(const EulerSeq& seq, const glm::dmat3& rotation) {
    return quatToEulerAtanMiddle(seq, matrixToQuatReciprocal(rotation));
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
