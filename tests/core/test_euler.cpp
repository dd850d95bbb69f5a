// Euler angles in all 24 conventions: the builders against explicit products of
// basic matrices, scipy's reference values (DESIGN.md), round trips compared as
// rotations, output ranges, and the sequence names.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "core/angles.h"
#include "core/euler.h"
#include "core/quaternion.h"
#include "test_support.h"

using gimbal::degToRad;
using gimbal::EulerSeq;
using gimbal::kPi;
using gimbal::Quat;
using gimbal_test::describe;
using gimbal_test::str;

namespace {

EulerSeq seqOf(const char* name) {
    const auto seq = EulerSeq::parse(name);
    EXPECT_TRUE(seq.has_value()) << name;
    return seq.value_or(EulerSeq());
}

glm::dvec3 deg(double a1, double a2, double a3) { return {degToRad(a1), degToRad(a2), degToRad(a3)}; }

// Angles in the documented ranges: a1, a3 in (−π, π]; a2 in [−π/2, π/2]
// (Tait–Bryan) or [0, π] (proper).
testing::AssertionResult inRange(const EulerSeq& seq, const glm::dvec3& a) {
    const bool a1ok = a.x > -kPi && a.x <= kPi;
    const bool a3ok = a.z > -kPi && a.z <= kPi;
    const bool a2ok = seq.isProper() ? (a.y >= 0.0 && a.y <= kPi) : (a.y >= -0.5 * kPi && a.y <= 0.5 * kPi);
    if (a1ok && a2ok && a3ok) return testing::AssertionSuccess();
    return testing::AssertionFailure() << seq.name() << " angles out of range: " << gimbal_test::degStr(a) << " = "
                                       << str(a) << " rad";
}

}  // namespace

// ---------------------------------------------------------------------------
// Builders against the definition, written out from rotX/rotY/rotZ.

TEST(EulerAllSeqs, BuildersEqualExplicitProducts) {
    gimbal_test::forEachSeq([&](const EulerSeq& seq) {
        std::mt19937_64 rng(0xE01E5);
        std::vector<glm::dvec3> inputs = {deg(0, 0, 0),       deg(10, 20, 30),   deg(-170, 45, 100), deg(90, 90, 90),
                                          deg(180, -90, 180), deg(30, 180, -60), deg(0, 0, 45),      deg(45, 0, 0)};
        for (int n = 0; n < 300; ++n)
            inputs.push_back({gimbal_test::uniform(rng, -2 * kPi, 2 * kPi),
                              gimbal_test::uniform(rng, -2 * kPi, 2 * kPi),
                              gimbal_test::uniform(rng, -2 * kPi, 2 * kPi)});
        for (const glm::dvec3& a : inputs) {
            const glm::dmat3 expected = gimbal_test::explicitProduct(seq, a);
            ASSERT_TRUE(gimbal_test::matricesNear(gimbal::eulerToMatrix(seq, a), expected, 1e-14))
                << "eulerToMatrix " << describe(seq, a);
            ASSERT_TRUE(gimbal_test::matricesNear(gimbal::quatToMatrix(gimbal::eulerToQuat(seq, a)), expected, 1e-14))
                << "quatToMatrix(eulerToQuat) " << describe(seq, a);
            ASSERT_NEAR(gimbal_test::length4(gimbal::eulerToQuat(seq, a)), 1.0, 1e-15) << describe(seq, a);
        }
    });
}

// Intrinsic ABC(a, b, c) is extrinsic cba(c, b, a).
TEST(EulerAllSeqs, IntrinsicEqualsReversedExtrinsic) {
    gimbal_test::forEachSeq([&](const EulerSeq& seq) {
        const EulerSeq rev = seq.reversed();
        ASSERT_NE(seq.isIntrinsic(), rev.isIntrinsic()) << seq.name() << " → " << rev.name();
        std::mt19937_64 rng(77);
        for (int n = 0; n < 200; ++n) {
            const glm::dvec3 a(gimbal_test::uniform(rng, -kPi, kPi), gimbal_test::uniform(rng, -kPi, kPi),
                               gimbal_test::uniform(rng, -kPi, kPi));
            const glm::dvec3 r = gimbal::reverseAngles(a);
            ASSERT_TRUE(gimbal_test::matricesNear(gimbal::eulerToMatrix(seq, a), gimbal::eulerToMatrix(rev, r), 1e-15))
                << describe(seq, a) << " against " << describe(rev, r);
            ASSERT_TRUE(gimbal_test::matricesNear(gimbal_test::explicitProduct(seq, a),
                                                  gimbal_test::explicitProduct(rev, r), 1e-14))
                << "explicit products, " << describe(seq, a) << " against " << describe(rev, r);
            ASSERT_TRUE(gimbal_test::quatsNear(gimbal::eulerToQuat(seq, a), gimbal::eulerToQuat(rev, r), 1e-15))
                << describe(seq, a) << " against " << describe(rev, r);
        }
    });
}

