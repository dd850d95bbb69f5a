// The unit quaternions drawn in R³ (core/stereographic.h): the projection
// from each pole against its inverse, against tan(θ/4)·u built from the
// definition of q, against inversion for −q, and against the geometry of
// circles (a circle of S³ is a circle of R³, one through the pole a line);
// the double cover; and where the four interpolations lie on S³.
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <random>
#include <vector>

#include "core/angles.h"
#include "core/euler.h"
#include "core/stereographic.h"
#include "test_support.h"

using gimbal::degToRad;
using gimbal::kPi;
using gimbal::kSpherePoleNames;
using gimbal::Quat;
using gimbal::SpherePath;
using gimbal::SpherePole;
using gimbal::stereographic;
using gimbal_test::dot4;
using gimbal_test::length4;
using gimbal_test::str;

namespace {

constexpr std::array<SpherePole, 4> kPoles{SpherePole::MinusOne, SpherePole::MinusI, SpherePole::MinusJ,
                                           SpherePole::MinusK};

// The pole's component of q, (w, x, y, z) by index, read here rather than
// by the code under test.
double poleSide(const Quat& q, SpherePole pole) {
    switch (pole) {
        case SpherePole::MinusOne: return q.w;
        case SpherePole::MinusI: return q.x;
        case SpherePole::MinusJ: return q.y;
        case SpherePole::MinusK: return q.z;
    }
    return 0.0;
}

glm::dvec3 projected(const Quat& q, SpherePole pole) {
    const std::optional<glm::dvec3> p = stereographic(q, pole);
    EXPECT_TRUE(p.has_value()) << str(q) << " from " << kSpherePoleNames.nameOf(pole);
    return p.value_or(glm::dvec3(0.0));
}

Quat scaled(const Quat& q, double s) { return Quat(q.w * s, q.x * s, q.y * s, q.z * s); }
Quat plus(const Quat& a, const Quat& b) { return Quat(a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z); }

// Two orthonormal 4-vectors by Gram–Schmidt from two random ones.
std::pair<Quat, Quat> randomPlane(std::mt19937_64& rng) {
    const Quat a = gimbal_test::randomUnitQuat(rng);
    Quat b = gimbal_test::randomUnitQuat(rng);
    b = plus(b, scaled(a, -dot4(a, b)));
    return {a, scaled(b, 1.0 / length4(b))};
}

// The circle through three points of R³: its centre (in their plane) and
// radius, from the perpendicular bisectors.
struct Circle {
    glm::dvec3 centre{0.0};
    double radius = 0.0;
    glm::dvec3 normal{0.0};
};

Circle circleThrough(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    const glm::dvec3 u = b - a;
    const glm::dvec3 v = c - a;
    const glm::dvec3 n = glm::cross(u, v);
    const double n2 = glm::dot(n, n);
    const glm::dvec3 centre = a + (glm::dot(u, u) * glm::cross(v, n) + glm::dot(v, v) * glm::cross(n, u)) / (2.0 * n2);
    return {centre, glm::length(a - centre), n / std::sqrt(n2)};
}

// Every point on the circle through the first three, in its plane.
testing::AssertionResult concyclic(const std::vector<glm::dvec3>& points, double tolerance) {
    const Circle circle = circleThrough(points[0], points[points.size() / 3], points[2 * points.size() / 3]);
    for (const glm::dvec3& p : points) {
        const double offPlane = std::abs(glm::dot(p - circle.centre, circle.normal));
        const double offCircle = std::abs(glm::length(p - circle.centre) - circle.radius);
        if (offPlane > tolerance * circle.radius || offCircle > tolerance * circle.radius)
            return testing::AssertionFailure() << gimbal_test::str(p) << " is " << offPlane << " off the plane and "
                                               << offCircle << " off the circle of radius " << circle.radius;
    }
    return testing::AssertionSuccess();
}

testing::AssertionResult collinear(const std::vector<glm::dvec3>& points, double tolerance) {
    const glm::dvec3 a = points.front();
    const glm::dvec3 along = glm::normalize(points.back() - a);
    const double scale = glm::length(points.back() - a);
    for (const glm::dvec3& p : points) {
        const glm::dvec3 d = p - a;
        const double off = glm::length(d - glm::dot(d, along) * along);
        if (off > tolerance * scale)
            return testing::AssertionFailure() << gimbal_test::str(p) << " is " << off << " off the line";
    }
    return testing::AssertionSuccess();
}

// How far q lies from the plane of R⁴ spanned by the orthonormal a and b.
double offPlane(const Quat& q, const Quat& a, const Quat& b) {
    const Quat rest = plus(q, plus(scaled(a, -dot4(q, a)), scaled(b, -dot4(q, b))));
    return length4(rest);
}

}  // namespace

