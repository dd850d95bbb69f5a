// The lecture's complaints about matrices, measured: drift of composed float
// matrices, Gram–Schmidt re-orthonormalisation, and the distance from a rotation.
#include <cmath>
#include <iostream>
#include <limits>
#include <random>

#include "core/axis_angle.h"
#include "core/drift.h"
#include "core/matrix.h"
#include "core/quaternion.h"
#include "test_support.h"

using gimbal::Quat;
using gimbal_test::str;

namespace {

const Quat kStep = gimbal::quatFromAxisAngle(glm::normalize(glm::dvec3(1, 2, 3)), 0.01);

// The rotation nearest to m (the orthogonal factor of its polar
// decomposition), by Newton's iteration X ← (X + X⁻ᵀ)/2.
glm::dmat3 nearestRotation(const glm::dmat3& m) {
    glm::dmat3 x = m;
    for (int n = 0; n < 20; ++n) x = 0.5 * (x + glm::transpose(glm::inverse(x)));
    return x;
}

}  // namespace

TEST(Drift, PlainFloatMatrixDriftsReorthonormalisedAndQuaternionDoNot) {
    gimbal::DriftOptions options;
    options.steps = 100000;
    options.sampleEvery = 1000;
    const auto samples = gimbal::simulateDrift(kStep, options);
    ASSERT_EQ(samples.size(), 100u);
    EXPECT_EQ(samples.front().step, 1000);
    EXPECT_EQ(samples.back().step, 100000);
    double worstReortho = 0.0, worstQuatNorm = 0.0;
    for (const gimbal::DriftSample& s : samples) {
        worstReortho = std::fmax(worstReortho, s.reorthoOrthoError);
        worstQuatNorm = std::fmax(worstQuatNorm, s.quatNormError);
        ASSERT_TRUE(std::isfinite(s.matrixOrthoError) && std::isfinite(s.matrixAngleErrorRad) &&
                    std::isfinite(s.reorthoOrthoError) && std::isfinite(s.quatNormError) &&
                    std::isfinite(s.quatAngleErrorRad))
            << "step " << s.step;
    }
    const gimbal::DriftSample& first = samples.front();
    const gimbal::DriftSample& last = samples.back();
    std::cout << "[ drift ] after " << last.step << " float steps: plain matrix ‖MᵀM − I‖ = " << last.matrixOrthoError
              << " (det " << last.matrixDeterminant << "), re-orthonormalised worst " << worstReortho
              << ", normalised quaternion |‖q‖ − 1| worst " << worstQuatNorm << "; angle error matrix "
              << last.matrixAngleErrorRad << " rad, quaternion " << last.quatAngleErrorRad << " rad\n";
    EXPECT_GT(last.matrixOrthoError, first.matrixOrthoError) << "the plain matrix's error must grow";
    EXPECT_GT(last.matrixOrthoError, 10.0 * worstReortho)
        << "the plain matrix must drift past the re-orthonormalised one";
    EXPECT_LT(worstReortho, 1e-6) << "Gram–Schmidt every step keeps the matrix orthonormal";
    EXPECT_LT(worstQuatNorm, 1e-6) << "normalising every step keeps the quaternion unit";
    EXPECT_GT(last.matrixDeterminant, 0.0);
}

TEST(Drift, RoundoffScaleMakesThePlainMatrixWorse) {
    gimbal::DriftOptions plain;
    plain.steps = 20000;
    plain.sampleEvery = 20000;
    gimbal::DriftOptions exaggerated = plain;
    exaggerated.roundoffScale = 50.0;
    const auto a = gimbal::simulateDrift(kStep, plain);
    const auto b = gimbal::simulateDrift(kStep, exaggerated);
    ASSERT_EQ(a.size(), 1u);
    ASSERT_EQ(b.size(), 1u);
    std::cout << "[ drift ] 20000 steps: plain ‖MᵀM − I‖ " << a.back().matrixOrthoError << ", with roundoffScale 50 "
              << b.back().matrixOrthoError << "\n";
    EXPECT_GT(b.back().matrixOrthoError, 2.0 * a.back().matrixOrthoError);
    // Only the plain matrix is perturbed.
    EXPECT_EQ(b.back().reorthoOrthoError, a.back().reorthoOrthoError);
    EXPECT_EQ(b.back().quatNormError, a.back().quatNormError);
    // Deterministic: the same options give the same drift.
    EXPECT_EQ(gimbal::simulateDrift(kStep, exaggerated).back().matrixOrthoError, b.back().matrixOrthoError);
}