// Off the lock the three angles are unique in their ranges: extracting angles
// that are already in range gives them back.
TEST(EulerAllSeqs, InRangeAnglesComeBackUnchanged) {
    gimbal_test::forEachSeq([&](const EulerSeq& seq) {
        std::mt19937_64 rng(31);
        for (int n = 0; n < 1000; ++n) {
            const double a2 = seq.isProper() ? gimbal_test::uniform(rng, 0.05, kPi - 0.05)
                                             : gimbal_test::uniform(rng, -0.5 * kPi + 0.05, 0.5 * kPi - 0.05);
            const glm::dvec3 a(gimbal_test::uniform(rng, -kPi + 0.01, kPi), a2,
                               gimbal_test::uniform(rng, -kPi + 0.01, kPi));
            const gimbal::EulerAngles e = gimbal::quatToEuler(seq, gimbal::eulerToQuat(seq, a));
            ASSERT_FALSE(e.gimbalLock) << describe(seq, a);
            ASSERT_TRUE(gimbal_test::vectorsNear(e.anglesRad, a, 1e-12))
                << describe(seq, a) << " extracted as " << gimbal_test::degStr(e.anglesRad);
        }
    });
}

// ---------------------------------------------------------------------------
// Round trips over random rotations, compared as rotations.

TEST(EulerAllSeqs, RoundTripsOverRandomRotations) {
    gimbal_test::forEachSeq([&](const EulerSeq& seq) {
        constexpr int kSamples = 10000;
        std::mt19937_64 rng(0x5EED0000ULL + static_cast<unsigned long long>(seq.name()[0]) * 131ULL +
                            static_cast<unsigned long long>(seq.name()[1]) * 7ULL +
                            static_cast<unsigned long long>(seq.name()[2]));
        double worstViaMatrix = 0.0, worstViaQuat = 0.0, worstQuatEulerQuat = 0.0;
        for (int n = 0; n < kSamples; ++n) {
            // Euler → matrix → Euler and Euler → quaternion → Euler, from any angles
            // (out of range ones included).
            const glm::dvec3 a(gimbal_test::uniform(rng, -2 * kPi, 2 * kPi),
                               gimbal_test::uniform(rng, -2 * kPi, 2 * kPi),
                               gimbal_test::uniform(rng, -2 * kPi, 2 * kPi));
            const Quat q = gimbal::eulerToQuat(seq, a);
            const gimbal::EulerAngles viaMatrix = gimbal::matrixToEuler(seq, gimbal::eulerToMatrix(seq, a));
            const gimbal::EulerAngles viaQuat = gimbal::quatToEuler(seq, q);
            ASSERT_TRUE(inRange(seq, viaMatrix.anglesRad)) << "from matrix, input " << describe(seq, a);
            ASSERT_TRUE(inRange(seq, viaQuat.anglesRad)) << "from quaternion, input " << describe(seq, a);
            const double errMatrix = gimbal_test::rotationDistance(gimbal::eulerToMatrix(seq, viaMatrix.anglesRad),
                                                                   gimbal_test::explicitProduct(seq, a));
            const double errQuat = gimbal_test::rotationDistance(gimbal::eulerToQuat(seq, viaQuat.anglesRad), q);
            worstViaMatrix = std::fmax(worstViaMatrix, errMatrix);
            worstViaQuat = std::fmax(worstViaQuat, errQuat);
            ASSERT_LT(errMatrix, gimbal_test::kOneMicroDegreeRad)
                << "Euler → matrix → Euler, " << describe(seq, a) << " came back as "
                << gimbal_test::degStr(viaMatrix.anglesRad) << ", off by " << gimbal::radToDeg(errMatrix) << "°";
            ASSERT_LT(errQuat, gimbal_test::kOneMicroDegreeRad)
                << "Euler → quaternion → Euler, " << describe(seq, a) << " came back as "
                << gimbal_test::degStr(viaQuat.anglesRad) << ", off by " << gimbal::radToDeg(errQuat) << "°";

            // Quaternion → Euler → quaternion from a uniform random rotation.
            const Quat u = gimbal_test::randomUnitQuat(rng);
            const gimbal::EulerAngles e = gimbal::quatToEuler(seq, u);
            ASSERT_TRUE(inRange(seq, e.anglesRad)) << "from q = " << str(u);
            const double errBack = gimbal_test::rotationDistance(gimbal::eulerToQuat(seq, e.anglesRad), u);
            worstQuatEulerQuat = std::fmax(worstQuatEulerQuat, errBack);
            ASSERT_LT(errBack, gimbal_test::kOneMicroDegreeRad)
                << "quaternion → Euler → quaternion in " << seq.name() << ", q = " << str(u) << " gave "
                << gimbal_test::degStr(e.anglesRad) << ", off by " << gimbal::radToDeg(errBack) << "°";
        }
        std::cout << "[ " << seq.name() << " ] worst over " << kSamples << " rotations (degrees): Euler→matrix→Euler "
                  << gimbal::radToDeg(worstViaMatrix) << ", Euler→quat→Euler " << gimbal::radToDeg(worstViaQuat)
                  << ", quat→Euler→quat " << gimbal::radToDeg(worstQuatEulerQuat) << "\n";
        testing::Test::RecordProperty(seq.name() + "_" + "worst_euler_matrix_euler_deg",
                                      gimbal_test::fmt(gimbal::radToDeg(worstViaMatrix)));
        testing::Test::RecordProperty(seq.name() + "_" + "worst_euler_quat_euler_deg",
                                      gimbal_test::fmt(gimbal::radToDeg(worstViaQuat)));
        testing::Test::RecordProperty(seq.name() + "_" + "worst_quat_euler_quat_deg",
                                      gimbal_test::fmt(gimbal::radToDeg(worstQuatEulerQuat)));
    });
}