TEST(Stereographic, TheInverseUndoesItFromEveryPole) {
    std::mt19937_64 rng(2718);
    for (SpherePole pole : kPoles) {
        SCOPED_TRACE(std::string("from ") + kSpherePoleNames.nameOf(pole));
        for (int n = 0; n < 500; ++n) {
            const Quat q = gimbal_test::randomUnitQuat(rng);
            if (poleSide(q, pole) < -0.99) continue;  // far out, where p has few digits left
            const Quat back = gimbal::inverseStereographic(projected(q, pole), pole);
            ASSERT_TRUE(gimbal_test::quatsNear(back, q, 1e-13));
        }
        for (int n = 0; n < 500; ++n) {
            const glm::dvec3 p = gimbal_test::randomUnitVector(rng) * gimbal_test::uniform(rng, 0.0, 10.0);
            const Quat q = gimbal::inverseStereographic(p, pole);
            ASSERT_NEAR(length4(q), 1.0, 1e-15) << str(q);
            ASSERT_TRUE(gimbal_test::vectorsNear(projected(q, pole), p, 1e-13 * std::max(1.0, glm::dot(p, p))));
        }
        // The pole itself has no image; its antipode is the centre.
        EXPECT_FALSE(stereographic(gimbal::poleQuat(pole), pole).has_value());
        EXPECT_TRUE(gimbal_test::vectorsNear(projected(-gimbal::poleQuat(pole), pole), glm::dvec3(0.0), 0.0));
    }
}

// From −1, q = (cos θ/2, sin θ/2·u) lands at tan(θ/4)·u: the centre for the
// identity, the unit sphere for the 180° turns, outside it beyond them.
TEST(Stereographic, FromMinusOneAPointIsItsAxisTimesTheTangentOfAQuarterOfItsAngle) {
    std::mt19937_64 rng(1618);
    for (int n = 0; n < 1000; ++n) {
        const glm::dvec3 u = gimbal_test::randomUnitVector(rng);
        const double theta = gimbal_test::uniform(rng, -degToRad(350.0), degToRad(350.0));
        const Quat q(std::cos(0.5 * theta), std::sin(0.5 * theta) * u.x, std::sin(0.5 * theta) * u.y,
                     std::sin(0.5 * theta) * u.z);
        ASSERT_TRUE(gimbal_test::vectorsNear(projected(q, SpherePole::MinusOne), std::tan(0.25 * theta) * u, 1e-12));
    }
    const Quat halfTurn(0.0, 0.0, 0.6, 0.8);  // 180° about (0, 0.6, 0.8)
    EXPECT_NEAR(glm::length(projected(halfTurn, SpherePole::MinusOne)), 1.0, 1e-15);
    EXPECT_TRUE(gimbal_test::vectorsNear(projected(Quat(1, 0, 0, 0), SpherePole::MinusOne), glm::dvec3(0.0), 0.0));
}

