// Quaternion basics: normalisation errors, the canonical sign, Shepperd's
// matrix → quaternion conversion in every trace region, the double cover.
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "core/euler.h"
#include "core/quaternion.h"
#include "test_support.h"

using gimbal::kPi;
using gimbal::Quat;
using gimbal_test::str;

namespace {

// Rodrigues' formula, I + sin θ·K + (1 − cos θ)·K², an independent construction.
glm::dmat3 rodrigues(const glm::dvec3& unitAxis, double angleRad) {
    const glm::dmat3 k =
        gimbal_test::fromRows(0, -unitAxis.z, unitAxis.y, unitAxis.z, 0, -unitAxis.x, -unitAxis.y, unitAxis.x, 0);
    return glm::dmat3(1.0) + std::sin(angleRad) * k + (1.0 - std::cos(angleRad)) * (k * k);
}

bool isCanonical(const Quat& q) {
    if (q.w > 0.0) return true;
    if (q.w < 0.0 || std::signbit(q.w)) return false;
    for (int i = 0; i < 3; ++i)
        if (q[i] != 0.0) return q[i] > 0.0;
    return true;
}

}  // namespace

TEST(QuaternionNormalized, ZeroIsAnErrorNotIdentity) {
    const auto r = gimbal::normalized(Quat(0.0, 0.0, 0.0, 0.0));
    EXPECT_FALSE(r.ok()) << "normalising (0, 0, 0, 0) must fail, GLM would return the identity";
    EXPECT_FALSE(r.error().empty()) << "the failure must carry a message";
    EXPECT_FALSE(gimbal::normalized(Quat(-0.0, 0.0, -0.0, 0.0)).ok()) << "negative zeros";
}

TEST(QuaternionNormalized, NonFiniteIsAnError) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 4; ++i) {
        for (double bad : {nan, inf, -inf}) {
            Quat q(1.0, 0.0, 0.0, 0.0);
            q[i] = bad;
            const auto r = gimbal::normalized(q);
            EXPECT_FALSE(r.ok()) << "normalising " << str(q) << " must fail";
            EXPECT_FALSE(r.error().empty()) << "no message for " << str(q);
        }
    }
}

TEST(QuaternionNormalized, DividesByTheNorm) {
    const auto r = gimbal::normalized(Quat(1.0, 2.0, 3.0, 4.0));
    ASSERT_TRUE(r.ok()) << r.error();
    const double n = std::sqrt(30.0);
    EXPECT_TRUE(gimbal_test::quatsNear(r.value(), Quat(1.0 / n, 2.0 / n, 3.0 / n, 4.0 / n), 1e-16));
    const auto two = gimbal::normalized(Quat(-2.0, 0.0, 0.0, 0.0));
    ASSERT_TRUE(two.ok()) << two.error();
    EXPECT_TRUE(gimbal_test::quatsNear(two.value(), Quat(-1.0, 0.0, 0.0, 0.0), 0.0)) << "no sign change";
}

// Finite, non-zero quaternions whose squared norm under- or overflows are still
// rotations: normalising them must succeed, not report "zero" or "non-finite".
TEST(QuaternionNormalized, TinyAndHugeButFiniteSucceed) {
    const struct {
        Quat q;
        Quat expected;
    } cases[] = {
        {Quat(1e-200, 0.0, 0.0, 0.0), Quat(1.0, 0.0, 0.0, 0.0)},
        {Quat(0.0, 3e-170, 0.0, 4e-170), Quat(0.0, 0.6, 0.0, 0.8)},
        {Quat(5e-324, 0.0, 0.0, 0.0), Quat(1.0, 0.0, 0.0, 0.0)},
        {Quat(1e200, -1e200, 1e200, 1e200), Quat(0.5, -0.5, 0.5, 0.5)},
        {Quat(std::numeric_limits<double>::max(), 0.0, 0.0, 0.0), Quat(1.0, 0.0, 0.0, 0.0)},
    };
    for (const auto& c : cases) {
        const auto r = gimbal::normalized(c.q);
        ASSERT_TRUE(r.ok()) << "normalising " << str(c.q) << " failed: " << r.error();
        EXPECT_TRUE(gimbal_test::quatsNear(r.value(), c.expected, 1e-15)) << "normalising " << str(c.q);
    }
}

