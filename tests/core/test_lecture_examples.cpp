// Every worked example of the lecture (shared/lecture.txt), with its printed
// slips corrected (docs/conventions.md, "Where the lecture's printed formulas slip").
#include <cmath>
#include <random>

#include "core/basic_rotations.h"
#include "core/euler.h"
#include "core/matrix.h"
#include "core/quaternion.h"
#include "test_support.h"

using gimbal::kPi;
using gimbal::Quat;
using gimbal_test::at;
using gimbal_test::fromRows;
using gimbal_test::str;

// "Gimbal Lock — compose rotation matrices": R = Rx(α)·Ry(π/2)·Rz(γ) is
// [[0,0,1],[sin(α+γ),cos(α+γ),0],[−cos(α+γ),sin(α+γ),0]], a function of α + γ only.
TEST(LectureGimbalLock, RxRyHalfPiRzDependsOnlyOnAlphaPlusGamma) {
    std::mt19937_64 rng(1843);
    for (int n = 0; n < 500; ++n) {
        const double alpha = gimbal_test::uniform(rng, -kPi, kPi);
        const double gamma = gimbal_test::uniform(rng, -kPi, kPi);
        const glm::dmat3 r = gimbal::rotX(alpha) * gimbal::rotY(kPi / 2.0) * gimbal::rotZ(gamma);
        const double s = std::sin(alpha + gamma);
        const double c = std::cos(alpha + gamma);
        const glm::dmat3 lecture = fromRows(0, 0, 1, s, c, 0, -c, s, 0);
        ASSERT_TRUE(gimbal_test::matricesNear(r, lecture, 1e-15))
            << "Rx(α)Ry(π/2)Rz(γ) for α = " << alpha << ", γ = " << gamma;
        // The same through the Euler builder, sequence XYZ (the lecture's default).
        ASSERT_TRUE(gimbal_test::matricesNear(gimbal::eulerToMatrix(gimbal::EulerSeq(), {alpha, kPi / 2.0, gamma}),
                                              lecture, 1e-15))
            << "eulerToMatrix(XYZ) for α = " << alpha << ", γ = " << gamma;
        // The expanded middle step, with the corrected identity
        // cos(α + γ) = cos α cos γ − sin α sin γ (the lecture prints sin α cos γ).
        ASSERT_NEAR(at(r, 1, 1), std::cos(alpha) * std::cos(gamma) - std::sin(alpha) * std::sin(gamma), 1e-15);
        ASSERT_NEAR(at(r, 2, 0), -std::cos(alpha) * std::cos(gamma) + std::sin(alpha) * std::sin(gamma), 1e-15);
        // Only α + γ matters: move d from one angle to the other.
        const double d = gimbal_test::uniform(rng, -2.0, 2.0);
        const glm::dmat3 shifted = gimbal::rotX(alpha + d) * gimbal::rotY(kPi / 2.0) * gimbal::rotZ(gamma - d);
        ASSERT_TRUE(gimbal_test::matricesNear(shifted, r, 1e-14))
            << "α + γ fixed, α = " << alpha << ", γ = " << gamma << ", shift " << d;
    }
}

// At the lock, α and γ both turn the body about the world x-axis:
// R = Rx(α + γ)·Ry(π/2) = Ry(π/2)·Rz(α + γ).
TEST(LectureGimbalLock, BothAnglesTurnAboutTheSameAxis) {
    for (double alpha : {-1.0, 0.0, 0.4, 2.5})
        for (double gamma : {-2.0, 0.0, 0.7, 3.0}) {
            const glm::dmat3 r = gimbal::rotX(alpha) * gimbal::rotY(kPi / 2.0) * gimbal::rotZ(gamma);
            EXPECT_TRUE(gimbal_test::matricesNear(r, gimbal::rotX(alpha + gamma) * gimbal::rotY(kPi / 2.0), 1e-15));
            EXPECT_TRUE(gimbal_test::matricesNear(r, gimbal::rotY(kPi / 2.0) * gimbal::rotZ(alpha + gamma), 1e-15));
        }
}