// p(−q) = −p(q) / |p(q)|² from every pole: inversion in the unit sphere,
// then through the centre. From −1 one of q and −q is always in the ball.
TEST(Stereographic, MinusQIsQInvertedInTheUnitSphereAndMirroredThroughTheCentre) {
    std::mt19937_64 rng(1414);
    for (SpherePole pole : kPoles) {
        SCOPED_TRACE(std::string("from ") + kSpherePoleNames.nameOf(pole));
        for (int n = 0; n < 500; ++n) {
            const Quat q = gimbal_test::randomUnitQuat(rng);
            if (std::abs(poleSide(q, pole)) > 0.99) continue;
            const glm::dvec3 p = projected(q, pole);
            const glm::dvec3 inverted = -p / glm::dot(p, p);
            ASSERT_TRUE(gimbal_test::vectorsNear(projected(-q, pole), inverted, 1e-11 * glm::length(inverted)));
            ASSERT_LE(std::min(glm::length(p), glm::length(inverted)), 1.0 + 1e-12);
        }
    }
}

// Conformal: a circle of S³ (a great one, or a small one: a plane's cut)
// lands on one circle of R³, in one plane; one through the pole on a line.
TEST(Stereographic, CirclesOfS3BecomeCirclesAndThoseThroughThePoleLines) {
    std::mt19937_64 rng(1732);
    for (SpherePole pole : kPoles) {
        SCOPED_TRACE(std::string("from ") + kSpherePoleNames.nameOf(pole));
        for (int n = 0; n < 100; ++n) {
            const auto [a, b] = randomPlane(rng);
            // A small circle: centre c·m on a unit m ⟂ a, b, radius √(1 − c²).
            Quat m = gimbal_test::randomUnitQuat(rng);
            m = plus(m, plus(scaled(a, -dot4(m, a)), scaled(b, -dot4(m, b))));
            m = scaled(m, 1.0 / length4(m));
            const double c = n % 2 == 0 ? 0.0 : gimbal_test::uniform(rng, -0.8, 0.8);
            const double r = std::sqrt(1.0 - c * c);
            std::vector<glm::dvec3> points;
            for (int k = 0; k < 24; ++k) {
                const double phi = 2.0 * kPi * k / 24.0;
                const Quat q = plus(scaled(m, c), plus(scaled(a, r * std::cos(phi)), scaled(b, r * std::sin(phi))));
                if (poleSide(q, pole) < -0.95) continue;  // near the pole the image runs far out
                points.push_back(projected(q, pole));
            }
            ASSERT_GE(points.size(), 6u);
            ASSERT_TRUE(concyclic(points, 1e-9)) << (c == 0.0 ? "a great circle" : "a small circle");
        }
        // Great circles through the pole: the pole and one random point.
        for (int n = 0; n < 50; ++n) {
            const Quat e = -gimbal::poleQuat(pole);
            Quat b = gimbal_test::randomUnitQuat(rng);
            b = plus(b, scaled(e, -dot4(b, e)));
            b = scaled(b, 1.0 / length4(b));
            std::vector<glm::dvec3> points;
            for (int k = -10; k <= 10; ++k) {
                const double phi = 0.09 * kPi * k;  // up to 162° from the antipode of the pole
                points.push_back(projected(plus(scaled(e, std::cos(phi)), scaled(b, std::sin(phi))), pole));
            }
            ASSERT_TRUE(collinear(points, 1e-12));
        }
    }
}

