// test_operations.cpp — gimbal-convert's compose, apply and interp
// (cli/operations.h): the lecture's worked example against products of the
// basic matrices, the sign choice of interp both ways, every bad input with
// the operand path its message must name, the command line and the --batch
// line of each operation, and their text.
#include "cli/operations.h"

#include "cli/batch.h"
#include "cli/command_line.h"
#include "cli/output.h"
#include "core/basic_rotations.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <random>

namespace gimbal {
namespace {

using Json = nlohmann::json;

const RotationInput kNinetyAboutY = AxisAngleInput{{0, 1, 0}, 90};
const RotationInput kMinusThirtyAboutX = AxisAngleInput{{1, 0, 0}, -30};
const RotationInput kYaw170 = AxisAngleInput{{0, 0, 1}, 170};
const RotationInput kYawMinus169 = AxisAngleInput{{0, 0, 1}, -169};

Quat quat(double w, double x, double y, double z) { return Quat(w, x, y, z); }

testing::AssertionResult quatsNear(const Quat& actual, const Quat& expected, double tolerance) {
    for (int i = 0; i < 4; ++i)
        if (!(std::abs(actual[i] - expected[i]) <= tolerance))
            return testing::AssertionFailure() << "(w " << actual.w << ", x " << actual.x << ", y " << actual.y
                                               << ", z " << actual.z << ") differs in component " << i;
    return testing::AssertionSuccess();
}

testing::AssertionResult vectorsNear(const glm::dvec3& actual, const glm::dvec3& expected, double tolerance) {
    for (int i = 0; i < 3; ++i)
        if (!(std::abs(actual[i] - expected[i]) <= tolerance))
            return testing::AssertionFailure()
                   << "(" << actual.x << ", " << actual.y << ", " << actual.z << ") differs in component " << i;
    return testing::AssertionSuccess();
}

template <class T>
T okOf(const Result<T>& result) {
    EXPECT_TRUE(result.ok()) << result.error();
    return result.ok() ? result.value() : T{};
}

template <class T>
void expectError(const Result<T>& result, const std::string& start) {
    ASSERT_FALSE(result.ok()) << "expected an error starting " << start;
    EXPECT_EQ(result.error().rfind(start, 0), 0u)
        << "got \"" << result.error() << "\"\n  expected it to start \"" << start << "\"";
    EXPECT_EQ(result.error().find('\n'), std::string::npos) << "one line";
}

Interpolation interp(RotationInput a, RotationInput b, double t, bool shortest = true) {
    return okOf(interpolateRotations({std::move(a), std::move(b), t, shortest}));
}

TEST(ComposeRotations, LecturesSwordInBothOrders) {
    const Composition c = okOf(composeRotations({kNinetyAboutY, kMinusThirtyAboutX, {}}));
    // The lecture's q = q1·q0 to its six digits, and the other order.
    EXPECT_TRUE(quatsNear(c.aThenB.quat, quat(0.683013, -0.183013, 0.683013, -0.183013), 1e-6));
    EXPECT_TRUE(quatsNear(c.bThenA.quat, quat(0.683013, -0.183013, 0.683013, 0.183013), 1e-6));
    // As matrices, "A then B" is R_B·R_A: Rx(−30°)·Ry(90°), built from the basic rotations.
    const glm::dmat3 aThenB = rotX(degToRad(-30)) * rotY(degToRad(90));
    const glm::dmat3 bThenA = rotY(degToRad(90)) * rotX(degToRad(-30));
    for (int c0 = 0; c0 < 3; ++c0) {
        EXPECT_TRUE(vectorsNear(c.aThenB.matrix[c0], aThenB[c0], 1e-15)) << "column " << c0;
        EXPECT_TRUE(vectorsNear(c.bThenA.matrix[c0], bThenA[c0], 1e-15)) << "column " << c0;
    }
    // The sword's tip along x: first to −z, then −30° about x takes −z to (0, −0.5, −0.866).
    EXPECT_TRUE(vectorsNear(c.aThenB.matrix * glm::dvec3(1, 0, 0), {0, -0.5, -std::sqrt(0.75)}, 1e-15));
    EXPECT_NEAR(radToDeg(c.angleBetweenRad), 42.181162357998, 1e-9);
    EXPECT_EQ(c.aThenB.seq.name(), "XYZ");
    EXPECT_TRUE(c.aThenB.euler.gimbalLock) << "XYZ (−30°, 90°, 0°), the lecture's lock";
}

TEST(ComposeRotations, CommutingPairsAreZeroApart) {
    const Composition sameAxis = okOf(composeRotations({AxisAngleInput{{0, 0, 1}, 30}, RotvecInput{{0, 0, 1}}, {}}));
    EXPECT_LT(sameAxis.angleBetweenRad, 1e-15);
    // Half turns about perpendicular axes commute as rotations (qx·qy = −qy·qx).
    const Composition halfTurns =
        okOf(composeRotations({AxisAngleInput{{1, 0, 0}, 180}, EulerInput{"XYZ", {0, 180, 0}}, {}}));
    EXPECT_LT(halfTurns.angleBetweenRad, 1e-15);
    const Composition quarterTurns =
        okOf(composeRotations({AxisAngleInput{{1, 0, 0}, 90}, EulerInput{"XYZ", {0, 90, 0}}, {}}));
    EXPECT_NEAR(radToDeg(quarterTurns.angleBetweenRad), 120.0, 1e-12);
}

TEST(ComposeRotations, OutputSequenceIsToSeqElseTheFirstEulerOperandsElseXyz) {
    const RotationInput zxz = EulerInput{"ZXZ", {10, 20, 30}};
    const RotationInput yxy = EulerInput{"yxy", {1, 2, 3}};
    EXPECT_EQ(okOf(composeRotations({QuatInput{{1, 0, 0, 0}}, zxz, {}})).aThenB.seq.name(), "ZXZ");
    EXPECT_EQ(okOf(composeRotations({yxy, zxz, {}})).bThenA.seq.name(), "yxy");
    EXPECT_EQ(okOf(composeRotations({yxy, zxz, std::string("zyx")})).aThenB.seq.name(), "zyx");
    EXPECT_EQ(okOf(composeRotations({kNinetyAboutY, kNinetyAboutY, {}})).aThenB.seq.name(), "XYZ");
    // The identity first: both products are B, in B's own sequence and angles.
    const Composition c = okOf(composeRotations({QuatInput{{1, 0, 0, 0}}, zxz, {}}));
    EXPECT_NEAR(radToDeg(c.aThenB.euler.anglesRad.y), 20.0, 1e-12);
}

TEST(ComposeRotations, ErrorsNameTheOperand) {
    expectError(composeRotations({QuatInput{{2, 0, 0, 0}}, kNinetyAboutY, {}}), "compose.a.quat: norm 2 is not within");
    expectError(composeRotations({kNinetyAboutY, EulerInput{"XYW", {0, 0, 0}}, {}}),
                "compose.b.euler.seq: unknown Euler sequence \"XYW\"");
    expectError(composeRotations({kNinetyAboutY, MatrixInput{{{{1, 0, 0}, {0, 1, 0}, {0, 0, -1}}}}, {}}),
                "compose.b.matrix is a reflection");
    expectError(composeRotations({kNinetyAboutY, RotvecInput{{0, 0, 1e300}}, {}}), "compose.b.rotvec[2]: 1e+300");
    expectError(composeRotations({kNinetyAboutY, kNinetyAboutY, std::string("XXY")}),
                "to_seq: unknown Euler sequence \"XXY\"");
}

TEST(ApplyRotation, MatrixAndSandwichAgree) {
    const Application a = okOf(applyRotation({kNinetyAboutY, {1, 0, 0}}));
    EXPECT_TRUE(vectorsNear(a.byMatrix, {0, 0, -1}, 1e-15)) << "90° about y takes x̂ to −ẑ";
    EXPECT_TRUE(quatsNear(a.sandwich, quat(0, 0, 0, -1), 1e-15));
    EXPECT_TRUE(vectorsNear(a.vector, {1, 0, 0}, 0.0));
    std::mt19937_64 rng(31);
    std::uniform_real_distribution<double> uniform(-100.0, 100.0);
    for (int n = 0; n < 200; ++n) {
        const RotationInput rotation = RotvecInput{{uniform(rng) / 40, uniform(rng) / 40, uniform(rng) / 40}};
        const glm::dvec3 v(uniform(rng), uniform(rng), uniform(rng));
        const Application b = okOf(applyRotation({rotation, {v.x, v.y, v.z}}));
        EXPECT_NEAR(glm::length(b.byMatrix), glm::length(v), 1e-12);
        EXPECT_NEAR(b.sandwich.w, 0.0, 1e-12);
        EXPECT_LE(b.largestDifference, 1e-12);
        const double diff =
            std::fmax(std::abs(b.byMatrix.x - b.sandwich.x),
                      std::fmax(std::abs(b.byMatrix.y - b.sandwich.y), std::abs(b.byMatrix.z - b.sandwich.z)));
        EXPECT_EQ(b.largestDifference, diff);
    }
}

TEST(ApplyRotation, HugeVectorsStayFinite) {
    const Application a = okOf(applyRotation({EulerInput{"XYZ", {10, 20, 30}}, {1e300, -1e300, 1e300}}));
    for (int i = 0; i < 3; ++i) {
        EXPECT_TRUE(std::isfinite(a.byMatrix[i]));
        EXPECT_TRUE(std::isfinite(a.sandwich[i]));
    }
}

TEST(ApplyRotation, ErrorsNameTheField) {
    expectError(applyRotation({AxisAngleInput{{0, 0, 0}, 90}, {1, 0, 0}}),
                "apply.rotation.axis_angle.axis: (0, 0, 0) has zero length");
    expectError(applyRotation({kNinetyAboutY, {1, -2e300, 0}}), "apply.vector[1]: -2e+300 is beyond ±1e+300");
    expectError(applyRotation({kNinetyAboutY, {1, 0, std::nan("")}}), "apply.vector[2]: nan is not a finite number");
}

// Yaw 170° and yaw −169°: 21° apart, but their quaternions have a negative dot.
TEST(InterpolateRotations, ShorterArcNegatesAndSaysSo) {
    const Interpolation i = interp(kYaw170, kYawMinus169, 0.5);
    EXPECT_LT(i.dot, 0.0);
    EXPECT_TRUE(i.negated);
    EXPECT_TRUE(quatsNear(i.target, -i.b, 0.0));
    EXPECT_NEAR(radToDeg(i.shorterArcRad), 21.0, 1e-12);
    EXPECT_NEAR(radToDeg(i.longerArcRad), 339.0, 1e-12);
    EXPECT_EQ(i.pathArcRad, i.shorterArcRad);
    // Halfway along the shorter arc is yaw 180.5°.
    EXPECT_TRUE(quatsNear(i.slerp.quat, quatAbout(Axis::Z, degToRad(180.5)), 1e-15));
    EXPECT_TRUE(quatsNear(i.nlerp.quat, i.slerp.quat, 1e-15)) << "NLERP and SLERP meet at t = 0.5";
    EXPECT_NEAR(radToDeg(i.slerp.turnedRad), 10.5, 1e-9);
    // LERP's midpoint of unit 4-vectors Ω = 10.5° apart is cos(Ω/2) long.
    EXPECT_NEAR(i.lerpNorm, std::cos(degToRad(21.0 / 4)), 1e-15);
    EXPECT_TRUE(quatsNear(i.lerp, 0.5 * (i.a - i.b), 1e-16));
}

TEST(InterpolateRotations, NoShortestGoesTheLongWay) {
    const Interpolation i = interp(kYaw170, kYawMinus169, 0.5, false);
    EXPECT_FALSE(i.negated);
    EXPECT_TRUE(quatsNear(i.target, i.b, 0.0));
    EXPECT_EQ(i.pathArcRad, i.longerArcRad);
    EXPECT_NEAR(radToDeg(i.pathArcRad), 339.0, 1e-12);
    // Halfway the long way round, back through 0°: yaw 170° − 169.5° = 0.5°.
    EXPECT_TRUE(quatsNear(i.slerp.quat, quatAbout(Axis::Z, degToRad(0.5)), 1e-14));
    EXPECT_NEAR(radToDeg(i.slerp.turnedRad), 169.5, 1e-9);
    // Through the middle of the 4-ball: the LERP nearly vanishes.
    EXPECT_NEAR(i.lerpNorm, std::sin(degToRad(21.0 / 4)), 1e-15);
    const Interpolation end = interp(kYaw170, kYawMinus169, 0.75, false);
    EXPECT_NEAR(radToDeg(end.slerp.turnedRad), 254.25, 1e-9) << "more than 180°: the angle along the path";
    EXPECT_GT(std::abs(radToDeg(end.nlerp.turnedRad) - 254.25), 1.0) << "NLERP's speed is not constant";
}

TEST(InterpolateRotations, QuatOperandsKeepTheirSignOtherFormsAreCanonical) {
    const double h = std::sqrt(0.5);
    // −(90° about z), typed with w < 0: the same rotation, the other end of the 4-sphere.
    const Interpolation typed = interp(QuatInput{{1, 0, 0, 0}}, QuatInput{{-h, 0, 0, -h}}, 0.5);
    EXPECT_TRUE(quatsNear(typed.b, quat(-h, 0, 0, -h), 1e-15));
    EXPECT_TRUE(typed.negated);
    EXPECT_NEAR(radToDeg(typed.pathArcRad), 90.0, 1e-12);
    EXPECT_NEAR(radToDeg(interp(QuatInput{{1, 0, 0, 0}}, QuatInput{{-h, 0, 0, -h}}, 0.5, false).pathArcRad), 270.0,
                1e-12);
    // The same rotation by its matrix comes canonical: nothing to negate.
    const Interpolation byMatrix =
        interp(QuatInput{{1, 0, 0, 0}}, MatrixInput{{{{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}}}, 0.5);
    EXPECT_TRUE(quatsNear(byMatrix.b, quat(h, 0, 0, h), 1e-15));
    EXPECT_FALSE(byMatrix.negated);
    // An Euler product can come out with w < 0; as an operand it is canonical.
    const RotationInput euler = EulerInput{"XYZ", {120, 120, 120}};
    ASSERT_LT(eulerToQuat(EulerSeq{}, glm::dvec3(degToRad(120))).w, 0.0);
    EXPECT_GE(interp(euler, kYaw170, 0.5).a.w, 0.0);
}

TEST(InterpolateRotations, EndsAreTheKeyframes) {
    const Interpolation start = interp(kYaw170, kYawMinus169, 0.0, false);
    EXPECT_TRUE(quatsNear(start.slerp.quat, start.a, 0.0));
    EXPECT_EQ(start.slerp.turnedRad, 0.0);
    const Interpolation end = interp(kYaw170, kYawMinus169, 1.0);
    EXPECT_TRUE(quatsNear(end.slerp.quat, -end.b, 1e-15));
    EXPECT_TRUE(quatsNear(end.lerp, -end.b, 0.0));
    EXPECT_NEAR(end.lerpNorm, 1.0, 1e-15);
}

TEST(InterpolateRotations, ErrorsNameTheField) {
    expectError(interpolateRotations({kYaw170, kYaw170, 1.5, true}), "interp.t: 1.5 is outside [0, 1]");
    expectError(interpolateRotations({kYaw170, kYaw170, -0.25, true}), "interp.t: -0.25 is outside [0, 1]");
    expectError(interpolateRotations({QuatInput{{1, 0, 0, 0.5}}, kYaw170, 0.5, true}), "interp.a.quat: norm 1.11803");
    expectError(interpolateRotations({kYaw170, EulerInput{"xyz", {0, 2e9, 0}}, 0.5, true}),
                "interp.b.euler.deg[1]: 2e+09° is beyond");
    // q to −q, the long way: a full turn about no particular axis.
    expectError(interpolateRotations({QuatInput{{1, 0, 0, 0}}, QuatInput{{-1, 0, 0, 0}}, 0.5, false}),
                "interp.b: −qA, the same rotation as a");
    expectError(interpolateRotations({QuatInput{{0.6, 0.8, 0, 0}}, QuatInput{{-0.6, -0.8, 1e-7, 0}}, 0.5, false}),
                "interp.b: −qA");
    // Along the shorter arc the same keyframes do not move.
    const Interpolation still = interp(QuatInput{{1, 0, 0, 0}}, QuatInput{{-1, 0, 0, 0}}, 0.5);
    EXPECT_TRUE(quatsNear(still.slerp.quat, quat(1, 0, 0, 0), 0.0));
    EXPECT_EQ(still.pathArcRad, 0.0);
}

CommandLine commandLineOf(const std::vector<std::string>& args) { return okOf(parseCommandLine(args)); }

TEST(OperationCommandLine, ComposeReadsBothRotationsAndItsOptions) {
    const CommandLine c = commandLineOf({"compose", "--euler", "ZXZ", "1", "2", "3", "then", "--quat", "1", "0", "0",
                                         "0", "--to-seq", "zyx", "--json"});
    EXPECT_EQ(c.mode, CliMode::Compose);
    EXPECT_TRUE(c.json);
    EXPECT_EQ(std::get<EulerInput>(c.compose.a).seq, "ZXZ");
    EXPECT_EQ(std::get<QuatInput>(c.compose.b).wxyz[0], 1.0);
    EXPECT_EQ(c.compose.toSeq, std::optional<std::string>("zyx"));
    // Options may come first.
    EXPECT_EQ(commandLineOf({"compose", "--json", "--rotvec", "0", "0", "1", "then", "--rotvec", "1", "0", "0"}).mode,
              CliMode::Compose);
}

TEST(OperationCommandLine, ApplyAndInterp) {
    const CommandLine a = commandLineOf({"apply", "--axis-angle", "0", "1", "0", "90", "--vector", "1", "-2", "3e0"});
    EXPECT_EQ(a.mode, CliMode::Apply);
    EXPECT_EQ(a.apply.vector, (std::array<double, 3>{1, -2, 3}));
    EXPECT_EQ(std::get<AxisAngleInput>(a.apply.rotation).deg, 90.0);
    const CommandLine i =
        commandLineOf({"interp", "--quat", "1", "0", "0", "0", "to", "--matrix", "1",    "0",
                       "0",      "0",      "1", "0", "0", "0", "1",  "--t",      "0.25", "--no-shortest"});
    EXPECT_EQ(i.mode, CliMode::Interp);
    EXPECT_EQ(i.interp.t, 0.25);
    EXPECT_FALSE(i.interp.shortest);
    EXPECT_TRUE(std::holds_alternative<MatrixInput>(i.interp.b));
    EXPECT_TRUE(commandLineOf({"interp", "--quat", "1", "0", "0", "0", "to", "--quat", "1", "0", "0", "0", "--t", "1"})
                    .interp.shortest);
}

void expectCommandLineError(const std::vector<std::string>& args, const std::string& start) {
    expectError(parseCommandLine(args), start);
}

TEST(OperationCommandLine, UsageErrors) {
    const std::vector<std::string> q = {"--quat", "1", "0", "0", "0"};
    auto with = [&q](std::vector<std::string> head, std::vector<std::string> tail = {}) {
        std::vector<std::string> args = std::move(head);
        args.insert(args.end(), q.begin(), q.end());
        args.insert(args.end(), tail.begin(), tail.end());
        return args;
    };
    expectCommandLineError({"compose"}, "compose: no rotation given; for example compose --axis-angle");
    expectCommandLineError(with({"compose"}), "compose: expected then and a second rotation");
    expectCommandLineError(with({"compose"}, {"then"}), "compose: no rotation after then");
    expectCommandLineError(with({"compose", "then"}), "compose: no rotation before then");
    expectCommandLineError(with({"compose"}, {"then", "--quat", "1", "0", "0", "0", "then"}),
                           "compose: then given twice");
    expectCommandLineError(
        with({"compose"}, {"--euler", "XYZ", "0", "0", "0"}),
        "compose: two rotations (--quat and --euler) where one is expected; put then between the two");
    expectCommandLineError({"compose", "--quat", "1", "0", "0", "then", "--quat", "1", "0", "0", "0"},
                           "compose.a: --quat: expected 4 values (W X Y Z), got 3");
    expectCommandLineError(with({"compose"}, {"then", "--euler", "XYZ", "1", "x", "3"}),
                           "compose.b.euler.deg[1]: \"x\" is not a decimal number");
    expectCommandLineError(with({"compose"}, {"then", "--quat", "1", "0", "0", "0", "--json", "--json"}),
                           "compose: --json given twice");
    expectCommandLineError(with({"compose"}, {"then", "--quat", "1", "0", "0", "0", "--t", "1"}),
                           "compose: unknown flag \"--t\"");
    expectCommandLineError(with({"compose"}, {"to", "--quat", "1", "0", "0", "0"}),
                           "compose: unexpected argument \"to\"");
    expectCommandLineError(with({"apply"}), "apply: --vector VX VY VZ is missing");
    expectCommandLineError(with({"apply"}, {"--vector", "1", "2"}), "--vector: expected 3 values (VX VY VZ), got 2");
    expectCommandLineError(with({"apply"}, {"--vector", "1", "inf", "2"}),
                           "apply.vector[1]: \"inf\" is not a decimal number");
    expectCommandLineError(with({"apply"}, {"--vector", "0", "0", "1", "--to-seq", "XYZ"}),
                           "--to-seq: only a conversion and compose answer with Euler angles; apply has none");
    expectCommandLineError(with({"apply"}, {"--quat", "1", "0", "0", "0"}),
                           "apply: give exactly one rotation: --quat and --quat both given");
    expectCommandLineError(with({"apply"}, {"--vector", "0", "0", "1", "--no-shortest"}),
                           "apply: unknown flag \"--no-shortest\"");
    expectCommandLineError(with({"interp"}, {"to", "--quat", "1", "0", "0", "0"}), "interp: --t T is missing");
    expectCommandLineError(with({"interp"}, {"to", "--quat", "1", "0", "0", "0", "--t"}), "--t: expected a number");
    expectCommandLineError(with({"interp"}, {"to", "--quat", "1", "0", "0", "0", "--t", "half"}),
                           "interp.t: \"half\" is not a decimal number");
    expectCommandLineError(with({"interp"}, {"to", "--quat", "1", "0", "0", "0", "--t", "1", "--t", "0"}),
                           "interp: --t given twice");
    expectCommandLineError(with({"interp"}, {"--t", "0.5"}), "interp: expected to and a second rotation");
    expectCommandLineError(with({"interp"}, {"to", "--quat", "1", "0", "0", "0", "--t", "1", "-x"}),
                           "interp: unknown flag \"-x\"");
}

TEST(OperationCommandLine, HelpShowsTheOperations) {
    const std::string help = helpText();
    for (const char* part :
         {"gimbal-convert compose ROTATION then ROTATION [--to-seq SEQ] [--json]",
          "gimbal-convert apply ROTATION --vector VX VY VZ [--json]",
          "gimbal-convert interp ROTATION to ROTATION --t T [--no-shortest] [--json]", "\"A then B\" = qB·qA",
          "q·(0, v)·q⁻¹", "--no-shortest", "339°", "\"compose\": {\"a\": {...}, \"b\": {...}}",
          "\"apply\": {\"rotation\": {...}, \"vector\": [x, y, z]}",
          "\"interp\": {\"a\": {...}, \"b\": {...}, \"t\": t"})
        EXPECT_NE(help.find(part), std::string::npos) << "help lacks " << part;
}

Request requestOf(const std::string& line) { return okOf(parseBatchRequest(line)); }

TEST(OperationBatchLines, EachOperationParses) {
    const Request compose = requestOf(
        R"({"compose": {"a": {"quat": [1, 0, 0, 0]}, "b": {"euler": {"seq": "zxz", "deg": [1, 2, 3]}}}, "to_seq": "ZYX"})");
    ASSERT_TRUE(std::holds_alternative<ComposeRequest>(compose));
    EXPECT_EQ(std::get<EulerInput>(std::get<ComposeRequest>(compose).b).seq, "zxz");
    EXPECT_EQ(std::get<ComposeRequest>(compose).toSeq, std::optional<std::string>("ZYX"));
    const Request apply = requestOf(R"({"apply": {"vector": [1, 2, 3], "rotation": {"rotvec": [0, 0, 1]}}})");
    ASSERT_TRUE(std::holds_alternative<ApplyRequest>(apply));
    EXPECT_EQ(std::get<ApplyRequest>(apply).vector, (std::array<double, 3>{1, 2, 3}));
    const Request interp = requestOf(
        R"({"interp": {"a": {"quat": [1, 0, 0, 0]}, "b": {"quat": [0, 1, 0, 0]}, "t": 0.5, "shortest": false}})");
    ASSERT_TRUE(std::holds_alternative<InterpRequest>(interp));
    EXPECT_EQ(std::get<InterpRequest>(interp).t, 0.5);
    EXPECT_FALSE(std::get<InterpRequest>(interp).shortest);
    EXPECT_TRUE(std::get<InterpRequest>(
                    requestOf(R"({"interp": {"a": {"quat": [1, 0, 0, 0]}, "b": {"quat": [0, 1, 0, 0]}, "t": 0}})"))
                    .shortest);
    EXPECT_TRUE(std::holds_alternative<ConversionRequest>(requestOf(R"({"quat": [1, 0, 0, 0]})")));
}

void expectLineError(const std::string& line, const std::string& start) { expectError(parseBatchRequest(line), start); }

TEST(OperationBatchLines, BadLinesNameTheirField) {
    const std::string q = R"({"quat": [1, 0, 0, 0]})";
    expectLineError(R"({"compose": {"a": )" + q + "}}",
                    "compose: missing key \"b\"; expected an object with keys \"a\" and \"b\"");
    expectLineError(R"({"compose": [1, 2]})",
                    "compose: expected an object with keys \"a\" and \"b\", got an array of 2");
    expectLineError(R"({"compose": {"a": )" + q + R"(, "b": {}}})", "compose.b: no rotation given");
    expectLineError(
        R"({"compose": {"a": )" + q + R"(, "b": [1, 0, 0, 0]}})",
        "compose.b: expected an object with one rotation such as {\"quat\": [1, 0, 0, 0]}, got an array of 4");
    expectLineError(R"({"compose": {"a": )" + q + R"(, "b": {"quat": [1, 0, 0, 0], "rotvec": [0, 0, 0]}}})",
                    "compose.b: more than one rotation given (quat and rotvec)");
    expectLineError(R"({"compose": {"a": )" + q + R"(, "b": {"to_seq": "XYZ"}}})", "compose.b: unknown key \"to_seq\"");
    expectLineError(R"({"compose": {"a": {"quat": [1, 0, "0", 0]}, "b": )" + q + "}}",
                    "compose.a.quat[2]: expected a number, got the string \"0\"");
    expectLineError(R"({"compose": {"a": {"euler": {"seq": "XYZ"}}, "b": )" + q + "}}",
                    "compose.a.euler: missing key \"deg\"");
    expectLineError(R"({"compose": {"a": {"quat": [1, 0, 0, 1e999]}, "b": )" + q + "}}",
                    "compose.a.quat[3]: 1e999 overflows a double");
    expectLineError(R"({"compose": {"a": )" + q + R"(, "b": )" + q + R"(}, "quat": [1, 0, 0, 0]})",
                    "a rotation and an operation given (quat and compose)");
    expectLineError(R"({"apply": 1, "interp": 2})", "more than one operation given (apply and interp)");
    expectLineError(R"({"apply": {"rotation": )" + q + R"(, "vector": [1, 2, 3]}, "to_seq": "XYZ"})",
                    "to_seq: only a conversion and compose answer with Euler angles; apply has none");
    expectLineError(R"({"apply": {"rotation": )" + q + R"(, "vector": [1, 2]}})",
                    "apply.vector: expected an array of 3 numbers, got an array of 2");
    expectLineError(R"({"apply": {"rotation": )" + q + "}}", "apply: missing key \"vector\"");
    expectLineError(R"({"interp": {"a": )" + q + R"(, "b": )" + q + "}}",
                    "interp: missing key \"t\"; expected an object with keys \"a\", \"b\" and \"t\", and optionally "
                    "\"shortest\"");
    expectLineError(R"({"interp": {"a": )" + q + R"(, "b": )" + q + R"(, "t": "0.5"}})",
                    "interp.t: expected a number, got the string \"0.5\"");
    expectLineError(R"({"interp": {"a": )" + q + R"(, "b": )" + q + R"(, "t": 0.5, "shortest": 0}})",
                    "interp.shortest: expected true or false, got number");
    expectLineError(R"({"interp": {"a": )" + q + R"(, "b": )" + q + R"(, "t": 0.5, "t": 1}})",
                    "interp: duplicate key \"t\"");
    expectLineError(R"({"colour": 1})",
                    "unknown key \"colour\"; expected one of euler, quat, matrix, axis_angle, "
                    "rotvec, from_tool, compose, apply, interp, and optionally to_seq and tools");
    expectLineError("{}",
                    "no rotation given; expected exactly one of euler, quat, matrix, axis_angle, rotvec, from_tool, "
                    "or an operation: compose, apply, interp");
}

// A bad operation is one error line, numbered, and the next line is answered.
TEST(OperationBatchLines, AnswersAndErrorsAreOneLineEach) {
    std::string out;
    EXPECT_TRUE(convertBatchLine(
        R"({"apply": {"rotation": {"axis_angle": {"axis": [0, 1, 0], "deg": 90}}, "vector": [1, 0, 0]}})", 4, out));
    EXPECT_FALSE(
        convertBatchLine(R"({"interp": {"a": {"quat": [1, 0, 0, 0]}, "b": {"quat": [1, 0, 0, 0]}, "t": 7}})", 5, out));
    ASSERT_EQ(std::count(out.begin(), out.end(), '\n'), 2);
    const Json answer = Json::parse(out.substr(0, out.find('\n')));
    EXPECT_NEAR(answer["matrix_times_vector"][2].get<double>(), -1.0, 1e-15);
    EXPECT_EQ(Json::parse(out.substr(out.find('\n') + 1))["error"], "line 5: interp.t: 7 is outside [0, 1]");
}

std::string textOf(const Request& request) {
    std::string text;
    EXPECT_TRUE(appendAnswer(request, AnswerForm::Text, text).ok());
    return text;
}

void expectInText(const std::string& text, const std::string& part) {
    EXPECT_NE(text.find(part), std::string::npos) << "\"" << text << "\" should contain \"" << part << "\"";
}

TEST(OperationText, ComposeShowsBothOrdersAndWhetherTheyCommute) {
    const std::string text = textOf(ComposeRequest{kNinetyAboutY, kMinusThirtyAboutX, {}});
    expectInText(text, "A (before then)          quaternion (0.707107, 0, 0.707107, 0)\n");
    expectInText(text, "\nA then B = qB·qA\nquaternion (w, x, y, z)  (0.683013, -0.183013, 0.683013, -0.183013)\n");
    expectInText(text, "\nB then A = qA·qB\nquaternion (w, x, y, z)  (0.683013, -0.183013, 0.683013, 0.183013)\n");
    expectInText(text, "the two orders           42.1812° apart: the order matters, rotations do not commute\n");
    expectInText(textOf(ComposeRequest{kYaw170, kYawMinus169, {}}), "0° apart: the same rotation; these two commute");
}

TEST(OperationText, ApplyShowsBothProducts) {
    const std::string text = textOf(ApplyRequest{kNinetyAboutY, {1, 0, 0}});
    expectInText(text, "R (rows)                 [          0          0          1 ]\n");
    expectInText(text, "\nR·v                      (0, 0, -1)\n");
    expectInText(text, "\nq·(0, v)·q⁻¹             (0, 0, 0, -1)   w = 0, (x, y, z) = v rotated\n");
    expectInText(textOf(ApplyRequest{EulerInput{"XYZ", {10, 20, 30}}, {1, 2, 3}}), "they agree               within ");
}

TEST(OperationText, InterpSaysWhichArcAndWhy) {
    const std::string shorter = textOf(InterpRequest{kYaw170, kYawMinus169, 0.5, true});
    expectInText(shorter, "< 0: qB is negated to take the shorter arc (−qB is the same rotation)\n");
    expectInText(shorter, "arcs from A to B         shorter 21°, longer 339°: this path turns 21°\n");
    expectInText(shorter, "t·(−qB), not normalised");
    expectInText(shorter, "SLERP                    (-0.00436331, 0, 0, 0.99999)   turned 10.5° of 21°\n");
    const std::string longer = textOf(InterpRequest{kYaw170, kYawMinus169, 0.5, false});
    expectInText(longer, "< 0: qB is kept as given (--no-shortest), so the path takes the longer arc\n");
    expectInText(longer, "this path turns 339°\n");
    expectInText(longer, "turned 169.5° of 339°\n");
    const std::string near = textOf(InterpRequest{kYaw170, AxisAngleInput{{0, 0, 1}, 150}, 0.5, false});
    expectInText(near,
                 "≥ 0: qB is already at the end of the shorter arc; nothing is negated (--no-shortest changes "
                 "nothing)\n");
}

}  // namespace
}  // namespace gimbal
