// test_conventions_eigen.cpp — the Eigen form of core/conventions.h
// (Tool::Eigen) against Eigen 3.4 itself (Debian's libeigen3-dev): its
// MatrixBase::eulerAngles(a0, a1, a2) and its AngleAxis products, for the 12
// sequences it takes, over random rotations and at and near the lock. Built
// into its own test program, so the core's tests need no Eigen.
#include "core/conventions.h"

#include <Eigen/Geometry>

#include "test_support.h"

namespace {

using gimbal::EulerSeq;
using gimbal::Quat;
using gimbal::Tool;
using gimbal_test::randomUnitQuat;
using gimbal_test::uniform;

Eigen::Matrix3d toEigen(const glm::dmat3& m) {
    Eigen::Matrix3d e;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) e(r, c) = m[c][r];  // GLM stores columns
    return e;
}

Eigen::Vector3d unit(gimbal::Axis axis) { return Eigen::Vector3d::Unit(gimbal::axisIndex(axis)); }

// AngleAxis(e0, a0)·AngleAxis(e1, a1)·AngleAxis(e2, a2), Eigen's documented identity.
Eigen::Matrix3d angleAxisProduct(const EulerSeq& seq, const Eigen::Vector3d& e) {
    return (Eigen::AngleAxisd(e[0], unit(seq.axis(0))) * Eigen::AngleAxisd(e[1], unit(seq.axis(1))) *
            Eigen::AngleAxisd(e[2], unit(seq.axis(2))))
        .toRotationMatrix();
}

Eigen::Vector3d oursAsEigen(const Quat& q, const EulerSeq& seq) {
    const auto forms = gimbal::toToolForms(Tool::Eigen, q, seq.name());
    EXPECT_EQ(forms.size(), 1u);
    return {forms[0].values[0].value, forms[0].values[1].value, forms[0].values[2].value};
}

std::vector<EulerSeq> eigenSequences() {
    std::vector<EulerSeq> sequences;
    for (const EulerSeq& seq : EulerSeq::all())
        if (seq.isIntrinsic()) sequences.push_back(seq);
    return sequences;
}

TEST(ConventionsEigen, AnglesAreEigensEulerAngles) {
    std::mt19937_64 rng(34);
    double worst = 0.0;
    for (const EulerSeq& seq : eigenSequences()) {
        SCOPED_TRACE(seq.name());
        const int a0 = gimbal::axisIndex(seq.axis(0)), a1 = gimbal::axisIndex(seq.axis(1)),
                  a2 = gimbal::axisIndex(seq.axis(2));
        for (int n = 0; n < 2000; ++n) {
            const Quat q = randomUnitQuat(rng);
            const Eigen::Matrix3d r = toEigen(gimbal::quatToMatrix(q));
            const Eigen::Vector3d eigen = r.eulerAngles(a0, a1, a2);
            const Eigen::Vector3d ours = oursAsEigen(q, seq);
            // Eigen's own angles lose digits near the lock (atan2 of small
            // entries); 1e-6 rad from it, as the cases below show.
            const double middle = ours[1];
            const double fromLock = seq.isProper()
                                        ? std::min(std::abs(middle), gimbal::kPi - std::abs(middle))
                                        : std::abs(gimbal::kPi / 2 - std::abs(std::remainder(middle, gimbal::kPi)));
            if (fromLock < 1e-6) continue;
            for (int k = 0; k < 3; ++k) {
                const double difference = std::abs(gimbal::wrapAngleRad(ours[k] - eigen[k]));
                EXPECT_LT(difference, 1e-12) << "e" << k << ": ours " << ours[k] << ", Eigen " << eigen[k];
                worst = std::max(worst, difference);
            }
        }
    }
    std::printf("[ Eigen ] worst angle difference from R.eulerAngles %.3g rad\n", worst);
}

TEST(ConventionsEigen, ReadsAsAngleAxisProducts) {
    std::mt19937_64 rng(35);
    for (const EulerSeq& seq : eigenSequences()) {
        SCOPED_TRACE(seq.name());
        for (int n = 0; n < 500; ++n) {
            const Eigen::Vector3d e(uniform(rng, -4, 4), uniform(rng, -4, 4), uniform(rng, -4, 4));
            const auto q = gimbal::fromTool(Tool::Eigen, seq.name(), {e[0], e[1], e[2]});
            ASSERT_TRUE(q.ok()) << q.error();
            EXPECT_LT((toEigen(gimbal::quatToMatrix(q.value())) - angleAxisProduct(seq, e)).cwiseAbs().maxCoeff(),
                      1e-14);
        }
    }
}

// At and near the lock Eigen's angles and ours still both recompose to the
// rotation, ours to round-off, and ours keep e0 in [0, π].
TEST(ConventionsEigen, AtAndNearTheLock) {
    std::mt19937_64 rng(36);
    double worstEigen = 0.0;
    for (const EulerSeq& seq : eigenSequences()) {
        SCOPED_TRACE(seq.name());
        const int a0 = gimbal::axisIndex(seq.axis(0)), a1 = gimbal::axisIndex(seq.axis(1)),
                  a2 = gimbal::axisIndex(seq.axis(2));
        for (double offset : {0.0, 1e-9, 1e-6, 1e-3}) {
            for (int n = 0; n < 50; ++n) {
                const double lock = seq.isProper() ? (n % 2 ? gimbal::kPi - offset : offset)
                                                   : (n % 2 ? gimbal::kPi / 2 - offset : -gimbal::kPi / 2 + offset);
                const Quat q = gimbal::eulerToQuat(seq, {uniform(rng, -3, 3), lock, uniform(rng, -3, 3)});
                const Eigen::Matrix3d r = toEigen(gimbal::quatToMatrix(q));
                const Eigen::Vector3d ours = oursAsEigen(q, seq);
                EXPECT_GE(ours[0], 0.0);
                EXPECT_LE(ours[0], gimbal::kPi);
                // 3·kGimbalLockToleranceRad: the snap at the lock (euler.h).
                EXPECT_LT((angleAxisProduct(seq, ours) - r).cwiseAbs().maxCoeff(), 1.2e-8);
                const Eigen::Vector3d eigen = r.eulerAngles(a0, a1, a2);
                worstEigen = std::max(worstEigen, (angleAxisProduct(seq, eigen) - r).cwiseAbs().maxCoeff());
            }
        }
    }
    // Eigen's own extraction recomposes, too (Eigen 3.4 handles the lock).
    EXPECT_LT(worstEigen, 1e-9);
    std::printf("[ Eigen ] worst recomposition of R.eulerAngles near the lock: %.3g\n", worstEigen);
}

}  // namespace