// "LERP of matrices": R = 0.5·I + 0.5·A, A = [[1,0,0],[0,0,1],[0,−1,0]], takes
// u = (0,1,0) to (0, 0.5, −0.5), of length √0.5, so R is not a rotation.
TEST(LectureMatrixLerp, HalfwayBetweenIdentityAndAShrinksU) {
    const glm::dmat3 a = fromRows(1, 0, 0, 0, 0, 1, 0, -1, 0);
    // The lecture calls A "π/2 about x"; it is −π/2 about x.
    EXPECT_TRUE(gimbal_test::matricesNear(a, gimbal::rotX(-kPi / 2.0), 1e-16)) << "A = Rx(−π/2)";
    EXPECT_FALSE(gimbal_test::matricesNear(a, gimbal::rotX(kPi / 2.0), 0.5)) << "A is not Rx(+π/2)";

    const glm::dmat3 r = gimbal::matrixLerp(glm::dmat3(1.0), a, 0.5);
    EXPECT_TRUE(gimbal_test::matricesNear(r, fromRows(1, 0, 0, 0, 0.5, 0.5, 0, -0.5, 0.5), 0.0))
        << "the lecture's R = 0.5·I + 0.5·A";
    const glm::dvec3 u(0, 1, 0);
    EXPECT_NEAR(glm::length(glm::dmat3(1.0) * u), 1.0, 0.0) << "‖I·u‖";
    EXPECT_NEAR(glm::length(a * u), 1.0, 0.0) << "‖A·u‖";
    const glm::dvec3 ru = r * u;
    EXPECT_TRUE(gimbal_test::vectorsNear(ru, {0.0, 0.5, -0.5}, 0.0)) << "R·u";
    EXPECT_NEAR(glm::length(ru), std::sqrt(0.5), 1e-16) << "‖R·u‖ = √0.5";
    // RᵀR = diag(1, 0.5, 0.5): ‖RᵀR − I‖_F = √(0.25 + 0.25) = √0.5.
    EXPECT_NEAR(gimbal::orthogonalityError(r), std::sqrt(0.5), 1e-15) << "R is not orthogonal";
    EXPECT_NEAR(gimbal::maxOrthogonalityError(r), 0.5, 1e-15);
    EXPECT_FALSE(gimbal::asRotation(r).ok()) << "R must not pass as a rotation";
    // The argument holds for the real π/2 about x too: R·u = (0, 0.5, 0.5).
    const glm::dmat3 rPlus = gimbal::matrixLerp(glm::dmat3(1.0), gimbal::rotX(kPi / 2.0), 0.5);
    EXPECT_NEAR(glm::length(rPlus * u), std::sqrt(0.5), 1e-16);
}

// "We want to rotate 90° about the y-axis": q = (cos π/4, 0, sin π/4, 0).
TEST(LectureQuaternion, NinetyDegreesAboutY) {
    const Quat expected(std::cos(kPi / 4.0), 0.0, std::sin(kPi / 4.0), 0.0);
    EXPECT_TRUE(gimbal_test::quatsNear(gimbal::quatFromAxisAngle({0, 1, 0}, kPi / 2.0), expected, 1e-16));
    EXPECT_TRUE(gimbal_test::quatsNear(gimbal::quatAbout(gimbal::Axis::Y, kPi / 2.0), expected, 1e-16));
    EXPECT_TRUE(gimbal_test::matricesNear(gimbal::quatToMatrix(expected), gimbal::rotY(kPi / 2.0), 1e-15))
        << "its R_q is Ry(π/2)";
}

