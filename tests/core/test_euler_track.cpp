// Euler tracks (euler_track.h): recordings made from known Euler angles,
// with the lock crossings, the filtered angles and the jumps worked out by
// hand here, not by the analysis.
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/euler_track.h"

using gimbal::degToRad;
using gimbal::EulerSeq;
using gimbal::TimedQuat;

namespace {

// Samples t = n / 100 s of the angles (in degrees) that anglesDeg(n) gives.
template <class F>
std::vector<TimedQuat> trackOf(const EulerSeq& seq, int count, F anglesDeg) {
    std::vector<TimedQuat> track;
    for (int n = 0; n < count; ++n) track.push_back({n / 100.0, gimbal::eulerToQuat(seq, degToRad(anglesDeg(n)))});
    return track;
}

// A pitch sweep through the lock of XYZ: a2 = n + 0.5° for n = 0..179,
// a1 = 30°, a3 = 20°. No sample is exactly at the lock.
std::vector<TimedQuat> sweep() {
    return trackOf(EulerSeq(), 180, [](int n) { return glm::dvec3(30.0, n + 0.5, 20.0); });
}

}  // namespace

TEST(EulerTrack, LockEventIsWhereTheMiddleAngleIsWithinTheMargin) {
    const auto track = gimbal::analyseTrack(sweep(), {});
    // |90° − a2| ≤ 5° for a2 = 85.5° .. 94.5°: n = 85 .. 94.
    ASSERT_EQ(track.summary.lockEvents.size(), 1u);
    EXPECT_DOUBLE_EQ(track.summary.lockEvents[0].startS, 0.85);
    EXPECT_DOUBLE_EQ(track.summary.lockEvents[0].endS, 0.94);
    for (int n = 0; n < 180; ++n) {
        const double distance = std::abs(90.0 - (n + 0.5));
        EXPECT_NEAR(track.samples[static_cast<std::size_t>(n)].lockDistanceDeg, distance, 1e-7) << "n = " << n;
        EXPECT_EQ(track.samples[static_cast<std::size_t>(n)].locked, n >= 85 && n <= 94) << "n = " << n;
    }
    EXPECT_NEAR(track.summary.closestLockDistanceDeg, 0.5, 1e-7);
}

TEST(EulerTrack, MarginZeroFindsNoLockAndAWideOneAWiderEvent) {
    gimbal::TrackSettings settings;
    settings.marginDeg = 0.0;
    EXPECT_TRUE(gimbal::analyseTrack(sweep(), settings).summary.lockEvents.empty());
    settings.marginDeg = 20.0;  // a2 = 70.5° .. 109.5°: n = 70 .. 109
    const auto wide = gimbal::analyseTrack(sweep(), settings).summary.lockEvents;
    ASSERT_EQ(wide.size(), 1u);
    EXPECT_EQ(wide[0].firstSample, 70u);
    EXPECT_EQ(wide[0].lastSample, 109u);
}

TEST(EulerTrack, FilteredAnglesFollowTheSweepPastTheLockWhileRawOnesFlip) {
    const auto track = gimbal::analyseTrack(sweep(), {});
    for (int n = 0; n < 180; ++n) {
        const auto& s = track.samples[static_cast<std::size_t>(n)];
        // The keyed angles come back, a2 going on past 90°.
        EXPECT_NEAR(s.filteredDeg.x, 30.0, 1e-7) << "n = " << n;
        EXPECT_NEAR(s.filteredDeg.y, n + 0.5, 1e-7) << "n = " << n;
        EXPECT_NEAR(s.filteredDeg.z, 20.0, 1e-7) << "n = " << n;
        // The raw ones past the lock: the other solution, in range.
        if (n >= 90) {
            EXPECT_NEAR(s.rawDeg.x, -150.0, 1e-7) << "n = " << n;
            EXPECT_NEAR(s.rawDeg.y, 180.0 - (n + 0.5), 1e-7) << "n = " << n;
            EXPECT_NEAR(s.rawDeg.z, -160.0, 1e-7) << "n = " << n;
        }
    }
}