TEST(QuaternionNorm, IsTheSquareRootOfTheSumOfSquares) {
    // The lecture prints ‖q‖ = w² + x² + y² + z²; the norm is its square root.
    EXPECT_EQ(gimbal::norm(Quat(1.0, 1.0, 1.0, 1.0)), 2.0);
    EXPECT_EQ(gimbal::norm(Quat(0.0, 3.0, 0.0, 4.0)), 5.0);
    EXPECT_EQ(gimbal::norm(Quat(1.0, 0.0, 0.0, 0.0)), 1.0);
}

TEST(QuaternionConjugate, NegatesTheVectorPart) {
    const Quat c = gimbal::conjugate(Quat(1.0, 2.0, -3.0, 4.0));
    EXPECT_TRUE(gimbal_test::quatsNear(c, Quat(1.0, -2.0, 3.0, -4.0), 0.0)) << str(c);
}

TEST(QuaternionCanonical, FixedCases) {
    const struct {
        Quat in;
        Quat expected;
    } cases[] = {
        {Quat(1, 0, 0, 0), Quat(1, 0, 0, 0)},
        {Quat(-1, 0, 0, 0), Quat(1, 0, 0, 0)},
        {Quat(-0.5, 0.5, -0.5, 0.5), Quat(0.5, -0.5, 0.5, -0.5)},
        {Quat(0.5, -0.5, -0.5, -0.5), Quat(0.5, -0.5, -0.5, -0.5)},
        // w = 0: the first non-zero of x, y, z decides.
        {Quat(0, -1, 0, 0), Quat(0, 1, 0, 0)},
        {Quat(0, 0, -1, 0), Quat(0, 0, 1, 0)},
        {Quat(0, 0, 0, -1), Quat(0, 0, 0, 1)},
        {Quat(0, 0, -0.6, 0.8), Quat(0, 0, 0.6, -0.8)},
        {Quat(0, 0.6, -0.8, 0), Quat(0, 0.6, -0.8, 0)},
        {Quat(0, -0.6, 0.8, 0), Quat(0, 0.6, -0.8, 0)},
        {Quat(0, 0, 0.6, -0.8), Quat(0, 0, 0.6, -0.8)},
        {Quat(-0.0, -1, 0, 0), Quat(0, 1, 0, 0)},
        {Quat(0, -0.0, -1, 0), Quat(0, 0, 1, 0)},
    };
    for (const auto& c : cases) {
        const Quat got = gimbal::canonical(c.in);
        EXPECT_TRUE(gimbal_test::quatsNear(got, c.expected, 0.0)) << "canonical" << str(c.in);
        EXPECT_TRUE(isCanonical(got)) << "canonical" << str(c.in) << " = " << str(got)
                                      << " breaks the rules (w ≥ 0, +0 not −0; w = 0: first non-zero positive)";
    }
}

TEST(QuaternionCanonical, QAndMinusQGiveTheSameForm) {
    std::mt19937_64 rng(11);
    std::vector<Quat> qs;
    for (int n = 0; n < 2000; ++n) qs.push_back(gimbal_test::randomUnitQuat(rng));
    // Rotations by π (w = 0) about random and coordinate axes.
    for (int n = 0; n < 200; ++n) {
        const glm::dvec3 u = gimbal_test::randomUnitVector(rng);
        qs.push_back(Quat(0.0, u.x, u.y, u.z));
    }
    qs.push_back(Quat(0, 0, 0.6, 0.8));
    qs.push_back(Quat(0, 0, 0, 1));
    for (const Quat& q : qs) {
        const Quat a = gimbal::canonical(q);
        const Quat b = gimbal::canonical(-q);
        ASSERT_TRUE(gimbal_test::quatsNear(a, b, 0.0)) << "canonical(q) != canonical(−q) for q = " << str(q);
        ASSERT_TRUE(isCanonical(a)) << "canonical" << str(q) << " = " << str(a);
        const bool same = gimbal_test::quatsNear(a, q, 0.0);
        const bool negated = gimbal_test::quatsNear(a, -q, 0.0);
        ASSERT_TRUE(same || negated) << "canonical" << str(q) << " = " << str(a) << " is neither q nor −q";
    }
}