// The sword example: q0 = 90° about y, then q1 = −30° about x; q = q1·q0.
TEST(LectureQuaternion, SwordCompositionMatchesClosedForm) {
    const Quat q0 = gimbal::quatFromAxisAngle({0, 1, 0}, kPi / 2.0);
    const Quat q1 = gimbal::quatFromAxisAngle({1, 0, 0}, -kPi / 6.0);
    EXPECT_TRUE(gimbal_test::quatsNear(q0, Quat(std::cos(kPi / 4), 0, std::sin(kPi / 4), 0), 1e-16));
    EXPECT_TRUE(gimbal_test::quatsNear(q1, Quat(std::cos(-kPi / 12), std::sin(-kPi / 12), 0, 0), 1e-16));
    const Quat q = gimbal::hamilton(q1, q0);
    const Quat lecture(std::cos(-kPi / 12) * std::cos(kPi / 4), std::sin(-kPi / 12) * std::cos(kPi / 4),
                       std::cos(-kPi / 12) * std::sin(kPi / 4), std::sin(-kPi / 12) * std::sin(kPi / 4));
    EXPECT_TRUE(gimbal_test::quatsNear(q, lecture, 1e-16)) << "q1·q0";
    // "q0 then q1" is the matrix product R1·R0 (world axes compose on the left).
    EXPECT_TRUE(
        gimbal_test::matricesNear(gimbal::quatToMatrix(q), gimbal::rotX(-kPi / 6) * gimbal::rotY(kPi / 2), 1e-15))
        << "R_(q1·q0) = Rx(−π/6)·Ry(π/2)";
    // And the other order is a different rotation.
    EXPECT_GT(gimbal_test::rotationDistance(gimbal::hamilton(q0, q1), q), 0.1) << "q0·q1 ≠ q1·q0";
}

// "i² = j² = k² = ijk = −1".
TEST(LectureQuaternion, HamiltonsRules) {
    const Quat one(1, 0, 0, 0), minusOne(-1, 0, 0, 0);
    const Quat i(0, 1, 0, 0), j(0, 0, 1, 0), k(0, 0, 0, 1);
    EXPECT_TRUE(gimbal_test::quatsNear(gimbal::hamilton(i, i), minusOne, 0.0)) << "i²";
    EXPECT_TRUE(gimbal_test::quatsNear(gimbal::hamilton(j, j), minusOne, 0.0)) << "j²";
    EXPECT_TRUE(gimbal_test::quatsNear(gimbal::hamilton(k, k), minusOne, 0.0)) << "k²";
    EXPECT_TRUE(gimbal_test::quatsNear(gimbal::hamilton(gimbal::hamilton(i, j), k), minusOne, 0.0)) << "(ij)k";
    EXPECT_TRUE(gimbal_test::quatsNear(gimbal::hamilton(i, gimbal::hamilton(j, k)), minusOne, 0.0)) << "i(jk)";
    EXPECT_TRUE(gimbal_test::quatsNear(gimbal::hamilton(i, j), k, 0.0)) << "ij = k";
    EXPECT_TRUE(gimbal_test::quatsNear(gimbal::hamilton(j, k), i, 0.0)) << "jk = i";
    EXPECT_TRUE(gimbal_test::quatsNear(gimbal::hamilton(k, i), j, 0.0)) << "ki = j";
    EXPECT_TRUE(gimbal_test::quatsNear(gimbal::hamilton(j, i), -k, 0.0)) << "ji = −k: not commutative";
    EXPECT_TRUE(gimbal_test::quatsNear(gimbal::hamilton(one, i), i, 0.0)) << "1·i";
}

