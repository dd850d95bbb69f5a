// test_convert.cpp — gimbal-convert's conversions (cli/convert.h) against the
// reference table of DESIGN.md (scipy 1.10.1), the lecture's worked examples,
// and every semantic check with the field its message must name.
#include "cli/convert.h"

#include "core/matrix.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace gimbal {
namespace {

constexpr double kTableTolerance = 1e-6;  // the table has 6 decimals

Conversion convertOk(const ConversionRequest& request) {
    const auto result = convert(request);
    EXPECT_TRUE(result.ok()) << result.error();
    return result.ok() ? result.value() : Conversion{};
}

ConversionRequest euler(const char* seq, double a1, double a2, double a3, std::optional<std::string> toSeq = {}) {
    return {EulerInput{seq, {a1, a2, a3}}, std::move(toSeq)};
}

std::string errorOf(const ConversionRequest& request) {
    const auto result = convert(request);
    EXPECT_FALSE(result.ok()) << "expected an error";
    return result.ok() ? std::string() : result.error();
}

void expectQuat(const Conversion& c, double w, double x, double y, double z, double tolerance = kTableTolerance) {
    EXPECT_NEAR(c.quat.w, w, tolerance);
    EXPECT_NEAR(c.quat.x, x, tolerance);
    EXPECT_NEAR(c.quat.y, y, tolerance);
    EXPECT_NEAR(c.quat.z, z, tolerance);
}

void expectEulerDeg(const Conversion& c, const char* seq, double a1, double a2, double a3, bool lock,
                    double tolerance = kTableTolerance) {
    EXPECT_EQ(c.seq.name(), seq);
    EXPECT_NEAR(radToDeg(c.euler.anglesRad.x), a1, tolerance);
    EXPECT_NEAR(radToDeg(c.euler.anglesRad.y), a2, tolerance);
    EXPECT_NEAR(radToDeg(c.euler.anglesRad.z), a3, tolerance);
    EXPECT_EQ(c.euler.gimbalLock, lock);
}

void expectContains(const std::string& text, const std::string& part) {
    EXPECT_NE(text.find(part), std::string::npos) << "\"" << text << "\" should contain \"" << part << "\"";
}

TEST(ConvertReference, IntrinsicXyzMatchesTableAndExtrinsicZyx) {
    expectQuat(convertOk(euler("XYZ", 10, 20, 30)), 0.943714, 0.127679, 0.144878, 0.268536);
    expectQuat(convertOk(euler("zyx", 30, 20, 10)), 0.943714, 0.127679, 0.144878, 0.268536);
    expectEulerDeg(convertOk(euler("XYZ", 10, 20, 30)), "XYZ", 10, 20, 30, false);
}

TEST(ConvertReference, ExtrinsicXyzMatchesTableInThreeForms) {
    expectQuat(convertOk(euler("xyz", 10, 20, 30)), 0.951549, 0.038135, 0.189308, 0.239298);
    expectQuat(convertOk(euler("ZYX", 30, 20, 10)), 0.951549, 0.038135, 0.189308, 0.239298);
    expectEulerDeg(convertOk(euler("xyz", 10, 20, 30, "XYZ")), "XYZ", -1.116055, 22.242181, 28.451775, false);
}

TEST(ConvertReference, ProperSequencesMatchTable) {
    expectQuat(convertOk(euler("ZXZ", 10, 20, 30)), 0.925417, 0.171010, -0.030154, 0.336824);
    expectEulerDeg(convertOk(euler("ZXZ", 10, 20, 30, "XYZ")), "XYZ", 19.719746, 3.404867, 39.408043, false);
    expectQuat(convertOk(euler("zxz", 10, 20, 30)), 0.925417, 0.171010, 0.030154, 0.336824);
}

TEST(ConvertReference, XyzNinetyNinetyMapsXToY) {
    const Conversion c = convertOk(euler("XYZ", 90, 90, 0));
    expectQuat(c, 0.5, 0.5, 0.5, 0.5);
    // Column 0 of the matrix is the image of x̂: ŷ. GLM indexes [column][row].
    EXPECT_NEAR(c.matrix[0][0], 0.0, 1e-12);
    EXPECT_NEAR(c.matrix[0][1], 1.0, 1e-12);
    EXPECT_NEAR(c.matrix[0][2], 0.0, 1e-12);
    const Conversion extrinsic = convertOk(euler("xyz", 90, 90, 0));
    EXPECT_NEAR(extrinsic.matrix[0][2], -1.0, 1e-12);  // x̂ to −ẑ
}

TEST(ConvertLock, TaitBryanAtNinetyPutsEverythingIntoA1) {
    expectEulerDeg(convertOk(euler("XYZ", 10, 90, 30)), "XYZ", 40, 90, 0, true);
    expectEulerDeg(convertOk(euler("xyz", 10, 90, 30)), "xyz", -20, 90, 0, true);
}

TEST(ConvertLock, ProperAtZeroAndHundredEighty) {
    expectEulerDeg(convertOk(euler("ZXZ", 10, 0, 30)), "ZXZ", 40, 0, 0, true);
    expectEulerDeg(convertOk(euler("ZXZ", 10, 180, 30)), "ZXZ", -20, 180, 0, true);
}

TEST(ConvertLock, NotFlaggedAwayFromTheLock) {
    EXPECT_FALSE(convertOk(euler("XYZ", 10, 89, 30)).euler.gimbalLock);
    EXPECT_FALSE(convertOk(euler("ZXZ", 10, 1, 30)).euler.gimbalLock);
}

TEST(ConvertLecture, QuaternionOfNinetyAboutY) {
    const Conversion c = convertOk({AxisAngleInput{{0, 1, 0}, 90}, {}});
    expectQuat(c, std::cos(kPi / 4), 0, std::sin(kPi / 4), 0, 1e-15);
    EXPECT_NEAR(c.rotationVectorRad.y, kPi / 2, 1e-15);
}

TEST(ConvertLecture, SwordIsQ1TimesQ0) {
    // q0 = 90° about y, q1 = −30° about x; "q0 then q1" is q1·q0.
    const Quat q0(std::cos(kPi / 4), 0, std::sin(kPi / 4), 0);
    const Quat q1(std::cos(-kPi / 12), std::sin(-kPi / 12), 0, 0);
    const Quat q = hamilton(q1, q0);
    // The lecture's expansion of the product.
    const double w = std::cos(-kPi / 12) * std::cos(kPi / 4);
    const double x = std::sin(-kPi / 12) * std::cos(kPi / 4);
    const double y = std::cos(-kPi / 12) * std::sin(kPi / 4);
    const double z = std::sin(-kPi / 12) * std::sin(kPi / 4);
    const Conversion fromQuat = convertOk({QuatInput{{q.w, q.x, q.y, q.z}}, {}});
    expectQuat(fromQuat, w, x, y, z, 1e-15);
    // Fixed axes: y first, then x, so extrinsic "yxz" (90, −30, 0) ...
    expectQuat(convertOk(euler("yxz", 90, -30, 0)), w, x, y, z, 1e-15);
    // ... which in the lecture's XYZ is at gimbal lock (β = 90°).
    expectEulerDeg(fromQuat, "XYZ", -30, 90, 0, true, 1e-9);
    // The 6-digit form printed in --help is within the quaternion tolerance.
    expectQuat(convertOk({QuatInput{{0.683013, -0.183013, 0.683013, -0.183013}}, {}}), w, x, y, z, 1e-6);
}

TEST(ConvertOutput, DefaultSequenceIsTheInputsOrXyz) {
    EXPECT_EQ(convertOk(euler("zxz", 10, 20, 30)).seq.name(), "zxz");
    EXPECT_EQ(convertOk({QuatInput{{1, 0, 0, 0}}, {}}).seq.name(), "XYZ");
    EXPECT_EQ(convertOk({QuatInput{{1, 0, 0, 0}}, std::string("zyx")}).seq.name(), "zyx");
}

TEST(ConvertOutput, QuaternionIsCanonical) {
    expectQuat(convertOk({QuatInput{{-1, 0, 0, 0}}, {}}), 1, 0, 0, 0, 0);
    expectQuat(convertOk({QuatInput{{0, 0, -1, 0}}, {}}), 0, 0, 1, 0, 0);
    expectQuat(convertOk({QuatInput{{-0.5, -0.5, 0.5, 0.5}}, {}}), 0.5, 0.5, -0.5, -0.5, 0);
}

TEST(ConvertOutput, AxisAngleAtZeroIsAxisX) {
    const Conversion c = convertOk({QuatInput{{1, 0, 0, 0}}, {}});
    EXPECT_EQ(c.axisAngle.axis, glm::dvec3(1, 0, 0));
    EXPECT_EQ(c.axisAngle.angleRad, 0.0);
    EXPECT_EQ(c.rotationVectorRad, glm::dvec3(0.0));
}

TEST(ConvertOutput, AllFormsAgreeForEveryConvention) {
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> angle(-180.0, 180.0);
    for (const EulerSeq& seq : EulerSeq::all()) {
        for (int n = 0; n < 20; ++n) {
            const double a1 = angle(random), a2 = angle(random) / 2, a3 = angle(random);
            const Conversion c = convertOk(euler(seq.name().c_str(), a1, a2, a3));
            const Quat expected = eulerToQuat(seq, glm::dvec3(degToRad(a1), degToRad(a2), degToRad(a3)));
            EXPECT_NEAR(std::abs(glm::dot(c.quat, expected)), 1.0, 1e-12) << seq.name();
            // The Euler output recomposes to the same rotation, as do the
            // axis-angle, the rotation vector and the matrix.
            EXPECT_NEAR(std::abs(glm::dot(eulerToQuat(seq, c.euler.anglesRad), c.quat)), 1.0, 1e-12);
            EXPECT_NEAR(std::abs(glm::dot(quatFromAxisAngle(c.axisAngle), c.quat)), 1.0, 1e-12);
            EXPECT_NEAR(std::abs(glm::dot(quatFromRotationVector(c.rotationVectorRad), c.quat)), 1.0, 1e-12);
            EXPECT_NEAR(std::abs(glm::dot(matrixToQuat(c.matrix), c.quat)), 1.0, 1e-12);
        }
    }
}

TEST(ConvertInput, AnglesWrapExactly) {
    const Conversion wrapped = convertOk(euler("XYZ", 360030, -350, 370));
    const Conversion plain = convertOk(euler("XYZ", 30, 10, 10));
    EXPECT_EQ(wrapped.quat, plain.quat);
    EXPECT_TRUE(convert(euler("XYZ", kMaxAngleDeg, 0, 0)).ok());
    EXPECT_TRUE(convert({AxisAngleInput{{1, 0, 0}, -kMaxAngleDeg}, {}}).ok());
}

TEST(ConvertInput, MatrixRowsAreRows) {
    // Rz(90°) by rows: [[0, −1, 0], [1, 0, 0], [0, 0, 1]] maps x̂ to ŷ.
    const Conversion c = convertOk({MatrixInput{{{{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}}}, {}});
    expectQuat(c, std::cos(kPi / 4), 0, 0, std::sin(kPi / 4), 1e-15);
}

TEST(ConvertInput, MatrixTypedToFourDecimalsPasses) {
    const Conversion c = convertOk({MatrixInput{{{{0.7071, -0.7071, 0}, {0.7071, 0.7071, 0}, {0, 0, 1}}}}, {}});
    expectEulerDeg(c, "XYZ", 0, 0, 45, false, 1e-3);
}

TEST(ConvertInput, QuaternionWithinToleranceIsNormalised) {
    const Conversion c = convertOk({QuatInput{{0.7071, 0, 0.7071, 0}}, {}});
    EXPECT_NEAR(norm(c.quat), 1.0, 1e-15);
    EXPECT_TRUE(convert({QuatInput{{1.0 + 0.9 * kQuatNormTolerance, 0, 0, 0}}, {}}).ok());
    EXPECT_TRUE(convert({QuatInput{{1.0 - 0.9 * kQuatNormTolerance, 0, 0, 0}}, {}}).ok());
}

TEST(ConvertInput, AxisOfAnyNonZeroLengthIsNormalised) {
    const Conversion unit = convertOk({AxisAngleInput{{0, 1, 0}, 90}, {}});
    for (double scale : {2.0, 1e-200, 1e200, 1e-310}) {
        const Conversion scaled = convertOk({AxisAngleInput{{0, scale, 0}, 90}, {}});
        EXPECT_NEAR(std::abs(glm::dot(scaled.quat, unit.quat)), 1.0, 1e-15) << scale;
    }
}

TEST(ConvertInput, RotationVectorIsRadians) {
    expectQuat(convertOk({RotvecInput{{0, kPi / 2, 0}}, {}}), std::cos(kPi / 4), 0, std::sin(kPi / 4), 0, 1e-15);
}

TEST(ConvertErrors, UnknownSequenceNamesTheField) {
    for (const char* bad : {"XXY", "XyZ", "ABC", "", "XYZX", "xy"}) {
        const std::string message = errorOf(euler(bad, 1, 2, 3));
        expectContains(message, "euler.seq: unknown Euler sequence");
        expectContains(message, std::string("\"") + bad + "\"");
    }
    expectContains(errorOf({QuatInput{{1, 0, 0, 0}}, std::string("XYW")}), "to_seq: unknown Euler sequence \"XYW\"");
}

TEST(ConvertErrors, NonFiniteNumbersNameTheirField) {
    const double inf = std::numeric_limits<double>::infinity();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    expectContains(errorOf(euler("XYZ", 0, nan, 0)), "euler.deg[1]: nan is not a finite number");
    expectContains(errorOf({QuatInput{{1, 0, inf, 0}}, {}}), "quat[2]: inf is not a finite number");
    expectContains(errorOf({MatrixInput{{{{1, 0, 0}, {0, 1, 0}, {0, -inf, 1}}}}, {}}), "matrix[2][1]: -inf");
    expectContains(errorOf({AxisAngleInput{{nan, 0, 1}, 5}, {}}), "axis_angle.axis[0]: nan");
    expectContains(errorOf({AxisAngleInput{{0, 0, 1}, inf}, {}}), "axis_angle.deg: inf");
    expectContains(errorOf({RotvecInput{{0, 0, nan}}, {}}), "rotvec[2]: nan");
}

TEST(ConvertErrors, HugeAnglesAreRefused) {
    expectContains(errorOf(euler("XYZ", 1e300, 0, 0)), "euler.deg[0]: 1e+300° is beyond ±1e+09°");
    expectContains(errorOf(euler("XYZ", 0, 0, -2 * kMaxAngleDeg)), "euler.deg[2]");
    expectContains(errorOf({AxisAngleInput{{0, 0, 1}, 1e300}, {}}), "axis_angle.deg: 1e+300° is beyond");
    expectContains(errorOf({RotvecInput{{0, 1e300, 0}}, {}}), "rotvec[1]: 1e+300 rad is beyond");
}

TEST(ConvertErrors, QuaternionNorm) {
    expectContains(errorOf({QuatInput{{0, 0, 0, 0}}, {}}), "quat: (0, 0, 0, 0) has norm 0");
    expectContains(errorOf({QuatInput{{2, 0, 0, 0}}, {}}), "quat: norm 2 is not within 0.001 of 1");
    expectContains(errorOf({QuatInput{{1.0 + 1.1 * kQuatNormTolerance, 0, 0, 0}}, {}}), "quat: norm 1.0011");
    expectContains(errorOf({QuatInput{{0.5, 0.5, 0.5, 0.4}}, {}}), "quat: norm 0.9539");
    // Components whose squares overflow: a norm, but not a finite one.
    expectContains(errorOf({QuatInput{{1e200, 0, 0, 0}}, {}}), "quat: norm inf");
}

TEST(ConvertErrors, MatrixThatIsNotARotation) {
    expectContains(errorOf({MatrixInput{{{{1, 0, 0}, {0, 1, 0}, {0, 0, -1}}}}, {}}), "matrix is a reflection");
    expectContains(errorOf({MatrixInput{{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1.001}}}}, {}}), "matrix is not a rotation");
    expectContains(errorOf({MatrixInput{{{{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}}}, {}}), "matrix is not a rotation");
}

TEST(ConvertErrors, ZeroAxis) {
    expectContains(errorOf({AxisAngleInput{{0, 0, 0}, 30}, {}}), "axis_angle.axis: (0, 0, 0) has zero length");
    expectContains(errorOf({AxisAngleInput{{0, -0.0, 0}, 0}, {}}), "axis_angle.axis");
}

TEST(ConvertErrors, InputIsCheckedBeforeTheOutputSequence) {
    expectContains(errorOf({QuatInput{{0, 0, 0, 0}}, std::string("bad")}), "quat:");
}

TEST(QuoteForMessage, CutsLongTextAndHidesControlBytes) {
    EXPECT_EQ(quoteForMessage("XYZ"), "\"XYZ\"");
    EXPECT_EQ(quoteForMessage("a\nb"), "\"a?b\"");
    const std::string quoted = quoteForMessage(std::string(1000, 'x'));
    EXPECT_LT(quoted.size(), 50u);
    EXPECT_EQ(quoted.substr(quoted.size() - 4), "...\"");
    // Never cuts a two-byte UTF-8 letter in half.
    std::string accents;
    for (int n = 0; n < 30; ++n) accents += "é";
    const std::string cut = quoteForMessage(accents);
    EXPECT_EQ((cut.size() - 5) % 2, 0u);  // quotes and "..." are 5 bytes
}

}  // namespace
}  // namespace gimbal
