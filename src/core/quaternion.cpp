#include "core/quaternion.h"

#include <cassert>
#include <cmath>
#include <sstream>

namespace gimbal {

Quat quatFromAxisAngle(const glm::dvec3& unitAxis, double angleRad) {
    const double half = 0.5 * angleRad;
    const double s = std::sin(half);
    return Quat(std::cos(half), s * unitAxis.x, s * unitAxis.y, s * unitAxis.z);
}

Quat quatAbout(Axis axis, double angleRad) {
    const double half = 0.5 * angleRad;
    Quat q(std::cos(half), 0.0, 0.0, 0.0);
    q[axisIndex(axis)] = std::sin(half);
    return q;
}

Quat hamilton(const Quat& q0, const Quat& q1) { return q0 * q1; }

Quat conjugate(const Quat& q) { return glm::conjugate(q); }

double norm(const Quat& q) { return std::sqrt(glm::dot(q, q)); }

Quat inverse(const Quat& q) {
    const double n2 = glm::dot(q, q);
    assert(n2 > 0.0 && std::isfinite(n2));
    return conjugate(q) / n2;
}

Result<Quat> normalized(const Quat& q) {
    if (!(std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z)))
        return Result<Quat>::failure("quaternion has a non-finite norm");
    const double largest = std::fmax(std::fmax(std::abs(q.w), std::abs(q.x)), std::fmax(std::abs(q.y), std::abs(q.z)));
    if (largest == 0.0) return Result<Quat>::failure("quaternion has zero norm: it is not a rotation");
    // Divide by the largest component first: w² + x² + y² + z² under- or
    // overflows for finite, non-zero inputs such as 1e-200 or 1e200.
    const Quat scaled = q / largest;
    return Result<Quat>::success(scaled / norm(scaled));
}

Quat sandwichProduct(const Quat& q, const glm::dvec3& v) {
    const Quat p(0.0, v.x, v.y, v.z);
    return hamilton(hamilton(q, p), inverse(q));
}

glm::dvec3 rotateSandwich(const Quat& q, const glm::dvec3& v) {
    const Quat r = sandwichProduct(q, v);
    return {r.x, r.y, r.z};
}

glm::dvec3 rotateSandwichConjugate(const Quat& q, const glm::dvec3& v) {
    const Quat r = hamilton(hamilton(q, Quat(0.0, v.x, v.y, v.z)), conjugate(q));
    return {r.x, r.y, r.z};
}

glm::dmat3 conjugateSandwichMatrix(const Quat& q) {
    const double n = norm(q);
    return (n * n) * quatToMatrix(q / n);
}

glm::dvec3 rotateByMatrix(const Quat& q, const glm::dvec3& v) { return quatToMatrix(q) * v; }

glm::dmat3 quatToMatrix(const Quat& q) {
    // GLM's mat3_cast is exactly the lecture's R_q (the tests compare them).
    return glm::mat3_cast(q);
}

Quat matrixToQuat(const glm::dmat3& m) {
    // Entry (row r, column c) of the matrix; GLM indexes m[column][row].
    auto e = [&m](int r, int c) { return m[c][r]; };
    const double trace = e(0, 0) + e(1, 1) + e(2, 2);
    // 4w² = 1 + trace, 4x² = 1 + m00 − m11 − m22, and so on: take the largest,
    // then the other three from the off-diagonal sums and differences.
    const double fourW2 = 1.0 + trace;
    const double fourX2 = 1.0 + e(0, 0) - e(1, 1) - e(2, 2);
    const double fourY2 = 1.0 - e(0, 0) + e(1, 1) - e(2, 2);
    const double fourZ2 = 1.0 - e(0, 0) - e(1, 1) + e(2, 2);
    Quat q;
    if (fourW2 >= fourX2 && fourW2 >= fourY2 && fourW2 >= fourZ2) {
        const double s = 2.0 * std::sqrt(fourW2);  // 4w
        const double r = 1.0 / s;
        q = Quat(0.25 * s, (e(2, 1) - e(1, 2)) * r, (e(0, 2) - e(2, 0)) * r, (e(1, 0) - e(0, 1)) * r);
    } else if (fourX2 >= fourY2 && fourX2 >= fourZ2) {
        const double s = 2.0 * std::sqrt(fourX2);  // 4x
        const double r = 1.0 / s;
        q = Quat((e(2, 1) - e(1, 2)) * r, 0.25 * s, (e(0, 1) + e(1, 0)) * r, (e(0, 2) + e(2, 0)) * r);
    } else if (fourY2 >= fourZ2) {
        const double s = 2.0 * std::sqrt(fourY2);  // 4y
        const double r = 1.0 / s;
        q = Quat((e(0, 2) - e(2, 0)) * r, (e(0, 1) + e(1, 0)) * r, 0.25 * s, (e(1, 2) + e(2, 1)) * r);
    } else {
        const double s = 2.0 * std::sqrt(fourZ2);  // 4z
        const double r = 1.0 / s;
        q = Quat((e(1, 0) - e(0, 1)) * r, (e(0, 2) + e(2, 0)) * r, (e(1, 2) + e(2, 1)) * r, 0.25 * s);
    }
    return canonical(q * (1.0 / norm(q)));
}

Quat canonical(const Quat& q) {
    bool flip = q.w < 0.0;
    if (q.w == 0.0) {
        for (int i = 0; i < 3; ++i) {
            if (q[i] != 0.0) {
                flip = q[i] < 0.0;
                break;
            }
        }
    }
    Quat c = flip ? -q : q;
    if (c.w == 0.0) c.w = 0.0;  // turn −0 into +0 for printing
    return c;
}

double angleBetween(const Quat& q0, const Quat& q1) {
    // The relative rotation q1·q0⁻¹ has angle 2·atan2(|v|, |w|); atan2 keeps
    // this accurate when the two are nearly equal, where acos(dot) is not.
    const Quat d = hamilton(q1, conjugate(q0));
    const double v = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
    return 2.0 * std::atan2(v, std::abs(d.w));
}

}  // namespace gimbal