// Shepperd's method picks the largest of w², x², y², z²: check each region,
// including rotations near 0 (w dominant), near 180° about x, y and z (x, y or z
// dominant) and near 180° about diagonal axes (ties between components).
TEST(MatrixToQuat, AccurateInEveryTraceRegion) {
    const double r2 = 1.0 / std::sqrt(2.0);
    const double r3 = 1.0 / std::sqrt(3.0);
    const std::vector<glm::dvec3> axes = {{1, 0, 0},    {0, 1, 0},     {0, 0, 1},      {-1, 0, 0},     {0, 0, -1},
                                          {r2, r2, 0},  {r2, 0, r2},   {0, r2, r2},    {r2, -r2, 0},   {0, -r2, r2},
                                          {r3, r3, r3}, {-r3, r3, r3}, {r3, -r3, -r3}, {0.6, 0.0, 0.8}};
    const std::vector<double> angles = {0.0, 1e-12,      1e-8,       1e-3,       0.5, kPi / 2,
                                        2.5, kPi - 1e-2, kPi - 1e-6, kPi - 1e-9, kPi};
    double worst = 0.0;
    for (const glm::dvec3& axis : axes) {
        for (double angle : angles) {
            const glm::dmat3 r = rodrigues(axis, angle);
            const Quat q = gimbal::matrixToQuat(r);
            const std::string what = "axis " + str(axis) + ", angle " + gimbal_test::fmt(angle) + " rad";
            EXPECT_NEAR(gimbal_test::length4(q), 1.0, 1e-15) << what;
            EXPECT_TRUE(isCanonical(q)) << what << ": " << str(q);
            const glm::dmat3 back = gimbal::quatToMatrix(q);
            worst = std::fmax(worst, gimbal_test::maxAbsDiff(back, r));
            EXPECT_TRUE(gimbal_test::matricesNear(back, r, 1e-12)) << "quatToMatrix(matrixToQuat(R)), " << what;
            // And the quaternion itself, up to the sign: (cos θ/2, sin θ/2·u).
            const double s = std::sin(0.5 * angle);
            const Quat expected(std::cos(0.5 * angle), s * axis.x, s * axis.y, s * axis.z);
            const Quat signedQ = gimbal_test::dot4(q, expected) < 0.0 ? -q : q;
            EXPECT_TRUE(gimbal_test::quatsNear(signedQ, expected, 1e-12)) << what;
        }
    }
    std::cout << "[ matrixToQuat ] worst |quatToMatrix(matrixToQuat(R)) − R| over the trace regions: " << worst << "\n";
    testing::Test::RecordProperty("worst_matrix_round_trip", gimbal_test::fmt(worst));
}

TEST(MatrixToQuat, RandomRotations) {
    std::mt19937_64 rng(5);
    for (int n = 0; n < 5000; ++n) {
        const Quat q = gimbal_test::randomUnitQuat(rng);
        const glm::dmat3 r = gimbal::quatToMatrix(q);
        const Quat back = gimbal::matrixToQuat(r);
        ASSERT_LT(gimbal_test::rotationDistance(back, q), 1e-14) << "q = " << str(q) << ", got " << str(back);
        ASSERT_TRUE(gimbal_test::matricesNear(gimbal::quatToMatrix(back), r, 1e-14)) << "q = " << str(q);
    }
}

// A matrix that is only nearly a rotation (off by 1e-4) still yields a unit
// quaternion, within O(1e-4) of the rotation.
TEST(MatrixToQuat, NormalisesNearRotations) {
    const glm::dmat3 r = 1.0001 * rodrigues({0.6, 0.0, 0.8}, 1.0);
    const Quat q = gimbal::matrixToQuat(r);
    EXPECT_NEAR(gimbal_test::length4(q), 1.0, 1e-15) << str(q);
    EXPECT_LT(gimbal_test::rotationDistance(q, gimbal::quatFromAxisAngle({0.6, 0.0, 0.8}, 1.0)), 1e-4);
}

// q and −q are the same rotation: the same matrix (entries are products of two
// components, so exactly equal) and the same Euler angles in every convention.
TEST(DoubleCover, SameMatrixAndSameEulerAngles) {
    std::mt19937_64 rng(99);
    for (int n = 0; n < 500; ++n) {
        const Quat q = gimbal_test::randomUnitQuat(rng);
        ASSERT_TRUE(gimbal_test::matricesNear(gimbal::quatToMatrix(q), gimbal::quatToMatrix(-q), 0.0))
            << "q = " << str(q);
        for (const gimbal::EulerSeq& seq : gimbal::EulerSeq::all()) {
            const gimbal::EulerAngles a = gimbal::quatToEuler(seq, q);
            const gimbal::EulerAngles b = gimbal::quatToEuler(seq, -q);
            ASSERT_EQ(a.gimbalLock, b.gimbalLock) << seq.name() << ", q = " << str(q);
            for (int i = 0; i < 3; ++i)
                ASSERT_NEAR(gimbal::wrapAngleRad(a.anglesRad[i] - b.anglesRad[i]), 0.0, 1e-12)
                    << seq.name() << " angle a" << i + 1 << " differs for q and −q, q = " << str(q) << ": "
                    << gimbal_test::degStr(a.anglesRad) << " vs " << gimbal_test::degStr(b.anglesRad);
        }
    }
}

