// test_support.h — helpers shared by the core tests.
//
// Everything here is built independently of the functions under test: matrices
// are read by (row, column) with GLM's column storage undone by hand, rotations
// are compared by the angle of their relative rotation computed with atan2
// (accurate for nearly equal inputs), and random rotations are drawn uniformly
// (Shoemake's method) from a fixed-seed std::mt19937_64.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <string>

#include "core/angles.h"
#include "core/basic_rotations.h"
#include "core/euler.h"
#include "core/quaternion.h"

namespace gimbal_test {

using gimbal::Quat;

// Entry (row r, column c); GLM stores m[column][row].
inline double at(const glm::dmat3& m, int r, int c) { return m[c][r]; }

inline glm::dmat3 fromRows(double a00, double a01, double a02, double a10, double a11, double a12, double a20,
                           double a21, double a22) {
    glm::dmat3 m(0.0);
    m[0][0] = a00;
    m[1][0] = a01;
    m[2][0] = a02;
    m[0][1] = a10;
    m[1][1] = a11;
    m[2][1] = a12;
    m[0][2] = a20;
    m[1][2] = a21;
    m[2][2] = a22;
    return m;
}

inline std::string fmt(double x) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.17g", x);
    return buffer;
}

inline std::string str(const glm::dvec3& v) { return "(" + fmt(v.x) + ", " + fmt(v.y) + ", " + fmt(v.z) + ")"; }

inline std::string str(const Quat& q) {
    return "(w " + fmt(q.w) + ", x " + fmt(q.x) + ", y " + fmt(q.y) + ", z " + fmt(q.z) + ")";
}

inline std::string str(const glm::dmat3& m) {
    std::string text = "[";
    for (int r = 0; r < 3; ++r) {
        text += r == 0 ? "[" : ", [";
        for (int c = 0; c < 3; ++c) text += (c == 0 ? "" : ", ") + fmt(at(m, r, c));
        text += "]";
    }
    return text + "]";
}

// Angles given in radians, printed in degrees.
inline std::string degStr(const glm::dvec3& anglesRad) {
    std::ostringstream out;
    out.precision(12);
    out << "(" << gimbal::radToDeg(anglesRad.x) << "°, " << gimbal::radToDeg(anglesRad.y) << "°, "
        << gimbal::radToDeg(anglesRad.z) << "°)";
    return out.str();
}

inline std::string describe(const gimbal::EulerSeq& seq, const glm::dvec3& anglesRad) {
    return seq.name() + (seq.isIntrinsic() ? " (intrinsic) " : " (extrinsic) ") + degStr(anglesRad);
}

// The largest |a − b| over the given components; NaN if any difference is NaN
// (std::fmax would silently drop it, and a NaN result must fail every check).
inline double worstDiff(const double* a, const double* b, int count) {
    double worst = 0.0;
    for (int i = 0; i < count; ++i) {
        const double d = std::abs(a[i] - b[i]);
        if (std::isnan(d)) return d;
        if (d > worst) worst = d;
    }
    return worst;
}

inline double maxAbsDiff(const glm::dmat3& a, const glm::dmat3& b) { return worstDiff(&a[0][0], &b[0][0], 9); }

inline testing::AssertionResult matricesNear(const glm::dmat3& actual, const glm::dmat3& expected, double tolerance) {
    const double diff = maxAbsDiff(actual, expected);
    if (diff <= tolerance) return testing::AssertionSuccess();
    return testing::AssertionFailure() << "max entry difference " << diff << " > " << tolerance << "\n  actual   "
                                       << str(actual) << "\n  expected " << str(expected);
}

inline testing::AssertionResult quatsNear(const Quat& actual, const Quat& expected, double tolerance) {
    const double a[4] = {actual.w, actual.x, actual.y, actual.z};
    const double e[4] = {expected.w, expected.x, expected.y, expected.z};
    const double diff = worstDiff(a, e, 4);
    if (diff <= tolerance) return testing::AssertionSuccess();
    return testing::AssertionFailure() << "max component difference " << diff << " > " << tolerance << "\n  actual   "
                                       << str(actual) << "\n  expected " << str(expected);
}

inline testing::AssertionResult vectorsNear(const glm::dvec3& actual, const glm::dvec3& expected, double tolerance) {
    const double a[3] = {actual.x, actual.y, actual.z};
    const double e[3] = {expected.x, expected.y, expected.z};
    const double diff = worstDiff(a, e, 3);
    if (diff <= tolerance) return testing::AssertionSuccess();
    return testing::AssertionFailure() << "max component difference " << diff << " > " << tolerance << "\n  actual   "
                                       << str(actual) << "\n  expected " << str(expected);
}

inline double length4(const Quat& q) { return std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z); }
inline double dot4(const Quat& a, const Quat& b) { return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z; }