TEST(Drift, SamplesEveryStepByDefaultAndAlwaysTheLast) {
    gimbal::DriftOptions options;
    options.steps = 10;
    EXPECT_EQ(gimbal::simulateDrift(kStep, options).size(), 10u);
    options.sampleEvery = 4;
    const auto samples = gimbal::simulateDrift(kStep, options);
    ASSERT_EQ(samples.size(), 3u);
    EXPECT_EQ(samples[0].step, 4);
    EXPECT_EQ(samples[1].step, 8);
    EXPECT_EQ(samples[2].step, 10);
    // After ten float steps both are within float round-off of the exact rotation.
    EXPECT_LT(samples[2].matrixAngleErrorRad, 1e-5);
    EXPECT_LT(samples[2].quatAngleErrorRad, 1e-5);
}

// The reported angle errors are the angles between the exact rotation and the
// float ones: recompute the float matrix and quaternion here, with the same
// float operations, and measure the angle independently: from the exact
// rotation to the rotation nearest the drifted matrix (polar decomposition).
TEST(Drift, AngleErrorsAreTheAnglesToTheExactRotation) {
    const glm::mat3 stepF(gimbal::quatToMatrix(kStep));
    const glm::quat stepQ(kStep);
    const gimbal::AxisAngle stepAa = gimbal::toAxisAngle(kStep);
    gimbal::DriftOptions options;
    options.steps = 3000;
    options.sampleEvery = 300;
    const auto samples = gimbal::simulateDrift(kStep, options);
    glm::mat3 plain(1.0f);
    glm::quat q(1.0f, 0.0f, 0.0f, 0.0f);
    std::size_t next = 0;
    for (int n = 1; n <= options.steps && next < samples.size(); ++n) {
        plain = plain * stepF;
        q = glm::normalize(q * stepQ);
        if (samples[next].step != n) continue;
        const glm::dmat3 exact = gimbal::quatToMatrix(gimbal::quatFromAxisAngle(stepAa.axis, stepAa.angleRad * n));
        const glm::dmat3 nearest = nearestRotation(glm::dmat3(plain));
        ASSERT_LT(gimbal::orthogonalityError(nearest), 1e-14);
        const double matrixAngle = gimbal_test::rotationDistance(exact, nearest);
        const Quat qd(q);
        const double quatAngle =
            gimbal_test::rotationDistance(gimbal::matrixToQuat(exact), qd / gimbal_test::length4(qd));
        EXPECT_NEAR(samples[next].matrixAngleErrorRad, matrixAngle, 1e-9 + 1e-3 * matrixAngle) << "step " << n;
        EXPECT_NEAR(samples[next].quatAngleErrorRad, quatAngle, 1e-9 + 1e-3 * quatAngle) << "step " << n;
        EXPECT_NEAR(samples[next].matrixOrthoError, gimbal::orthogonalityError(glm::dmat3(plain)), 1e-15)
            << "step " << n;
        ++next;
    }
    EXPECT_EQ(next, samples.size());
}