TEST(EulerTrack, TheFlipAtTheLockIsTheOneJump) {
    const auto track = gimbal::analyseTrack(sweep(), {});
    // Between a2 = 89.5° and 90.5° the body turns 1° and a1, a3 flip by 180°.
    EXPECT_EQ(track.summary.jumps, 1u);
    for (int n = 0; n < 180; ++n) EXPECT_EQ(track.samples[static_cast<std::size_t>(n)].jump, n == 90) << "n = " << n;
    ASSERT_TRUE(track.summary.largestJump);
    EXPECT_DOUBLE_EQ(track.summary.largestJump->timeS, 0.90);
    EXPECT_EQ(track.summary.largestJump->sample, 90u);
    EXPECT_TRUE(track.summary.largestJump->angle == 1 || track.summary.largestJump->angle == 3);
    EXPECT_NEAR(std::abs(track.summary.largestJump->changeDeg), 180.0, 1e-6);
}

TEST(EulerTrack, ASpinIsUnwrappedBeyond180Degrees) {
    // ZYX yaw 0°, 10°, ..., 1000°; raw yaw wraps into (−180°, 180°].
    const EulerSeq zyx = *EulerSeq::parse("ZYX");
    const auto track = gimbal::analyseTrack(trackOf(zyx, 101, [](int n) { return glm::dvec3(10.0 * n, 20.0, -30.0); }),
                                            {zyx, 5.0, 30.0});
    for (int n = 0; n <= 100; ++n) {
        const auto& s = track.samples[static_cast<std::size_t>(n)];
        EXPECT_NEAR(s.filteredDeg.x, 10.0 * n, 1e-7) << "n = " << n;
        EXPECT_NEAR(s.filteredDeg.y, 20.0, 1e-7) << "n = " << n;
        EXPECT_NEAR(s.filteredDeg.z, -30.0, 1e-7) << "n = " << n;
        EXPECT_GT(s.rawDeg.x, -180.0);
        EXPECT_LE(s.rawDeg.x, 180.0);
    }
    EXPECT_EQ(track.summary.jumps, 0u);
    EXPECT_TRUE(track.summary.lockEvents.empty());
}

TEST(EulerTrack, AFastTurnIsNoJump) {
    // 90° about x a sample: a1 changes by 90°, but so does the body.
    const auto track =
        gimbal::analyseTrack(trackOf(EulerSeq(), 5, [](int n) { return glm::dvec3(90.0 * n, 10.0, 0.0); }), {});
    EXPECT_EQ(track.summary.jumps, 0u);
    EXPECT_FALSE(track.summary.largestJump);
}

TEST(EulerTrack, ProperSequencesLockAtZero) {
    // ZXZ with a2 = 3°: 3° from the lock.
    const EulerSeq zxz = *EulerSeq::parse("ZXZ");
    const auto track =
        gimbal::analyseTrack(trackOf(zxz, 2, [](int n) { return glm::dvec3(40.0, 3.0 + 10.0 * n, 10.0); }), {zxz});
    EXPECT_NEAR(track.samples[0].lockDistanceDeg, 3.0, 1e-7);
    EXPECT_TRUE(track.samples[0].locked);
    EXPECT_NEAR(track.samples[1].lockDistanceDeg, 13.0, 1e-7);
    EXPECT_FALSE(track.samples[1].locked);
}

TEST(EulerTrack, TheTwinMakesTheSameRotationInAll24Sequences) {
    std::mt19937_64 rng(18);
    std::uniform_real_distribution<double> angle(-3.0, 3.0);
    for (const EulerSeq& seq : EulerSeq::all()) {
        for (int trial = 0; trial < 20; ++trial) {
            const glm::dvec3 a(angle(rng), angle(rng), angle(rng));
            const auto q = gimbal::eulerToQuat(seq, a);
            const auto twin = gimbal::eulerToQuat(seq, gimbal::twinEulerAngles(seq, a));
            EXPECT_LT(gimbal::angleBetween(q, twin), 1e-12) << seq.name();
        }
    }
}

TEST(EulerTrack, FilteredAnglesAlwaysMakeTheSampleRotation) {
    // A tumbling body: whatever branch the filter takes, it stays the rotation.
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> rate(-15.0, 15.0);
    const glm::dvec3 rates(rate(rng), rate(rng), rate(rng));
    for (const EulerSeq& seq : EulerSeq::all()) {
        const auto input = trackOf(seq, 200, [&](int n) { return rates * static_cast<double>(n); });
        const auto track = gimbal::analyseTrack(input, {seq});
        for (std::size_t n = 0; n < input.size(); ++n) {
            const auto q = gimbal::eulerToQuat(seq, degToRad(track.samples[n].filteredDeg));
            ASSERT_LT(gimbal::angleBetween(q, input[n].q), 1e-9) << seq.name() << " sample " << n;
        }
    }
}
