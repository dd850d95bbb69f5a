// scene_edit: slider movements on both sides, shown from the numbers: at the
// lock α and γ turn the left sword about one world axis, while the right one
// turns about the axis each slider names; sync, reset, sequence changes,
// camera orbit and zoom, and the history of extracted angles with its jumps.

#include "scene/scene_edit.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/angles.h"
#include "core/axis_angle.h"
#include "scene/frame.h"

namespace gimbal {
namespace {

constexpr double kTight = 1e-12;

// The world-frame turn that takes `before` to `after`: R_after·R_beforeᵀ.
AxisAngle turnBetween(const glm::dmat3& before, const glm::dmat3& after) {
    return toAxisAngle(matrixToQuat(after * glm::transpose(before)));
}

glm::dmat3 leftRotation(const Scene& scene) { return eulerViewRotation(scene); }
glm::dmat3 rightRotation(const Scene& scene) { return quatToMatrix(scene.quatState); }

struct Turns {
    AxisAngle leftAlpha, leftGamma, rightAlpha, rightGamma;
};

// From `start`, α by +δ and (separately, from the same start) γ by +δ.
Turns turnsOfAlphaAndGamma(const Scene& start, double deltaDeg) {
    Turns t;
    Scene a = start;
    moveSlider(a, 0, a.eulerDeg.x + deltaDeg);
    t.leftAlpha = turnBetween(leftRotation(start), leftRotation(a));
    t.rightAlpha = turnBetween(rightRotation(start), rightRotation(a));
    Scene g = start;
    moveSlider(g, 2, g.eulerDeg.z + deltaDeg);
    t.leftGamma = turnBetween(leftRotation(start), leftRotation(g));
    t.rightGamma = turnBetween(rightRotation(start), rightRotation(g));
    return t;
}

Scene sceneAt(const char* sequence, glm::dvec3 anglesDeg) {
    Scene scene;
    scene.sequence = *EulerSeq::parse(sequence);
    scene.eulerDeg = anglesDeg;
    syncQuatToEuler(scene);
    return scene;
}

void expectAxis(const glm::dvec3& actual, const glm::dvec3& expected, const char* what) {
    EXPECT_NEAR(actual.x, expected.x, 1e-9) << what;
    EXPECT_NEAR(actual.y, expected.y, 1e-9) << what;
    EXPECT_NEAR(actual.z, expected.z, 1e-9) << what;
}

TEST(MoveSlider, SetsTheAngleAndTurnsTheQuaternionAboutTheWorldAxis) {
    Scene scene = sceneAt("XYZ", {20, 35, 30});
    const Quat before = scene.quatState;
    moveSlider(scene, 1, 50.0);
    EXPECT_EQ(scene.eulerDeg, glm::dvec3(20, 50, 30));
    // World axes, the lecture's "q0 then q1" = q1·q0: the step is on the left.
    const Quat expected = quatAbout(Axis::Y, degToRad(15.0)) * before;
    EXPECT_NEAR(std::abs(glm::dot(scene.quatState, expected)), 1.0, kTight);
}

TEST(MoveSlider, BodyAxesComposeOnTheRight) {
    Scene scene = sceneAt("ZXZ", {10, 40, -20});
    scene.sliderAxes = SliderAxes::Body;
    const Quat before = scene.quatState;
    moveSlider(scene, 2, -5.0);
    const Quat expected = before * quatAbout(Axis::Z, degToRad(15.0));
    EXPECT_NEAR(std::abs(glm::dot(scene.quatState, expected)), 1.0, kTight);
}

TEST(MoveSlider, UsesTheSlidersOwnAxisLetter) {
    // ZXZ: α and γ are about z, β about x.
    Scene scene;
    scene.sequence = *EulerSeq::parse("ZXZ");
    moveSlider(scene, 1, 30.0);
    const AxisAngle turn = toAxisAngle(scene.quatState);
    expectAxis(turn.axis, {1, 0, 0}, "β of ZXZ");
    EXPECT_NEAR(radToDeg(turn.angleRad), 30.0, 1e-9);
}

TEST(MoveSlider, NoChangeLeavesTheQuaternionBitForBit) {
    Scene scene = sceneAt("XYZ", {20, 90, 30});
    const Quat before = scene.quatState;
    moveSlider(scene, 0, 20.0);
    EXPECT_EQ(scene.quatState, before);
}

TEST(MoveSlider, StaysUnitOverManySmallMovements) {
    Scene scene;
    for (int i = 0; i < 20000; ++i) moveSlider(scene, i % 3, scene.eulerDeg[i % 3] + (i % 2 == 0 ? 0.37 : -0.21));
    EXPECT_NEAR(norm(scene.quatState), 1.0, 1e-14);
}

// The lecture's point, from the numbers.
TEST(AtTheLock, AlphaAndGammaTurnTheLeftSwordAboutOneWorldAxisButTheRightOneAboutTwo) {
    const Scene lock = sceneAt("XYZ", {20, 90, 30});
    const Turns t = turnsOfAlphaAndGamma(lock, 10.0);
    // Left: both about world x (the outer ring's axis, along which the inner
    // ring's axis now lies), by the full 10°.
    expectAxis(t.leftAlpha.axis, {1, 0, 0}, "left α");
    expectAxis(t.leftGamma.axis, {1, 0, 0}, "left γ");
    EXPECT_NEAR(radToDeg(t.leftAlpha.angleRad), 10.0, 1e-9);
    EXPECT_NEAR(radToDeg(t.leftGamma.angleRad), 10.0, 1e-9);
    // Right: α about world x, γ about world z, as the sliders say.
    expectAxis(t.rightAlpha.axis, {1, 0, 0}, "right α");
    expectAxis(t.rightGamma.axis, {0, 0, 1}, "right γ");
    EXPECT_NEAR(glm::dot(t.rightAlpha.axis, t.rightGamma.axis), 0.0, 1e-9);
}

TEST(AtTheLock, FromRestBetaThenGammaPartsTheTwoSides) {
    // lock_sides_differ.json: β raised to 90° from rest, then γ to 30°.
    Scene scene;
    moveSlider(scene, 1, 90.0);
    moveSlider(scene, 2, 30.0);
    const Quat expected = Quat(0.6830127018922194, -0.1830127018922193, 0.6830127018922193, 0.18301270189221933);
    EXPECT_NEAR(std::abs(glm::dot(scene.quatState, expected)), 1.0, 1e-12);
    EXPECT_GT(angleBetween(scene.quatState, eulerToQuat(scene.sequence, glm::dvec3(0, kPi / 2, kPi / 6))), 0.5);
}

TEST(AtTheLock, ExtrinsicSequencesLockToo) {
    // xyz at β = 90°: α and γ turn about the same line, in opposite senses.
    const Turns t = turnsOfAlphaAndGamma(sceneAt("xyz", {20, 90, 30}), 10.0);
    EXPECT_NEAR(std::abs(glm::dot(t.leftAlpha.axis, t.leftGamma.axis)), 1.0, 1e-9);
    EXPECT_NEAR(glm::dot(t.leftAlpha.axis, t.leftGamma.axis), -1.0, 1e-9);
    expectAxis(t.rightAlpha.axis, {1, 0, 0}, "right α");
    expectAxis(t.rightGamma.axis, {0, 0, 1}, "right γ");
}

TEST(AtTheLock, ProperSequencesLockAtZero) {
    const Turns t = turnsOfAlphaAndGamma(sceneAt("ZXZ", {30, 0, 40}), 10.0);
    expectAxis(t.leftAlpha.axis, {0, 0, 1}, "left α");
    expectAxis(t.leftGamma.axis, {0, 0, 1}, "left γ");
    // On the right both sliders name z as well: the lock of ZXZ is not about
    // the quaternion side, whose turns are simply about z for α and γ.
    expectAxis(t.rightAlpha.axis, {0, 0, 1}, "right α");
}

TEST(AwayFromTheLock, AlphaAndGammaTurnTheLeftSwordDifferently) {
    const Turns t = turnsOfAlphaAndGamma(sceneAt("XYZ", {30, 35, 45}), 10.0);
    EXPECT_LT(std::abs(glm::dot(t.leftAlpha.axis, t.leftGamma.axis)), 0.9);
}

TEST(Sync, TheQuaternionTakesTheEulerOrientationCanonically) {
    Scene scene;
    scene.eulerDeg = {170, -80, 150};
    scene.quatState = Quat(0, 1, 0, 0);
    syncQuatToEuler(scene);
    const Quat expected = eulerToQuat(scene.sequence, glm::dvec3(degToRad(170), degToRad(-80), degToRad(150)));
    EXPECT_NEAR(std::abs(glm::dot(scene.quatState, expected)), 1.0, kTight);
    EXPECT_GE(scene.quatState.w, 0.0);
}

TEST(Reset, BothSidesToTheIdentityAndTheRestStays) {
    Scene scene = sceneAt("zyx", {10, 20, 30});
    scene.camera.yawDeg = 80;
    resetOrientation(scene);
    EXPECT_EQ(scene.eulerDeg, glm::dvec3(0.0));
    EXPECT_EQ(scene.quatState, Quat(1, 0, 0, 0));
    EXPECT_EQ(scene.sequence.name(), "zyx");
    EXPECT_EQ(scene.camera.yawDeg, 80);
}

TEST(Sequence, KeepsTheAnglesAndClampsBetaIntoTheNewRange) {
    Scene scene = sceneAt("XYZ", {20, -30, 30});
    const Quat q = scene.quatState;
    setSequence(scene, *EulerSeq::parse("ZXZ"));
    EXPECT_EQ(scene.eulerDeg, glm::dvec3(20, 0, 30));
    EXPECT_EQ(scene.quatState, q);
    setSequence(scene, *EulerSeq::parse("yxz"));
    EXPECT_EQ(scene.eulerDeg, glm::dvec3(20, 0, 30));
}

TEST(Sequence, SliderRangesEndAtTheLocks) {
    const SliderRange tb = sliderRange(*EulerSeq::parse("XYZ"), 1);
    EXPECT_EQ(tb.minDeg, -90.0);
    EXPECT_EQ(tb.maxDeg, 90.0);
    const SliderRange proper = sliderRange(*EulerSeq::parse("zxz"), 1);
    EXPECT_EQ(proper.minDeg, 0.0);
    EXPECT_EQ(proper.maxDeg, 180.0);
    for (int slider : {0, 2}) {
        EXPECT_EQ(sliderRange(*EulerSeq::parse("ZYZ"), slider).minDeg, -180.0);
        EXPECT_EQ(sliderRange(*EulerSeq::parse("ZYZ"), slider).maxDeg, 180.0);
    }
}

TEST(Camera, OrbitFollowsTheDragAndKeepsPitchInRange) {
    Camera camera;
    orbitCamera(camera, 100.0, -20.0);
    EXPECT_NEAR(camera.yawDeg, 35.0 - 100.0 * kOrbitDegPerPixel, 1e-12);
    EXPECT_NEAR(camera.pitchDeg, 25.0 - 20.0 * kOrbitDegPerPixel, 1e-12);
    orbitCamera(camera, 0.0, 10000.0);
    EXPECT_EQ(camera.pitchDeg, 89.0);
    orbitCamera(camera, 0.0, -10000.0);
    EXPECT_EQ(camera.pitchDeg, -89.0);
    orbitCamera(camera, 1e6, 0.0);
    EXPECT_LE(std::abs(camera.yawDeg), 180.0);
}

TEST(Camera, ZoomStaysWithinItsLimits) {
    Camera camera;
    zoomCamera(camera, 1.0);
    EXPECT_NEAR(camera.distance, 8.0 * kZoomFactorPerStep, 1e-12);
    zoomCamera(camera, 100.0);
    EXPECT_EQ(camera.distance, kMinZoomDistance);
    zoomCamera(camera, -1000.0);
    EXPECT_EQ(camera.distance, kMaxZoomDistance);
}

TEST(Camera, ZoomNeverJumpsAStartOutsideTheLimits) {
    Camera camera;
    camera.distance = 500.0;  // allowed by the scene format
    zoomCamera(camera, -1.0);
    EXPECT_EQ(camera.distance, 500.0);
    zoomCamera(camera, 1.0);
    EXPECT_NEAR(camera.distance, 450.0, 1e-9);
    camera.distance = 1.0;
    zoomCamera(camera, 1.0);
    EXPECT_EQ(camera.distance, 1.0);
    zoomCamera(camera, -1.0);
    EXPECT_NEAR(camera.distance, 1.0 / kZoomFactorPerStep, 1e-12);
}

TEST(History, WrapsAngleDifferences) {
    EXPECT_NEAR(largestAngleChangeDeg({179, 0, 0}, {-179, 0, 0}), 2.0, 1e-12);
    EXPECT_NEAR(largestAngleChangeDeg({0, 10, 0}, {0, 0, 95}), 95.0, 1e-12);
}

TEST(History, RecordsOnlyChanges) {
    AngleHistory history;
    const EulerSeq xyz;
    history.record(xyz, Quat(1, 0, 0, 0));
    history.record(xyz, Quat(1, 0, 0, 0));
    EXPECT_EQ(history.size(), 1u);
    history.record(xyz, quatAbout(Axis::X, 0.1));
    ASSERT_EQ(history.size(), 2u);
    EXPECT_NEAR(history.latest().anglesDeg.x, radToDeg(0.1), 1e-9);
    EXPECT_NEAR(history.latest().turnDeg, radToDeg(0.1), 1e-9);
    EXPECT_FALSE(history.latest().jump);
}

TEST(History, KeepsTheNewestSamplesInOrder) {
    AngleHistory history;
    const EulerSeq xyz;
    for (std::size_t i = 0; i < AngleHistory::kCapacity + 10; ++i)
        history.record(xyz, quatAbout(Axis::Z, degToRad(0.5 * static_cast<double>(i))));
    ASSERT_EQ(history.size(), AngleHistory::kCapacity);
    EXPECT_NEAR(history.at(0).anglesDeg.z, 5.0, 1e-9);
    EXPECT_NEAR(history.latest().anglesDeg.z, 0.5 * (AngleHistory::kCapacity + 9), 1e-9);
}

TEST(History, ANewSequenceStartsAfresh) {
    AngleHistory history;
    history.record(EulerSeq(), quatAbout(Axis::X, 0.2));
    history.record(EulerSeq(), quatAbout(Axis::X, 0.3));
    history.record(*EulerSeq::parse("ZXZ"), quatAbout(Axis::X, 0.3));
    EXPECT_EQ(history.size(), 1u);
}

TEST(History, PassingNearTheLockIsAJump) {
    // The right sword at β = 90° (from rest), then γ turns it 10° about world
    // z: the extracted XYZ angles leap from (0, 90, 0) to (−90, 80, 90).
    Scene scene;
    AngleHistory history;
    history.record(scene.sequence, scene.quatState);
    moveSlider(scene, 1, 90.0);
    EXPECT_FALSE(history.record(scene.sequence, scene.quatState));  // an honest 90° turn
    moveSlider(scene, 2, 10.0);
    EXPECT_TRUE(history.record(scene.sequence, scene.quatState));
    EXPECT_NEAR(history.latest().turnDeg, 10.0, 1e-9);
    EXPECT_NEAR(history.latest().angleStepDeg, 90.0, 1e-6);
    EXPECT_NEAR(history.latest().anglesDeg.y, 80.0, 1e-9);
}

TEST(History, SmallTurnsFarFromTheLockAreNoJumps) {
    Scene scene = sceneAt("XYZ", {30, 35, 45});
    AngleHistory history;
    history.record(scene.sequence, scene.quatState);
    for (int i = 0; i < 30; ++i) {
        moveSlider(scene, i % 3, scene.eulerDeg[i % 3] + 2.0);
        EXPECT_FALSE(history.record(scene.sequence, scene.quatState)) << "movement " << i;
    }
}

}  // namespace
}  // namespace gimbal