// Angle in [0, π] of the rotation between two unit quaternions, as rotations
// (q and −q are the same): 2·atan2(|a − s·b|, |a + s·b|) with s the sign of a·b.
// Unlike 2·acos(|a·b|) it keeps its digits when a and b are nearly equal.
inline double rotationDistance(const Quat& a, const Quat& b) {
    const double s = dot4(a, b) < 0.0 ? -1.0 : 1.0;
    const Quat diff(a.w - s * b.w, a.x - s * b.x, a.y - s * b.y, a.z - s * b.z);
    const Quat sum(a.w + s * b.w, a.x + s * b.x, a.y + s * b.y, a.z + s * b.z);
    return 4.0 * std::atan2(length4(diff), length4(sum));
}

// Angle in [0, π] of the rotation aᵀ·b between two rotation matrices, from
// its antisymmetric part (sin) and trace (cos).
inline double rotationDistance(const glm::dmat3& a, const glm::dmat3& b) {
    const glm::dmat3 d = glm::transpose(a) * b;
    const double sx = at(d, 2, 1) - at(d, 1, 2);
    const double sy = at(d, 0, 2) - at(d, 2, 0);
    const double sz = at(d, 1, 0) - at(d, 0, 1);
    const double sinTheta = 0.5 * std::sqrt(sx * sx + sy * sy + sz * sz);
    const double cosTheta = 0.5 * (at(d, 0, 0) + at(d, 1, 1) + at(d, 2, 2) - 1.0);
    return std::atan2(sinTheta, cosTheta);
}

// The lecture's R_q (lecture.txt, "rotate any vector v using the matrix"),
// entry by entry, for a unit q.
inline glm::dmat3 lectureMatrix(const Quat& q) {
    const double w = q.w, x = q.x, y = q.y, z = q.z;
    return fromRows(1 - 2 * y * y - 2 * z * z, 2 * x * y - 2 * z * w, 2 * x * z + 2 * y * w, 2 * x * y + 2 * z * w,
                    1 - 2 * x * x - 2 * z * z, 2 * y * z - 2 * x * w, 2 * x * z - 2 * y * w, 2 * y * z + 2 * x * w,
                    1 - 2 * x * x - 2 * y * y);
}

// Uniform on SO(3) (Shoemake, "Uniform random rotations", Graphics Gems III).
inline Quat randomUnitQuat(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double u1 = unit(rng);
    const double u2 = unit(rng);
    const double u3 = unit(rng);
    const double a = std::sqrt(1.0 - u1);
    const double b = std::sqrt(u1);
    const double twoPi = 2.0 * gimbal::kPi;
    return Quat(a * std::sin(twoPi * u2), a * std::cos(twoPi * u2), b * std::sin(twoPi * u3), b * std::cos(twoPi * u3));
}

inline glm::dvec3 randomUnitVector(std::mt19937_64& rng) {
    std::normal_distribution<double> normal(0.0, 1.0);
    for (;;) {
        const glm::dvec3 v(normal(rng), normal(rng), normal(rng));
        const double n = std::sqrt(glm::dot(v, v));
        if (n > 1e-3) return v / n;
    }
}

inline double uniform(std::mt19937_64& rng, double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// The basic rotation about an axis, chosen here rather than by rotAbout().
inline glm::dmat3 basic(gimbal::Axis axis, double angleRad) {
    switch (axis) {
        case gimbal::Axis::X: return gimbal::rotX(angleRad);
        case gimbal::Axis::Y: return gimbal::rotY(angleRad);
        case gimbal::Axis::Z: return gimbal::rotZ(angleRad);
    }
    return glm::dmat3(0.0);
}

// DESIGN.md's definition, written out: intrinsic R_A(a1)·R_B(a2)·R_C(a3),
// extrinsic R_C(a3)·R_B(a2)·R_A(a1).
inline glm::dmat3 explicitProduct(const gimbal::EulerSeq& seq, const glm::dvec3& a) {
    const glm::dmat3 r1 = basic(seq.axis(0), a.x);
    const glm::dmat3 r2 = basic(seq.axis(1), a.y);
    const glm::dmat3 r3 = basic(seq.axis(2), a.z);
    return seq.isIntrinsic() ? r1 * r2 * r3 : r3 * r2 * r1;
}

// Runs check(seq) for all 24 conventions, each under a trace naming the
// sequence; a fatal failure in one sequence still lets the others run.
template <class Check>
void forEachSeq(Check&& check) {
    for (const gimbal::EulerSeq& seq : gimbal::EulerSeq::all()) {
        SCOPED_TRACE("sequence " + seq.name() + (seq.isIntrinsic() ? " (intrinsic)" : " (extrinsic)"));
        check(seq);
    }
}

inline constexpr double kOneMicroDegreeRad = gimbal::degToRad(1e-6);

}  // namespace gimbal_test
