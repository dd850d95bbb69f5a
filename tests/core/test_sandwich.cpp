// The sandwich q·p·q⁻¹ step by step (core/sandwich.h), each step against a
// construction of its own: the lecture's matrix R_q typed out, Rodrigues'
// formula for the half turn of q·p, the dot product for its w part, and the
// inverse checked by multiplying back, for unit and non-unit q alike.
#include <cmath>
#include <random>
#include <string>

#include "core/angles.h"
#include "core/sandwich.h"
#include "test_support.h"

using gimbal::kPi;
using gimbal::Quat;
using gimbal_test::lectureMatrix;
using gimbal_test::str;

namespace {

// v turned by `angleRad` about the unit axis u (Rodrigues).
glm::dvec3 turned(const glm::dvec3& u, double angleRad, const glm::dvec3& v) {
    return v * std::cos(angleRad) + glm::cross(u, v) * std::sin(angleRad) +
           u * glm::dot(u, v) * (1.0 - std::cos(angleRad));
}

struct Case {
    glm::dvec3 axis;
    double angleRad;
    double scale;
    glm::dvec3 p;
};

// A few hundred axes, angles in (−2π, 2π), scales in [0.25, 4] and vectors, from a fixed seed.
std::vector<Case> cases() {
    std::mt19937_64 random(15);
    std::normal_distribution<double> normal;
    std::uniform_real_distribution<double> angle(-2.0 * kPi, 2.0 * kPi);
    std::uniform_real_distribution<double> logScale(std::log(0.25), std::log(4.0));
    std::vector<Case> out;
    for (int n = 0; n < 300; ++n) {
        const glm::dvec3 axis = glm::normalize(glm::dvec3(normal(random), normal(random), normal(random)));
        out.push_back({axis, angle(random), std::exp(logScale(random)),
                       glm::dvec3(normal(random), normal(random), normal(random))});
    }
    return out;
}

std::string what(const Case& c) {
    return "axis " + str(c.axis) + ", θ " + gimbal_test::fmt(c.angleRad) + " rad, s " + gimbal_test::fmt(c.scale) +
           ", p " + str(c.p);
}

}  // namespace

TEST(Sandwich, TheLecturesExampleTurnsXToMinusZ) {
    // 90° about y (lecture.txt): q = (cos π/4, 0, sin π/4, 0), and x̂ goes to −ẑ as Ry(π/2) says.
    const gimbal::SandwichSteps steps = gimbal::sandwichSteps({0, 1, 0}, kPi / 2.0, 1.0, {1, 0, 0});
    const double h = std::sqrt(0.5);
    EXPECT_TRUE(gimbal_test::quatsNear(steps.q, Quat(h, 0, h, 0), 2e-16));
    EXPECT_TRUE(gimbal_test::quatsNear(steps.left, Quat(0, h, 0, -h), 2e-16)) << "q·p: x̂ turned by 45°";
    EXPECT_TRUE(gimbal_test::quatsNear(steps.rotated, Quat(0, 0, 0, -1), 1e-15)) << "q·p·q⁻¹: x̂ turned by 90°";
}

TEST(Sandwich, QpqInverseIsTheLecturesMatrixTimesPForAnyScale) {
    for (const Case& c : cases()) {
        const gimbal::SandwichSteps steps = gimbal::sandwichSteps(c.axis, c.angleRad, c.scale, c.p);
        const Quat unit = gimbal::quatFromAxisAngle(c.axis, c.angleRad);
        const glm::dvec3 expected = lectureMatrix(unit) * c.p;
        ASSERT_NEAR(steps.rotated.w, 0.0, 1e-14) << "q·p·q⁻¹ is pure, " << what(c);
        ASSERT_TRUE(gimbal_test::vectorsNear(gimbal::vectorPart(steps.rotated), expected, 1e-13)) << what(c);
        ASSERT_NEAR(glm::length(gimbal::vectorPart(steps.rotated)), glm::length(c.p), 1e-13)
            << "q·p·q⁻¹ keeps p's length, " << what(c);
    }
}

TEST(Sandwich, TheWPartOfQpIsMinusVDotP) {
    for (const Case& c : cases()) {
        const gimbal::SandwichSteps steps = gimbal::sandwichSteps(c.axis, c.angleRad, c.scale, c.p);
        const glm::dvec3 v = gimbal::vectorPart(steps.q);
        ASSERT_NEAR(steps.left.w, -glm::dot(v, c.p), 1e-14) << what(c);
        ASSERT_NEAR(steps.left.w, -c.scale * std::sin(0.5 * c.angleRad) * glm::dot(c.axis, c.p), 1e-13) << what(c);
    }
}

TEST(Sandwich, QpTurnsAVectorPerpendicularToTheAxisByHalfTheAngle) {
    for (const Case& c : cases()) {
        const glm::dvec3 across = c.p - glm::dot(c.p, c.axis) * c.axis;
        const gimbal::SandwichSteps steps = gimbal::sandwichSteps(c.axis, c.angleRad, c.scale, across);
        const glm::dvec3 expected = c.scale * turned(c.axis, 0.5 * c.angleRad, across);
        ASSERT_NEAR(steps.left.w, 0.0, 1e-13) << "p ⟂ u leaks nothing into w, " << what(c);
        ASSERT_TRUE(gimbal_test::vectorsNear(gimbal::vectorPart(steps.left), expected, 1e-13))
            << "q·p = ‖q‖ · (p turned by θ/2), " << what(c);
        ASSERT_NEAR(steps.norm, c.scale, 1e-15) << what(c);
    }
}

TEST(Sandwich, QpqConjugateIsTheNormSquaredTimesQpqInverse) {
    for (const Case& c : cases()) {
        const gimbal::SandwichSteps steps = gimbal::sandwichSteps(c.axis, c.angleRad, c.scale, c.p);
        const double n2 = c.scale * c.scale;
        ASSERT_NEAR(steps.conjugated.w, 0.0, 1e-12) << what(c);
        ASSERT_TRUE(gimbal_test::quatsNear(steps.conjugated, n2 * steps.rotated, 1e-12 * n2)) << what(c);
        ASSERT_NEAR(glm::length(gimbal::vectorPart(steps.conjugated)), n2 * glm::length(c.p), 1e-12 * n2) << what(c);
    }
}

TEST(Sandwich, TheInverseOfANonUnitQMultipliesBackToOne) {
    for (const Case& c : cases()) {
        const gimbal::SandwichSteps steps = gimbal::sandwichSteps(c.axis, c.angleRad, c.scale, c.p);
        ASSERT_TRUE(gimbal_test::quatsNear(gimbal::hamilton(steps.inverse, steps.q), Quat(1, 0, 0, 0), 1e-15))
            << "q⁻¹·q, " << what(c);
        ASSERT_TRUE(gimbal_test::quatsNear(gimbal::hamilton(steps.q, steps.inverse), Quat(1, 0, 0, 0), 1e-15))
            << "q·q⁻¹, " << what(c);
        // The conjugate multiplies back to ‖q‖², not 1.
        ASSERT_TRUE(gimbal_test::quatsNear(gimbal::hamilton(steps.q, steps.conjugate), Quat(c.scale * c.scale, 0, 0, 0),
                                           1e-14 * c.scale * c.scale))
            << "q·q*, " << what(c);
    }
}