TEST(OrthogonalityError, ExactRotationIsZeroScaledMatrixIsKnown) {
    std::mt19937_64 rng(1);
    for (int n = 0; n < 200; ++n) {
        const glm::dmat3 r = gimbal::quatToMatrix(gimbal_test::randomUnitQuat(rng));
        ASSERT_LT(gimbal::orthogonalityError(r), 4e-15) << str(r);
        // (sR)ᵀ(sR) − I = (s² − 1)·I: Frobenius √3·|s² − 1|, max entry |s² − 1|.
        const double s = gimbal_test::uniform(rng, 0.5, 1.5);
        ASSERT_NEAR(gimbal::orthogonalityError(s * r), std::sqrt(3.0) * std::abs(s * s - 1.0), 1e-14) << "scale " << s;
        ASSERT_NEAR(gimbal::maxOrthogonalityError(s * r), std::abs(s * s - 1.0), 1e-14) << "scale " << s;
    }
    EXPECT_EQ(gimbal::orthogonalityError(glm::dmat3(1.0)), 0.0);
    EXPECT_NEAR(gimbal::orthogonalityError(glm::dmat3(2.0)), 3.0 * std::sqrt(3.0), 1e-15);
    // A shear: columns (1,0,0) and (e,1,0) have dot product e, twice off the diagonal.
    glm::dmat3 shear(1.0);
    shear[1][0] = 1e-3;
    EXPECT_NEAR(gimbal::orthogonalityError(shear), std::sqrt(2e-6 + 1e-12), 1e-15);
}

TEST(GramSchmidt, ReturnsAProperRotation) {
    std::mt19937_64 rng(2);
    for (int n = 0; n < 500; ++n) {
        glm::dmat3 m = gimbal::quatToMatrix(gimbal_test::randomUnitQuat(rng));
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r) m[c][r] += gimbal_test::uniform(rng, -0.1, 0.1);
        const glm::dmat3 g = gimbal::gramSchmidt(m);
        ASSERT_LT(gimbal::orthogonalityError(g), 1e-14) << str(m);
        ASSERT_NEAR(glm::determinant(g), 1.0, 1e-14) << str(m);
        // Classical Gram–Schmidt keeps the first column's direction and the
        // plane of the first two.
        ASSERT_TRUE(gimbal_test::vectorsNear(g[0], glm::normalize(m[0]), 1e-15));
        ASSERT_NEAR(glm::dot(g[2], m[1]), 0.0, 1e-14);
        ASSERT_GT(glm::dot(g[1], m[1]), 0.0);
    }
    // A reflection still comes back with det +1 (z = x × y).
    const glm::dmat3 reflection = gimbal_test::fromRows(1, 0, 0, 0, 1, 0, 0, 0, -1);
    EXPECT_NEAR(glm::determinant(gimbal::gramSchmidt(reflection)), 1.0, 1e-15);
    // The float overload, as the drift simulation uses it.
    glm::mat3 sheared(gimbal::rotZ(0.3));
    sheared[0] *= 1.01f;
    sheared[1] += 0.02f * sheared[0];
    const glm::mat3 f = gimbal::gramSchmidt(sheared);
    EXPECT_LT(gimbal::orthogonalityError(glm::dmat3(f)), 1e-6);
    EXPECT_NEAR(glm::determinant(glm::dmat3(f)), 1.0, 1e-6);
}

TEST(AsRotation, AcceptsRotationsAndRejectsTheRest) {
    const glm::dmat3 r = gimbal::quatToMatrix(gimbal::quatFromAxisAngle({0.6, 0.0, 0.8}, 0.7));
    const auto ok = gimbal::asRotation(r);
    ASSERT_TRUE(ok.ok()) << ok.error();
    EXPECT_TRUE(gimbal_test::matricesNear(ok.value(), r, 1e-15));
    // Typed with four decimals: Rz(45°) as 0.7071.
    const auto typed = gimbal::asRotation(gimbal_test::fromRows(0.7071, -0.7071, 0, 0.7071, 0.7071, 0, 0, 0, 1));
    ASSERT_TRUE(typed.ok()) << typed.error();
    EXPECT_LT(gimbal::orthogonalityError(typed.value()), 1e-15);
    EXPECT_LT(gimbal_test::rotationDistance(typed.value(), gimbal::rotZ(gimbal::kPi / 4)), 1e-4);

    EXPECT_FALSE(gimbal::asRotation(1.001 * r).ok()) << "off by a part in a thousand";
    EXPECT_FALSE(gimbal::asRotation(gimbal_test::fromRows(1, 0, 0, 0, 1, 0, 0, 0, -1)).ok()) << "reflection";
    EXPECT_FALSE(gimbal::asRotation(glm::dmat3(0.0)).ok()) << "zero matrix";
    glm::dmat3 withNan = r;
    withNan[1][2] = std::numeric_limits<double>::quiet_NaN();
    const auto nan = gimbal::asRotation(withNan);
    EXPECT_FALSE(nan.ok());
    EXPECT_FALSE(nan.error().empty());
    EXPECT_FALSE(gimbal::isFinite(withNan));
    EXPECT_TRUE(gimbal::isFinite(r));
}

