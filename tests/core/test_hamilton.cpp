// The Hamilton product in both orders (core/hamilton.h), against constructions
// of its own: the lecture's 4×4 component formula typed out, the product of
// the two rotations' matrices (the lecture's R_q), the i, j, k table as the
// lecture states it, and the lecture's own pair of quarter turns.
#include <cmath>
#include <random>

#include "core/angles.h"
#include "core/hamilton.h"
#include "test_support.h"

using gimbal::kPi;
using gimbal::Quat;
using gimbal::QuatUnit;
using gimbal_test::lectureMatrix;
using gimbal_test::str;

namespace {

// lecture.txt, "Using transposes": q0·q1 row by row.
Quat lectureProduct(const Quat& q0, const Quat& q1) {
    const double w0 = q0.w, x0 = q0.x, y0 = q0.y, z0 = q0.z;
    const double w1 = q1.w, x1 = q1.x, y1 = q1.y, z1 = q1.z;
    return Quat(w0 * w1 - x0 * x1 - y0 * y1 - z0 * z1, w0 * x1 + x0 * w1 + y0 * z1 - z0 * y1,
                w0 * y1 - x0 * z1 + y0 * w1 + z0 * x1, w0 * z1 + x0 * y1 - y0 * x1 + z0 * w1);
}

Quat randomQuat(std::mt19937_64& random) {
    std::normal_distribution<double> normal;
    return Quat(normal(random), normal(random), normal(random), normal(random));
}

const Quat kA = gimbal::quatFromAxisAngle({0, 1, 0}, kPi / 2.0);  // 90° about y
const Quat kB = gimbal::quatFromAxisAngle({1, 0, 0}, kPi / 2.0);  // 90° about x

}  // namespace

TEST(Hamilton, TermsAddUpToTheLecturesComponentFormula) {
    std::mt19937_64 random(18);
    for (int n = 0; n < 300; ++n) {
        const Quat q0 = randomQuat(random);
        const Quat q1 = randomQuat(random);
        const gimbal::HamiltonTerms terms = gimbal::hamiltonTerms(q0, q1);
        ASSERT_TRUE(gimbal_test::quatsNear(terms.product, lectureProduct(q0, q1), 1e-14))
            << str(q0) << " · " << str(q1);
        ASSERT_TRUE(gimbal_test::quatsNear(terms.product, gimbal::hamilton(q0, q1), 1e-14))
            << str(q0) << " · " << str(q1);
        ASSERT_NEAR(terms.scalars, q0.w * q1.w, 1e-15);
        ASSERT_NEAR(terms.dot, q0.x * q1.x + q0.y * q1.y + q0.z * q1.z, 1e-14);
    }
}

TEST(Hamilton, TheProductsMatrixIsTheMatricesProductInTheSameOrder) {
    std::mt19937_64 random(19);
    for (int n = 0; n < 300; ++n) {
        const Quat a = gimbal::normalized(randomQuat(random)).value();
        const Quat b = gimbal::normalized(randomQuat(random)).value();
        const Quat ab = gimbal::hamiltonTerms(a, b).product;
        const Quat ba = gimbal::hamiltonTerms(b, a).product;
        // R(a·b) = R(a)·R(b): b turns first, then a.
        ASSERT_TRUE(gimbal_test::matricesNear(lectureMatrix(ab), lectureMatrix(a) * lectureMatrix(b), 1e-14))
            << str(a) << " · " << str(b);
        ASSERT_TRUE(gimbal_test::matricesNear(lectureMatrix(ba), lectureMatrix(b) * lectureMatrix(a), 1e-14))
            << str(b) << " · " << str(a);
    }
}

