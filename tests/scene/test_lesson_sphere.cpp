// The quaternion-sphere lesson's numbers (scene/lesson_sphere.cpp): which q
// the ball shows and where, −q, the paths between the keyframes, the turn's
// circle, the trail cut where it runs through the pole, and which views the
// lesson owns.

#include "core/angles.h"
#include "core/basic_rotations.h"
#include "core/stereographic.h"
#include "scene/frame.h"
#include "scene/scene_edit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace gimbal {
namespace {

Scene sphereScene() {
    Scene scene;
    scene.lesson.kind = LessonKind::QuaternionSphere;
    return scene;
}

const SphereCurve* curveOf(const SphereLesson& sphere, SphereCurveKind kind) {
    for (const SphereCurve& curve : sphere.curves)
        if (curve.kind == kind) return &curve;
    return nullptr;
}

double near(const glm::dvec3& a, const glm::dvec3& b) { return glm::length(a - b); }

// The right view's q as the slider movements composed it, with its sign:
// its point and −q's, on one line through the centre at r and 1 / r.
TEST(QuaternionSphere, TheBallShowsTheComposedQWithItsSignAndMinusQInvertedThroughTheCentre) {
    Scene scene = sphereScene();
    scene.quatState = Quat(-0.5, 0.5, 0.5, 0.5);  // w < 0: a turn of 240°, outside the unit ball from −1
    EXPECT_FALSE(lessonOwnsViews(scene));
    const SphereLesson sphere = describeLesson(scene).sphere;
    ASSERT_TRUE(sphere.hasQ);
    EXPECT_EQ(sphere.q, scene.quatState);
    ASSERT_TRUE(sphere.at && sphere.antipodeAt);
    EXPECT_LT(near(*sphere.at, glm::dvec3(1.0)), 1e-15) << "v / (1 + w)";
    EXPECT_LT(near(*sphere.antipodeAt, -*sphere.at / glm::dot(*sphere.at, *sphere.at)), 1e-15);
    EXPECT_NEAR(sphere.thetaDeg, 240.0, 1e-12);
    // The right view is the quaternion side's, as in any step.
    EXPECT_LT(glm::length(glm::dvec3(quatViewRotation(scene) * glm::dvec3(1, 0, 0)) -
                          quatToMatrix(scene.quatState) * glm::dvec3(1, 0, 0)),
              1e-15);
    const FrameDescription frame = describeFrame(scene, FrameOptions{});
    EXPECT_TRUE(frame.quat.items.empty()) << "the ball takes the right view";
    EXPECT_EQ(frame.lesson.area, frame.quat.area);
    ASSERT_GE(frame.quat.readout.size(), 6u);
    EXPECT_EQ(frame.quat.readout[0], "w  -0.500");
    EXPECT_EQ(frame.quat.readout[4], "θ 240.0°");
    EXPECT_EQ(frame.quat.readout[5], "r 1.732");
}

// Along the path the ball draws all four interpolations from A to B, each
// path's point at t, the keyframes, and where Euler-LERP crosses β = 90°;
// its q is the right view's interpolation at t.
TEST(QuaternionSphere, AlongThePathTheFourPathsRunFromAToBAndEulerLerpCrossesTheLock) {
    Scene scene = sphereScene();
    scene.path.enabled = true;
    scene.path.keyADeg = {60.0, -45.0, -90.0};
    scene.path.keyBDeg = {30.0, 135.0, 90.0};
    scene.path.t = 0.25;
    const SphereLesson sphere = describeLesson(scene).sphere;
    const glm::dvec3 a = degToRad(scene.path.keyADeg);
    const glm::dvec3 b = degToRad(scene.path.keyBDeg);
    const glm::dvec3 pa = *stereographic(eulerToQuat(scene.sequence, a), SpherePole::MinusOne);
    const glm::dvec3 pb = *stereographic(eulerToQuat(scene.sequence, b), SpherePole::MinusOne);
    for (SphereCurveKind kind :
         {SphereCurveKind::EulerLerp, SphereCurveKind::QuatLerp, SphereCurveKind::Nlerp, SphereCurveKind::Slerp}) {
        const SphereCurve* curve = curveOf(sphere, kind);
        ASSERT_NE(curve, nullptr);
        ASSERT_EQ(curve->runs.size(), 1u) << "inside the ball: one run";
        EXPECT_LT(near(curve->runs.front().front(), pa), 1e-12);
        EXPECT_LT(near(curve->runs.front().back(), pb), 1e-12);
    }
    EXPECT_EQ(curveOf(sphere, SphereCurveKind::Trail), nullptr) << "no trail while the path drives";
    const Quat slerpAtT = spherePathAt(SpherePath::Slerp, scene.sequence, a, b, 0.25);
    EXPECT_LT(glm::length(sphere.q - slerpAtT), 1e-15);
    const auto marks = [&](SphereMarkKind kind) {
        return std::count_if(sphere.marks.begin(), sphere.marks.end(),
                             [&](const SphereMark& m) { return m.kind == kind; });
    };
    EXPECT_EQ(marks(SphereMarkKind::AtT), 4);
    EXPECT_EQ(marks(SphereMarkKind::Keyframe), 2);
    ASSERT_EQ(marks(SphereMarkKind::Lock), 1);
    const auto lock = std::find_if(sphere.marks.begin(), sphere.marks.end(),
                                   [](const SphereMark& m) { return m.kind == SphereMarkKind::Lock; });
    EXPECT_EQ(lock->label, "β = 90°");
    // β runs from −45° to 135°: 90° at t = 0.75.
    const Quat atLock = eulerToQuat(scene.sequence, degToRad(eulerLerp(scene.path.keyADeg, scene.path.keyBDeg, 0.75)));
    EXPECT_LT(near(lock->at, *stereographic(atLock, SpherePole::MinusOne)), 1e-12);
    // Matrix LERP has no quaternion to show.
    scene.path.interpolation = PathInterpolation::MatrixLerp;
    EXPECT_FALSE(describeLesson(scene).sphere.hasQ);
}

// A turn by θ owns the views: both swords turn by it (the gimbal by the
// sequence's angle of that axis), the ball shows its whole great circle and
// the arc swept so far, and θ + 360° is −q.
TEST(QuaternionSphere, ATurnOwnsBothViewsAndWalksItsGreatCircleOnceIn720Degrees) {
    Scene scene = sphereScene();
    scene.lesson.sphereSource = SphereSource::Turn;
    scene.lesson.sphereAxis = Axis::Z;
    scene.lesson.spherePole = SpherePole::MinusI;
    scene.lesson.angleDeg = 480.0;
    EXPECT_TRUE(lessonOwnsViews(scene));
    const FrameDescription frame = describeFrame(scene, FrameOptions{});
    const glm::dmat3 turn = rotZ(degToRad(480.0));
    for (const glm::dmat3& view : {frame.euler.bodyRotation, frame.quat.bodyRotation})
        for (int c = 0; c < 3; ++c) EXPECT_LT(glm::length(view[c] - turn[c]), 1e-12);
    EXPECT_EQ(lessonEulerPose(scene)->eulerDeg, glm::dvec3(0.0, 0.0, 480.0));
    const SphereLesson& sphere = frame.lesson.sphere;
    EXPECT_NEAR(sphere.q.w, std::cos(degToRad(240.0)), 1e-15);
    EXPECT_NEAR(sphere.q.z, std::sin(degToRad(240.0)), 1e-15);
    // From −i the turns about z are the unit circle of the (1, k) plane.
    const SphereCurve* circle = curveOf(sphere, SphereCurveKind::Circle);
    ASSERT_NE(circle, nullptr);
    ASSERT_EQ(circle->runs.size(), 1u);
    for (const glm::dvec3& p : circle->runs.front()) {
        EXPECT_NEAR(glm::length(p), 1.0, 1e-12);
        EXPECT_NEAR(p.y, 0.0, 1e-15);
    }
    EXPECT_LT(near(circle->runs.front().front(), circle->runs.front().back()), 1e-12) << "closed after 720°";
    const SphereCurve* swept = curveOf(sphere, SphereCurveKind::Trail);
    ASSERT_NE(swept, nullptr);
    EXPECT_LT(near(swept->runs.front().back(), *sphere.at), 1e-12);
    EXPECT_LT(near(*sphere.antipodeAt, -*sphere.at), 1e-15) << "q and −q at the ends of a diameter";
    EXPECT_EQ(sphere.axisNames[0], std::string("1"));
    // The views' turn is the same rotation at θ and θ + 360°, but not q.
    scene.lesson.angleDeg = 120.0;
    const SphereLesson first = describeLesson(scene).sphere;
    EXPECT_LT(glm::length(first.q + sphere.q), 1e-15);
    // A sequence without the axis (ZXZ has no y) shows the turn in XYZ.
    scene.sequence = *EulerSeq::parse("ZXZ");
    scene.lesson.sphereAxis = Axis::Y;
    EXPECT_EQ(lessonEulerPose(scene)->sequence, EulerSeq());
    EXPECT_EQ(lessonEulerPose(scene)->eulerDeg, glm::dvec3(0.0, 120.0, 0.0));
}

// From −1 a turn through 360° passes the pole: its circle is a line through
// the centre, cut where it runs off to infinity, never joined across.
TEST(QuaternionSphere, ACurveThroughThePoleIsCutThereAndNeverJoinedAcrossTheBall) {
    Scene scene = sphereScene();
    scene.lesson.sphereSource = SphereSource::Turn;
    scene.lesson.angleDeg = 700.0;
    const SphereLesson sphere = describeLesson(scene).sphere;
    const SphereCurve* circle = curveOf(sphere, SphereCurveKind::Circle);
    ASSERT_NE(circle, nullptr);
    EXPECT_EQ(circle->runs.size(), 2u);
    for (const auto& run : circle->runs) {
        for (std::size_t k = 0; k < run.size(); ++k) {
            EXPECT_LE(glm::length(run[k]), kSphereFarRadius);
            EXPECT_LT(std::hypot(run[k].x, run[k].y), 1e-12) << "on the z axis";
            // A join across the pole would step from one far end to the other.
            if (k > 0) {
                EXPECT_LT(near(run[k], run[k - 1]), kSphereFarRadius) << "a step across the ball";
            }
        }
    }
}

// The trail keeps the composed q's movements, with their sign, and its
// pieces follow each movement's great arc.
TEST(QuaternionSphere, TheTrailRecordsEachSliderMovementWhereTheRightViewShowsTheComposedQ) {
    Scene scene = sphereScene();
    const Quat before = scene.quatState;
    moveSlider(scene, 2, 90.0);
    recordSphereTrail(scene, before);
    ASSERT_EQ(scene.lesson.sphereTrail.size(), 2u);
    const SphereLesson sphere = describeLesson(scene).sphere;
    const SphereCurve* trail = curveOf(sphere, SphereCurveKind::Trail);
    ASSERT_NE(trail, nullptr);
    // 90° about z: 45° of S³, drawn in steps of at most 1° along tan(φ/4)·z.
    EXPECT_GE(trail->runs.front().size(), 46u);
    for (const glm::dvec3& p : trail->runs.front()) EXPECT_LT(std::hypot(p.x, p.y), 1e-15);
    // Not where the path or a turn drives the views.
    scene.path.enabled = true;
    const Quat now = scene.quatState;
    moveSlider(scene, 2, 100.0);
    recordSphereTrail(scene, now);
    EXPECT_EQ(scene.lesson.sphereTrail.size(), 2u);
}

}  // namespace
}  // namespace gimbal