// The lecture's Hamilton product, in both of its forms: (w0w1 − v0·v1,
// w0v1 + w1v0 + v0×v1), and the expanded four rows written out below.
TEST(LectureQuaternion, HamiltonEqualsExpandedFormula) {
    std::mt19937_64 rng(1);
    for (int n = 0; n < 2000; ++n) {
        const Quat a(gimbal_test::uniform(rng, -2, 2), gimbal_test::uniform(rng, -2, 2),
                     gimbal_test::uniform(rng, -2, 2), gimbal_test::uniform(rng, -2, 2));
        const Quat b(gimbal_test::uniform(rng, -2, 2), gimbal_test::uniform(rng, -2, 2),
                     gimbal_test::uniform(rng, -2, 2), gimbal_test::uniform(rng, -2, 2));
        const double w0 = a.w, x0 = a.x, y0 = a.y, z0 = a.z;
        const double w1 = b.w, x1 = b.x, y1 = b.y, z1 = b.z;
        const Quat expanded(w0 * w1 - x0 * x1 - y0 * y1 - z0 * z1,  //
                            w0 * x1 + x0 * w1 + y0 * z1 - z0 * y1,  //
                            w0 * y1 - x0 * z1 + y0 * w1 + z0 * x1,  //
                            w0 * z1 + x0 * y1 - y0 * x1 + z0 * w1);
        const Quat product = gimbal::hamilton(a, b);
        ASSERT_TRUE(gimbal_test::quatsNear(product, expanded, 1e-14)) << str(a) << " · " << str(b);
        const glm::dvec3 v0(x0, y0, z0), v1(x1, y1, z1);
        const glm::dvec3 vec = w0 * v1 + w1 * v0 + glm::cross(v0, v1);
        ASSERT_TRUE(gimbal_test::quatsNear(product, Quat(w0 * w1 - glm::dot(v0, v1), vec.x, vec.y, vec.z), 1e-14))
            << "vector form, " << str(a) << " · " << str(b);
        // "Quaternion multiplication is not commutative": q0q1 − q1q0 = 2·v0×v1.
        const Quat reversed = gimbal::hamilton(b, a);
        const glm::dvec3 twoCross = 2.0 * glm::cross(v0, v1);
        const Quat diff = product - reversed;
        ASSERT_TRUE(gimbal_test::quatsNear(diff, Quat(0.0, twoCross.x, twoCross.y, twoCross.z), 1e-13));
        ASSERT_GT(glm::length(twoCross), 1e-6) << "these random inputs should not commute";
    }
}

// q⁻¹ = (w, −v)/‖q‖², for unit and non-unit quaternions.
TEST(LectureQuaternion, InverseTimesQIsOne) {
    std::mt19937_64 rng(2);
    const Quat one(1, 0, 0, 0);
    for (int n = 0; n < 2000; ++n) {
        const double scale = std::exp(gimbal_test::uniform(rng, -5.0, 5.0));
        const Quat unit = gimbal_test::randomUnitQuat(rng);
        const Quat q = scale * unit;
        const Quat inv = gimbal::inverse(q);
        ASSERT_TRUE(gimbal_test::quatsNear(gimbal::hamilton(inv, q), one, 1e-14)) << "q⁻¹·q for q = " << str(q);
        ASSERT_TRUE(gimbal_test::quatsNear(gimbal::hamilton(q, inv), one, 1e-14)) << "q·q⁻¹ for q = " << str(q);
        const Quat formula = Quat(q.w, -q.x, -q.y, -q.z) / gimbal_test::dot4(q, q);
        ASSERT_TRUE(gimbal_test::quatsNear(inv, formula, 1e-14 / scale)) << "(w, −v)/‖q‖² for q = " << str(q);
    }
}