// ---------------------------------------------------------------------------
// DESIGN.md's reference table (scipy 1.10.1's Rotation), every row, to 1e-6.

namespace {

void expectQuat(const char* seqName, const glm::dvec3& anglesDeg, const Quat& expected) {
    const EulerSeq seq = seqOf(seqName);
    const glm::dvec3 a = deg(anglesDeg.x, anglesDeg.y, anglesDeg.z);
    const Quat q = gimbal::canonical(gimbal::eulerToQuat(seq, a));
    EXPECT_TRUE(gimbal_test::quatsNear(q, expected, 1e-6)) << "scipy reference, " << describe(seq, a);
}

void expectExtracted(const char* seqName, const Quat& q, const glm::dvec3& expectedDeg, bool lock) {
    const EulerSeq seq = seqOf(seqName);
    const gimbal::EulerAngles e = gimbal::quatToEuler(seq, q);
    const glm::dvec3 gotDeg(gimbal::radToDeg(e.anglesRad.x), gimbal::radToDeg(e.anglesRad.y),
                            gimbal::radToDeg(e.anglesRad.z));
    EXPECT_TRUE(gimbal_test::vectorsNear(gotDeg, expectedDeg, 1e-6))
        << "scipy reference, " << seqName << " angles (degrees) of " << str(q);
    EXPECT_EQ(e.gimbalLock, lock) << "scipy reference, " << seqName << " lock flag for " << str(q);
}

}  // namespace

TEST(EulerReferenceTable, XYZ_10_20_30) {
    const Quat expected(0.943714, 0.127679, 0.144878, 0.268536);
    expectQuat("XYZ", {10, 20, 30}, expected);
    expectQuat("zyx", {30, 20, 10}, expected);
    expectExtracted("XYZ", gimbal::eulerToQuat(seqOf("XYZ"), deg(10, 20, 30)), {10, 20, 30}, false);
}