TEST(Drift, RunEndsWhereTheLastSampleSaysAndTheQuaternionStaysOnTheExactRotation) {
    gimbal::DriftOptions options;
    options.steps = 5000;
    options.sampleEvery = 500;
    const gimbal::DriftRun run = gimbal::runDrift(kStep, options);
    ASSERT_EQ(run.samples.size(), 10u);
    const gimbal::DriftSample& last = run.samples.back();
    // The final matrices are the ones the last sample measured.
    EXPECT_EQ(gimbal::orthogonalityError(run.plainMatrix), last.matrixOrthoError);
    EXPECT_EQ(gimbal::orthogonalityError(run.reorthoMatrix), last.reorthoOrthoError);
    EXPECT_NEAR(gimbal::norm(run.quat), 1.0, 1e-6);
    // The exact rotation is the step turned 5000 times: 50 rad about (1, 2, 3).
    const glm::dmat3 expected =
        gimbal::quatToMatrix(gimbal::quatFromAxisAngle(glm::normalize(glm::dvec3(1, 2, 3)), 50.0));
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) {
            EXPECT_NEAR(run.exactMatrix[c][r], expected[c][r], 1e-9) << "column " << c << " row " << r;
            // Float quaternion and re-orthonormalised matrix stay near it.
            EXPECT_NEAR(gimbal::quatToMatrix(run.quat / gimbal::norm(run.quat))[c][r], expected[c][r], 1e-3);
            EXPECT_NEAR(run.reorthoMatrix[c][r], expected[c][r], 1e-3);
        }
    // The same samples as simulateDrift.
    EXPECT_EQ(gimbal::simulateDrift(kStep, options).back().matrixOrthoError, last.matrixOrthoError);
}

TEST(Drift, ExaggeratedRoundoffShearsThePlainMatrixVisibly) {
    // The tour's drift step: 2000 products of 1° about (1, 2, 3), round-off
    // exaggerated so that the sword's shear shows on a projector.
    gimbal::DriftOptions options;
    options.steps = 2000;
    options.sampleEvery = 2000;
    options.roundoffScale = 100000.0;
    const Quat step = gimbal::quatFromAxisAngle(glm::normalize(glm::dvec3(1, 2, 3)), 1.0 * M_PI / 180.0);
    const gimbal::DriftRun run = gimbal::runDrift(step, options);
    const glm::dmat3& m = run.plainMatrix;
    // Columns no longer perpendicular or unit: a shear of at least a few
    // degrees, or a scale change of a few percent.
    double worst = 0.0;
    for (int a = 0; a < 3; ++a) {
        worst = std::fmax(worst, std::abs(glm::length(m[a]) - 1.0));
        for (int b = a + 1; b < 3; ++b) worst = std::fmax(worst, std::abs(glm::dot(m[a], m[b])));
    }
    std::cout << "[ drift ] 2000 steps of 1°, roundoffScale 1e5: worst column error " << worst << ", ‖MᵀM − I‖ "
              << run.samples.back().matrixOrthoError << "\n";
    EXPECT_GT(worst, 0.03);
    EXPECT_LT(run.samples.back().reorthoOrthoError, 1e-6);
    EXPECT_LT(run.samples.back().quatNormError, 1e-6);
}