// θ and θ + 360° are the same rotation but −q; θ + 720° is q again. From
// −i a turn about z is the unit circle of the (1, k) plane, walked once in
// 720°, q and −q at the ends of a diameter; from −1 it is the z axis.
TEST(DoubleCover, ThetaAndThetaPlus360DegreesGiveMinusQAndThetaPlus720GivesQ) {
    std::mt19937_64 rng(577);
    for (int n = 0; n < 200; ++n) {
        const glm::dvec3 u = gimbal_test::randomUnitVector(rng);
        const double theta = gimbal_test::uniform(rng, -2.0 * kPi, 2.0 * kPi);
        const Quat q = gimbal::quatFromAxisAngle(u, theta);
        ASSERT_TRUE(gimbal_test::quatsNear(gimbal::quatFromAxisAngle(u, theta + 2.0 * kPi), -q, 1e-14));
        ASSERT_TRUE(gimbal_test::quatsNear(gimbal::quatFromAxisAngle(u, theta + 4.0 * kPi), q, 1e-14));
        ASSERT_TRUE(gimbal_test::matricesNear(gimbal::quatToMatrix(gimbal::quatFromAxisAngle(u, theta + 2.0 * kPi)),
                                              gimbal::quatToMatrix(q), 1e-14));
    }
    const glm::dvec3 z(0.0, 0.0, 1.0);
    std::vector<glm::dvec3> circle;
    for (int deg = 0; deg < 720; deg += 15) {
        const double theta = degToRad(deg);
        const glm::dvec3 p = projected(gimbal::quatFromAxisAngle(z, theta), SpherePole::MinusI);
        ASSERT_TRUE(gimbal_test::vectorsNear(p, glm::dvec3(std::cos(0.5 * theta), 0.0, std::sin(0.5 * theta)), 1e-15))
            << deg << "°";
        ASSERT_TRUE(
            gimbal_test::vectorsNear(projected(-gimbal::quatFromAxisAngle(z, theta), SpherePole::MinusI), -p, 1e-15));
        circle.push_back(p);
        if (deg != 360) {  // q = −1 there: the pole
            const glm::dvec3 onAxis = projected(gimbal::quatFromAxisAngle(z, theta), SpherePole::MinusOne);
            ASSERT_TRUE(gimbal_test::vectorsNear(onAxis, glm::dvec3(0.0, 0.0, onAxis.z), 1e-15)) << deg << "°";
        }
    }
    EXPECT_TRUE(concyclic(circle, 1e-12));
}

// SLERP and NLERP lie on the great circle through the keyframes (the plane
// of qA and ±qB), Euler-LERP in general does not; quaternion LERP is the
// chord, shorter than 1 inside, and its image a straight segment.
TEST(SpherePaths, SlerpAndNlerpKeepToOneGreatCircleEulerLerpDoesNotAndLerpIsTheChord) {
    const gimbal::EulerSeq xyz = *gimbal::EulerSeq::parse("XYZ");
    const glm::dvec3 a = gimbal::degToRad(glm::dvec3(-90.0, 30.0, 90.0));
    const glm::dvec3 b = gimbal::degToRad(glm::dvec3(90.0, 150.0, 0.0));
    const Quat qa = gimbal::eulerToQuat(xyz, a);
    const Quat qb = gimbal::eulerToQuat(xyz, b);
    ASSERT_GT(dot4(qa, qb), 0.0) << "the shorter arc ends at qB itself";
    Quat across = plus(qb, scaled(qa, -dot4(qa, qb)));
    across = scaled(across, 1.0 / length4(across));
    constexpr int kSamples = 33;
    const auto samples = [&](SpherePath path) { return gimbal::sampleSpherePath(path, xyz, a, b, kSamples); };
    double eulerOff = 0.0;
    for (SpherePath path : gimbal::kSpherePaths) {
        const std::vector<Quat> points = samples(path);
        ASSERT_EQ(points.size(), static_cast<std::size_t>(kSamples));
        EXPECT_TRUE(gimbal_test::quatsNear(points.front(), qa, 1e-15));
        EXPECT_TRUE(gimbal_test::quatsNear(points.back(), qb, 1e-14));
        for (const Quat& q : points) {
            if (path == SpherePath::EulerLerp) eulerOff = std::max(eulerOff, offPlane(q, qa, across));
            if (path == SpherePath::EulerLerp || path == SpherePath::QuatLerp) continue;
            ASSERT_NEAR(length4(q), 1.0, 1e-15);
            ASSERT_LT(offPlane(q, qa, across), 1e-14) << str(q);
        }
    }
    EXPECT_GT(eulerOff, 0.1) << "Euler-LERP leaves the great circle";
    const std::vector<Quat> lerp = samples(SpherePath::QuatLerp);
    const std::vector<Quat> nlerp = samples(SpherePath::Nlerp);
    std::vector<glm::dvec3> chord;
    std::vector<glm::dvec3> arc;
    for (std::size_t k = 0; k < lerp.size(); ++k) {
        if (k > 0 && k + 1 < lerp.size()) {
            EXPECT_LT(length4(lerp[k]), 1.0);
        }
        EXPECT_TRUE(gimbal_test::quatsNear(nlerp[k], scaled(lerp[k], 1.0 / length4(lerp[k])), 1e-15));
        chord.push_back(projected(lerp[k], SpherePole::MinusOne));
        arc.push_back(projected(samples(SpherePath::Slerp)[k], SpherePole::MinusOne));
    }
    EXPECT_TRUE(collinear(chord, 1e-12));
    EXPECT_TRUE(concyclic(arc, 1e-10));
}