TEST(EulerReferenceTable, xyz_10_20_30) {
    const Quat expected(0.951549, 0.038135, 0.189308, 0.239298);
    expectQuat("xyz", {10, 20, 30}, expected);
    expectQuat("ZYX", {30, 20, 10}, expected);
    expectQuat("XYZ", {-1.116055, 22.242181, 28.451775}, expected);
    expectExtracted("XYZ", gimbal::eulerToQuat(seqOf("xyz"), deg(10, 20, 30)), {-1.116055, 22.242181, 28.451775},
                    false);
}

TEST(EulerReferenceTable, ZXZ_10_20_30) {
    const Quat expected(0.925417, 0.171010, -0.030154, 0.336824);
    expectQuat("ZXZ", {10, 20, 30}, expected);
    expectQuat("XYZ", {19.719746, 3.404867, 39.408043}, expected);
    expectExtracted("XYZ", gimbal::eulerToQuat(seqOf("ZXZ"), deg(10, 20, 30)), {19.719746, 3.404867, 39.408043}, false);
    expectExtracted("ZXZ", gimbal::eulerToQuat(seqOf("ZXZ"), deg(10, 20, 30)), {10, 20, 30}, false);
}

TEST(EulerReferenceTable, zxz_10_20_30) {
    expectQuat("zxz", {10, 20, 30}, Quat(0.925417, 0.171010, 0.030154, 0.336824));
    expectExtracted("zxz", gimbal::eulerToQuat(seqOf("zxz"), deg(10, 20, 30)), {10, 20, 30}, false);
}

TEST(EulerReferenceTable, XYZ_90_90_0) {
    expectQuat("XYZ", {90, 90, 0}, Quat(0.5, 0.5, 0.5, 0.5));
    EXPECT_TRUE(gimbal_test::vectorsNear(gimbal::eulerToMatrix(seqOf("XYZ"), deg(90, 90, 0)) * glm::dvec3(1, 0, 0),
                                         {0, 1, 0}, 1e-15))
        << "XYZ (90°, 90°, 0°) maps x̂ to ŷ";
    EXPECT_TRUE(gimbal_test::vectorsNear(gimbal::eulerToMatrix(seqOf("xyz"), deg(90, 90, 0)) * glm::dvec3(1, 0, 0),
                                         {0, 0, -1}, 1e-15))
        << "xyz (90°, 90°, 0°) maps x̂ to −ẑ";
}

TEST(EulerReferenceTable, XYZ_10_90_30_AtLock) {
    expectExtracted("XYZ", gimbal::eulerToQuat(seqOf("XYZ"), deg(10, 90, 30)), {40, 90, 0}, true);
}

TEST(EulerReferenceTable, xyz_10_90_30_AtLock) {
    expectExtracted("xyz", gimbal::eulerToQuat(seqOf("xyz"), deg(10, 90, 30)), {-20, 90, 0}, true);
}

TEST(EulerReferenceTable, ZXZ_10_0_30_And_10_180_30_AtLock) {
    expectExtracted("ZXZ", gimbal::eulerToQuat(seqOf("ZXZ"), deg(10, 0, 30)), {40, 0, 0}, true);
    expectExtracted("ZXZ", gimbal::eulerToQuat(seqOf("ZXZ"), deg(10, 180, 30)), {-20, 180, 0}, true);
}

// ---------------------------------------------------------------------------
// Sequence names.