// Rotation by q·p·q⁻¹, p = (0, v), equals R_q·v, and the product's w is 0.
TEST(LectureQuaternion, SandwichEqualsMatrixRotation) {
    std::mt19937_64 rng(3);
    for (int n = 0; n < 2000; ++n) {
        const Quat q = gimbal_test::randomUnitQuat(rng);
        const glm::dvec3 v(gimbal_test::uniform(rng, -3, 3), gimbal_test::uniform(rng, -3, 3),
                           gimbal_test::uniform(rng, -3, 3));
        const glm::dvec3 bySandwich = gimbal::rotateSandwich(q, v);
        const glm::dvec3 byMatrix = gimbal::rotateByMatrix(q, v);
        ASSERT_TRUE(gimbal_test::vectorsNear(bySandwich, byMatrix, 1e-14)) << "q = " << str(q) << ", v = " << str(v);
        ASSERT_NEAR(glm::length(bySandwich), glm::length(v), 1e-14) << "rotation keeps length";
        // The sandwich does not care about the scale of q (q⁻¹ undoes it).
        ASSERT_TRUE(gimbal_test::vectorsNear(gimbal::rotateSandwich(3.0 * q, v), byMatrix, 1e-13));
        // The whole product is a pure quaternion: w is round-off, whatever q's sign.
        for (const Quat& scaled : {q, -q, 0.5 * q}) {
            const Quat p = gimbal::sandwichProduct(scaled, v);
            ASSERT_NEAR(p.w, 0.0, 1e-14) << "q = " << str(scaled) << ", v = " << str(v);
            ASSERT_TRUE(gimbal_test::vectorsNear({p.x, p.y, p.z}, byMatrix, 1e-13)) << "q = " << str(scaled);
        }
    }
    // 90° about y takes x̂ to −ẑ; 90° about z takes x̂ to ŷ, (0, 0, 1, 0) whole.
    EXPECT_TRUE(gimbal_test::vectorsNear(
        gimbal::rotateSandwich(gimbal::quatAbout(gimbal::Axis::Y, kPi / 2.0), {1, 0, 0}), {0, 0, -1}, 1e-15));
    const Quat p = gimbal::sandwichProduct(gimbal::quatAbout(gimbal::Axis::Z, kPi / 2.0), {1, 0, 0});
    EXPECT_TRUE(gimbal_test::quatsNear(p, Quat(0, 0, 1, 0), 1e-15)) << str(p);
}

// The lecture's R_q, entry by entry.
TEST(LectureQuaternion, QuatToMatrixEqualsLectureRq) {
    std::mt19937_64 rng(4);
    for (int n = 0; n < 2000; ++n) {
        const Quat q = gimbal_test::randomUnitQuat(rng);
        const double w = q.w, x = q.x, y = q.y, z = q.z;
        const double rq[3][3] = {{1 - 2 * y * y - 2 * z * z, 2 * x * y - 2 * z * w, 2 * x * z + 2 * y * w},
                                 {2 * x * y + 2 * z * w, 1 - 2 * x * x - 2 * z * z, 2 * y * z - 2 * x * w},
                                 {2 * x * z - 2 * y * w, 2 * y * z + 2 * x * w, 1 - 2 * x * x - 2 * y * y}};
        const glm::dmat3 m = gimbal::quatToMatrix(q);
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                ASSERT_NEAR(at(m, r, c), rq[r][c], 1e-15) << "R_q entry (" << r << ", " << c << ") for q = " << str(q);
    }
}

// "Compose rotations": q0 then q1 is q1·q0, for any q0, q1 (matrices R1·R0).
TEST(LectureQuaternion, CompositionOrder) {
    std::mt19937_64 rng(6);
    for (int n = 0; n < 500; ++n) {
        const Quat q0 = gimbal_test::randomUnitQuat(rng);
        const Quat q1 = gimbal_test::randomUnitQuat(rng);
        const glm::dvec3 v = gimbal_test::randomUnitVector(rng);
        ASSERT_TRUE(gimbal_test::vectorsNear(gimbal::rotateSandwich(gimbal::hamilton(q1, q0), v),
                                             gimbal::rotateSandwich(q1, gimbal::rotateSandwich(q0, v)), 1e-14));
        ASSERT_TRUE(gimbal_test::matricesNear(gimbal::quatToMatrix(gimbal::hamilton(q1, q0)),
                                              gimbal::quatToMatrix(q1) * gimbal::quatToMatrix(q0), 1e-14));
    }
}