TEST(Hamilton, TheUnitsMultiplyAsTheLecturesTable) {
    const Quat one(1, 0, 0, 0);
    const Quat i = gimbal::unitQuat(QuatUnit::I);
    const Quat j = gimbal::unitQuat(QuatUnit::J);
    const Quat k = gimbal::unitQuat(QuatUnit::K);
    EXPECT_TRUE(gimbal_test::quatsNear(gimbal::unitQuat(QuatUnit::One), one, 0.0));
    EXPECT_TRUE(gimbal_test::quatsNear(i, Quat(0, 1, 0, 0), 0.0));
    EXPECT_TRUE(gimbal_test::quatsNear(j, Quat(0, 0, 1, 0), 0.0));
    EXPECT_TRUE(gimbal_test::quatsNear(k, Quat(0, 0, 0, 1), 0.0));
    const auto times = [](const Quat& q0, const Quat& q1) { return gimbal::hamiltonTerms(q0, q1).product; };
    // Rows i, j, k times columns i, j, k, exactly.
    const Quat table[3][3] = {{-one, k, -j}, {-k, -one, i}, {j, -i, -one}};
    const Quat units[3] = {i, j, k};
    for (int row = 0; row < 3; ++row)
        for (int column = 0; column < 3; ++column)
            EXPECT_TRUE(gimbal_test::quatsNear(times(units[row], units[column]), table[row][column], 0.0))
                << "row " << row << ", column " << column;
    EXPECT_TRUE(gimbal_test::quatsNear(times(times(i, j), k), -one, 0.0)) << "ijk = −1";
    EXPECT_TRUE(gimbal_test::quatsNear(times(i, j), k, 0.0)) << "ij = k";
    EXPECT_TRUE(gimbal_test::quatsNear(times(j, i), -k, 0.0)) << "ji = −k";
}

TEST(Hamilton, TheLecturesQuarterTurnsDoNotCommute) {
    const Quat ab = gimbal::hamiltonTerms(kA, kB).product;
    const Quat ba = gimbal::hamiltonTerms(kB, kA).product;
    // (½, ½, ½, −½) and (½, ½, ½, ½): the cross product's sign is all that differs.
    EXPECT_TRUE(gimbal_test::quatsNear(ab, Quat(0.5, 0.5, 0.5, -0.5), 1e-15)) << str(ab);
    EXPECT_TRUE(gimbal_test::quatsNear(ba, Quat(0.5, 0.5, 0.5, 0.5), 1e-15)) << str(ba);
    // Their 4D dot product is ½: the rotation from one to the other is 2·acos ½ = 120°.
    EXPECT_NEAR(gimbal::radToDeg(gimbal::angleBetween(ab, ba)), 120.0, 1e-9);
    // a·b: x̂ turned about x first stays x̂, then 90° about y takes it to −ẑ.
    EXPECT_TRUE(gimbal_test::vectorsNear(lectureMatrix(ab) * glm::dvec3(1, 0, 0), {0, 0, -1}, 1e-15));
    // b·a: x̂ about y first goes to −ẑ, then 90° about x takes it to ŷ.
    EXPECT_TRUE(gimbal_test::vectorsNear(lectureMatrix(ba) * glm::dvec3(1, 0, 0), {0, 1, 0}, 1e-15));
}

TEST(Hamilton, TurnsAboutOneAxisCommute) {
    std::mt19937_64 random(20);
    for (int n = 0; n < 100; ++n) {
        const glm::dvec3 axis = gimbal_test::randomUnitVector(random);
        const Quat a = gimbal::quatFromAxisAngle(axis, gimbal_test::uniform(random, -2.0 * kPi, 2.0 * kPi));
        const Quat b = gimbal::quatFromAxisAngle(axis, gimbal_test::uniform(random, -2.0 * kPi, 2.0 * kPi));
        const gimbal::HamiltonTerms ab = gimbal::hamiltonTerms(a, b);
        ASSERT_TRUE(gimbal_test::vectorsNear(ab.cross, glm::dvec3(0.0), 1e-15)) << str(axis);
        ASSERT_TRUE(gimbal_test::quatsNear(ab.product, gimbal::hamiltonTerms(b, a).product, 1e-15)) << str(axis);
    }
}

TEST(EnteredQuat, NumbersAreNormalisedAndZeroFallsBackToTheIdentity) {
    const gimbal::EnteredQuat twice = gimbal::enteredQuat(Quat(0, 0, 2, 0));
    EXPECT_TRUE(twice.usable);
    EXPECT_DOUBLE_EQ(twice.norm, 2.0);
    EXPECT_TRUE(gimbal_test::quatsNear(twice.unit, Quat(0, 0, 1, 0), 0.0));
    const gimbal::EnteredQuat zero = gimbal::enteredQuat(Quat(0, 0, 0, 0));
    EXPECT_FALSE(zero.usable);
    EXPECT_EQ(zero.norm, 0.0);
    EXPECT_TRUE(gimbal_test::quatsNear(zero.unit, Quat(1, 0, 0, 0), 0.0));
    const gimbal::EnteredQuat notFinite = gimbal::enteredQuat(Quat(NAN, 0, 0, 0));
    EXPECT_FALSE(notFinite.usable);
    EXPECT_TRUE(gimbal_test::quatsNear(notFinite.unit, Quat(1, 0, 0, 0), 0.0));
}