TEST(EulerSeqParse, AcceptsExactlyThe24Names) {
    const std::string letters = "XYZxyz";
    std::set<std::string> accepted;
    for (char a : letters)
        for (char b : letters)
            for (char c : letters) {
                const std::string text{a, b, c};
                const auto seq = EulerSeq::parse(text);
                if (!seq) continue;
                accepted.insert(text);
                EXPECT_EQ(seq->name(), text) << "parse(\"" << text << "\").name()";
            }
    std::set<std::string> expected;
    for (const char* name : {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"}) {
        std::string lower = name;
        for (char& ch : lower) ch = static_cast<char>(ch - 'A' + 'a');
        expected.insert(name);
        expected.insert(lower);
    }
    EXPECT_EQ(accepted, expected);
}

TEST(EulerSeqParse, RejectsBadNames) {
    for (const char* bad : {"XXY", "XYY", "xYz", "XY", "XYZW", "abc", "", "XxZ", "zzx", "X Z", "XYZ ", " XYZ", "x",
                            "XYX\n", "ABC", "xy1"}) {
        EXPECT_FALSE(EulerSeq::parse(bad).has_value()) << "parse(\"" << bad << "\") must fail";
    }
    const std::string withNul("XY\0", 3);
    EXPECT_FALSE(EulerSeq::parse(withNul).has_value()) << "embedded NUL";
}

TEST(EulerSeqParse, FramesAndAxes) {
    const EulerSeq zxz = seqOf("ZXZ");
    EXPECT_TRUE(zxz.isIntrinsic());
    EXPECT_TRUE(zxz.isProper());
    EXPECT_EQ(zxz.axis(0), gimbal::Axis::Z);
    EXPECT_EQ(zxz.axis(1), gimbal::Axis::X);
    EXPECT_EQ(zxz.axis(2), gimbal::Axis::Z);
    const EulerSeq yzx = seqOf("yzx");
    EXPECT_FALSE(yzx.isIntrinsic());
    EXPECT_EQ(yzx.frame(), gimbal::EulerFrame::Extrinsic);
    EXPECT_FALSE(yzx.isProper());
    EXPECT_EQ(yzx.axis(0), gimbal::Axis::Y);
    EXPECT_EQ(yzx.axis(1), gimbal::Axis::Z);
    EXPECT_EQ(yzx.axis(2), gimbal::Axis::X);
    EXPECT_EQ(EulerSeq().name(), "XYZ") << "the default is the lecture's Rx·Ry·Rz";
    EXPECT_EQ(EulerSeq(gimbal::Axis::Y, gimbal::Axis::X, gimbal::Axis::Y, gimbal::EulerFrame::Extrinsic).name(), "yxy");
}

TEST(EulerSeqAll, Has24DistinctEntriesIntrinsicFirst) {
    const auto& all = EulerSeq::all();
    std::set<std::string> names;
    for (std::size_t n = 0; n < all.size(); ++n) {
        names.insert(all[n].name());
        EXPECT_EQ(all[n].isIntrinsic(), n < 12) << all[n].name() << " at index " << n;
        const auto parsed = EulerSeq::parse(all[n].name());
        ASSERT_TRUE(parsed.has_value()) << all[n].name();
        EXPECT_TRUE(*parsed == all[n]) << "name() round trip of " << all[n].name();
        for (std::size_t m = 0; m < n; ++m) EXPECT_TRUE(all[m] != all[n]) << all[m].name() << " twice";
    }
    EXPECT_EQ(names.size(), 24u);
    int proper = 0;
    for (const EulerSeq& seq : all) proper += seq.isProper() ? 1 : 0;
    EXPECT_EQ(proper, 12) << "6 proper sequences × 2 frames";
}

TEST(EulerSeqReversed, SwapsOrderAndFrame) {
    EXPECT_EQ(seqOf("XYZ").reversed().name(), "zyx");
    EXPECT_EQ(seqOf("zyx").reversed().name(), "XYZ");
    EXPECT_EQ(seqOf("ZXY").reversed().name(), "yxz");
    EXPECT_EQ(seqOf("xzx").reversed().name(), "XZX");
    for (const EulerSeq& seq : EulerSeq::all()) {
        EXPECT_TRUE(seq.reversed().reversed() == seq) << seq.name();
        EXPECT_EQ(seq.reversed().isProper(), seq.isProper()) << seq.name();
        EXPECT_EQ(seq.reversed().axis(0), seq.axis(2)) << seq.name();
        EXPECT_EQ(seq.reversed().axis(1), seq.axis(1)) << seq.name();
        EXPECT_EQ(seq.reversed().axis(2), seq.axis(0)) << seq.name();
    }
    EXPECT_TRUE(gimbal_test::vectorsNear(gimbal::reverseAngles({1, 2, 3}), {3, 2, 1}, 0.0));
}

TEST(EulerLerp, IsPerAngleLinear) {
    const glm::dvec3 a(0.1, -0.2, 0.3), b(1.1, 0.8, -2.7);
    EXPECT_TRUE(gimbal_test::vectorsNear(gimbal::eulerLerp(a, b, 0.0), a, 0.0));
    EXPECT_TRUE(gimbal_test::vectorsNear(gimbal::eulerLerp(a, b, 1.0), b, 1e-15));
    EXPECT_TRUE(gimbal_test::vectorsNear(gimbal::eulerLerp(a, b, 0.25), 0.75 * a + 0.25 * b, 1e-15));
}