TEST(QuatAbout, EqualsAxisAngleWithTheUnitAxis) {
    for (gimbal::Axis axis : {gimbal::Axis::X, gimbal::Axis::Y, gimbal::Axis::Z})
        for (double a : {0.0, 0.3, -1.0, kPi, 5.0}) {
            EXPECT_TRUE(gimbal_test::quatsNear(gimbal::quatAbout(axis, a),
                                               gimbal::quatFromAxisAngle(gimbal::unitVector(axis), a), 0.0))
                << "axis " << gimbal::axisLetter(axis) << ", angle " << a;
            EXPECT_TRUE(gimbal_test::matricesNear(gimbal::quatToMatrix(gimbal::quatAbout(axis, a)),
                                                  gimbal::rotAbout(axis, a), 1e-15))
                << "R_q of quatAbout(" << gimbal::axisLetter(axis) << ", " << a << ") against the basic rotation";
        }
}

TEST(AngleBetween, MatchesIndependentDistanceAndStaysAccurateWhenClose) {
    std::mt19937_64 rng(3);
    for (int n = 0; n < 2000; ++n) {
        const Quat a = gimbal_test::randomUnitQuat(rng);
        const Quat b = gimbal_test::randomUnitQuat(rng);
        const double angle = gimbal::angleBetween(a, b);
        ASSERT_NEAR(angle, gimbal_test::rotationDistance(a, b), 1e-13) << str(a) << " and " << str(b);
        ASSERT_GE(angle, 0.0);
        ASSERT_LE(angle, kPi);
        ASSERT_NEAR(gimbal::angleBetween(a, -b), angle, 1e-13) << "sign of b must not matter";
        ASSERT_NEAR(gimbal::angleBetween(b, a), angle, 1e-13) << "must be symmetric";
    }
    const Quat q = gimbal::quatFromAxisAngle({0.6, 0.0, 0.8}, 2.0);
    for (double tiny : {1e-6, 1e-9, 1e-12}) {
        const Quat p = gimbal::hamilton(gimbal::quatAbout(gimbal::Axis::Y, tiny), q);
        // p itself is only stored to ~1e-16 per component; acos(|q·p|) would be ~1e-8 off.
        EXPECT_NEAR(gimbal::angleBetween(q, p), tiny, 1e-6 * tiny + 1e-15) << "rotations " << tiny << " rad apart";
    }
    EXPECT_EQ(gimbal::angleBetween(q, q), 0.0);
}

// q·p·q* against q·p·q⁻¹ for a quaternion that is not unit (quaternion LERP's
// q_t): the conjugate scales p by ‖q‖², the inverse does not; both turn it the
// same way, and conjugateSandwichMatrix is the first as a matrix.
TEST(Quaternion, ConjugateSandwichScalesByTheNormSquared) {
    std::mt19937_64 rng(1516);
    for (int n = 0; n < 200; ++n) {
        const double length = gimbal_test::uniform(rng, 0.05, 2.0);
        const Quat q = length * gimbal_test::randomUnitQuat(rng);
        const glm::dvec3 p = gimbal_test::uniform(rng, 0.1, 3.0) * gimbal_test::randomUnitVector(rng);
        // Hamilton products written out here, not through the helpers.
        const Quat pq(0.0, p.x, p.y, p.z);
        const Quat withConjugate = (q * pq) * Quat(q.w, -q.x, -q.y, -q.z);
        const glm::dvec3 scaled = gimbal::rotateSandwichConjugate(q, p);
        const glm::dvec3 turned = gimbal::rotateSandwich(q, p);
        EXPECT_NEAR(glm::length(scaled), length * length * glm::length(p), 1e-12 * glm::length(p));
        EXPECT_NEAR(glm::length(turned), glm::length(p), 1e-12 * glm::length(p));
        EXPECT_NEAR(withConjugate.w, 0.0, 1e-12);
        const glm::dvec3 byMatrix = gimbal::conjugateSandwichMatrix(q) * p;
        for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(scaled[i], withConjugate[i], 1e-12) << "component " << i;
            EXPECT_NEAR(byMatrix[i], scaled[i], 1e-12) << "component " << i;
            EXPECT_NEAR(scaled[i], length * length * turned[i], 1e-12) << "the same direction";
        }
    }
}