// A keyframe pair further apart than a quarter turn of S³: SLERP and NLERP
// end at −qB (the same rotation, the shorter way), Euler-LERP at qB.
TEST(SpherePaths, TheShorterArcEndsAtMinusBWhenTheKeyframesAreFarApartOnS3) {
    const gimbal::EulerSeq xyz = *gimbal::EulerSeq::parse("XYZ");
    const glm::dvec3 a(0.0);
    const glm::dvec3 b = gimbal::degToRad(glm::dvec3(90.0, 180.0, 90.0));
    const Quat qb = gimbal::eulerToQuat(xyz, b);
    ASSERT_LT(dot4(Quat(1, 0, 0, 0), qb), 0.0);
    EXPECT_TRUE(
        gimbal_test::quatsNear(gimbal::sampleSpherePath(SpherePath::EulerLerp, xyz, a, b, 9).back(), qb, 1e-14));
    EXPECT_TRUE(gimbal_test::quatsNear(gimbal::sampleSpherePath(SpherePath::Slerp, xyz, a, b, 9).back(), -qb, 1e-14));
    EXPECT_TRUE(gimbal_test::quatsNear(gimbal::sampleSpherePath(SpherePath::Nlerp, xyz, a, b, 9).back(), -qb, 1e-14));
}

// The arc goes where the 4-vectors lie, the long way too when they are more
// than a quarter turn apart, in steps no longer than asked.
TEST(GreatArc, JoinsTheTwoEndsAsTheyLieInStepsNoLongerThanAsked) {
    std::mt19937_64 rng(1123);
    for (int n = 0; n < 200; ++n) {
        const Quat q0 = gimbal_test::randomUnitQuat(rng);
        const Quat q1 = gimbal_test::randomUnitQuat(rng);
        const double step = degToRad(gimbal_test::uniform(rng, 1.0, 20.0));
        const std::vector<Quat> arc = gimbal::greatArc(q0, q1, step);
        ASSERT_GE(arc.size(), 2u);
        ASSERT_TRUE(gimbal_test::quatsNear(arc.front(), q0, 1e-15));
        ASSERT_TRUE(gimbal_test::quatsNear(arc.back(), q1, 1e-14));
        Quat across = plus(q1, scaled(q0, -dot4(q0, q1)));
        across = scaled(across, 1.0 / length4(across));
        double travelled = 0.0;
        for (std::size_t k = 0; k < arc.size(); ++k) {
            ASSERT_NEAR(length4(arc[k]), 1.0, 1e-14);
            ASSERT_LT(offPlane(arc[k], q0, across), 1e-13);
            if (k == 0) continue;
            const double piece = std::acos(std::clamp(dot4(arc[k - 1], arc[k]), -1.0, 1.0));
            ASSERT_LE(piece, step + 1e-9);
            travelled += piece;
        }
        ASSERT_NEAR(travelled, std::acos(std::clamp(dot4(q0, q1), -1.0, 1.0)), 1e-7);
    }
    EXPECT_EQ(gimbal::greatArc(Quat(1, 0, 0, 0), Quat(-1, 0, 0, 0), 0.1).size(), 2u);
}
