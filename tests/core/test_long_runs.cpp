// test_long_runs.cpp — a quaternion composed a million times, as the window's
// quaternion view composes one small slider rotation per frame: with
// normalisation after every product it stays a unit quaternion to 1e-12 and
// follows the exact rotation; without, its norm drifts (printed, not hidden:
// docs/robustness.md quotes these lines).
#include <cmath>
#include <cstdio>
#include <random>

#include "core/quaternion.h"
#include "test_support.h"

namespace {

using gimbal::Quat;

constexpr int kSteps = 1'000'000;
// The contract of this test (the figure): 1e-12 is about 4500 double
// epsilons, far above what one normalisation leaves (a few epsilons), so the
// bound fails only if round-off accumulates across steps.
constexpr double kUnitTolerance = 1e-12;

Quat normalizedOrDie(const Quat& q) {
    auto n = gimbal::normalized(q);
    EXPECT_TRUE(n.ok());
    return n.ok() ? n.value() : q;
}

}  // namespace

TEST(LongRuns, OneStepComposedAMillionTimesStaysUnitAndOnTheExactRotation) {
    const glm::dvec3 axis = glm::normalize(glm::dvec3(1, 2, 3));
    const double stepRad = 0.001;
    const Quat step = gimbal::quatFromAxisAngle(axis, stepRad);
    Quat normalised(1, 0, 0, 0);
    Quat raw(1, 0, 0, 0);
    double worstNorm = 0.0;
    for (int i = 0; i < kSteps; ++i) {
        normalised = normalizedOrDie(step * normalised);  // "q then step" is step·q
        raw = step * raw;
        worstNorm = std::fmax(worstNorm, std::fabs(gimbal::norm(normalised) - 1.0));
    }
    // The exact result: the same axis, the whole angle at once (mod 4π, the
    // period of the quaternion's half angle).
    const Quat exact = gimbal::quatFromAxisAngle(axis, std::fmod(kSteps * stepRad, 4.0 * gimbal::kPi));
    const double angleError = gimbal::angleBetween(normalised, exact);
    const double rawNormError = std::fabs(gimbal::norm(raw) - 1.0);
    std::printf("[ long run ] %d products: normalised |‖q‖ − 1| worst %.3g, angle from the exact rotation %.3g rad;"
                " never normalised |‖q‖ − 1| = %.3g\n",
                kSteps, worstNorm, angleError, rawNormError);
    EXPECT_LE(worstNorm, kUnitTolerance);
    EXPECT_LT(angleError, 1e-9) << "composition must follow the rotation, not only stay unit";
}

TEST(LongRuns, RandomSliderMovementsComposedAMillionTimesStayUnit) {
    // Each frame a small rotation about a world axis, as a slider drag sends
    // them: alternating axes and sizes, so no error can cancel by symmetry.
    std::mt19937_64 random(42);
    std::uniform_real_distribution<double> angle(-0.05, 0.05);
    std::uniform_int_distribution<int> axis(0, 2);
    Quat q(1, 0, 0, 0);
    double worstNorm = 0.0;
    for (int i = 0; i < kSteps; ++i) {
        glm::dvec3 a(0.0);
        a[axis(random)] = 1.0;
        q = normalizedOrDie(gimbal::quatFromAxisAngle(a, angle(random)) * q);
        worstNorm = std::fmax(worstNorm, std::fabs(gimbal::norm(q) - 1.0));
    }
    std::printf("[ long run ] %d random slider rotations: normalised |‖q‖ − 1| worst %.3g\n", kSteps, worstNorm);
    EXPECT_LE(worstNorm, kUnitTolerance);
}
