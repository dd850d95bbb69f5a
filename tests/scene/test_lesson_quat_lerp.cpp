// The quaternion-LERP lesson's numbers (scene/lesson_quat_lerp.cpp): q_t
// between the path's keyframes as typed or along the shorter arc, its length
// and the angles turned, and what the two views are drawn with.

#include "core/angles.h"
#include "core/euler.h"
#include "scene/frame.h"
#include "scene/scene_json.h"

#include <gtest/gtest.h>

#include <cmath>

namespace gimbal {
namespace {

// Yaw 170° and −169° about z: 21° apart, with dot(q0, q1) < 0 as typed.
Scene lerpScene(double t, bool shorterArc) {
    Scene scene;
    scene.path.keyADeg = {0.0, 0.0, 170.0};
    scene.path.keyBDeg = {0.0, 0.0, -169.0};
    scene.lesson.kind = LessonKind::QuatLerp;
    scene.lesson.lerpT = t;
    scene.lesson.lerpShorterArc = shorterArc;
    return scene;
}

double bodyScale(const DrawItem& item) { return glm::length(glm::vec3(item.transform[0])); }

TEST(QuatLerpLesson, TheKeyframesAsTypedGoTheLongWayAndTheToggleTakesTheShortOne) {
    const QuatLerpLesson asTyped = describeLesson(lerpScene(0.5, false)).quatLerp;
    EXPECT_LT(asTyped.dot, 0.0);
    EXPECT_NEAR(asTyped.wholeDeg, 339.0, 1e-9);
    // At t = 0.5 the chord's midpoint: cos(Ω/2) for the 4D angle Ω = 169.5°.
    EXPECT_NEAR(asTyped.norm, std::cos(degToRad(169.5) / 2.0), 1e-12);
    EXPECT_NEAR(asTyped.lerpTurnedDeg, 169.5, 1e-9) << "half way, by symmetry";
    const QuatLerpLesson shorter = describeLesson(lerpScene(0.5, true)).quatLerp;
    EXPECT_NEAR(shorter.wholeDeg, 21.0, 1e-9);
    EXPECT_NEAR(shorter.wholeDeg, 360.0 - asTyped.wholeDeg, 1e-9);
    EXPECT_NEAR(shorter.norm, std::cos(degToRad(10.5) / 2.0), 1e-12);
    EXPECT_EQ(shorter.target, -shorter.q1);
}

TEST(QuatLerpLesson, ThePlotHasSlerpLinearAndTheLengthBelowOneBetweenTheEnds) {
    const QuatLerpLesson lesson = describeLesson(lerpScene(0.25, false)).quatLerp;
    ASSERT_EQ(lesson.samples.size(), static_cast<std::size_t>(kQuatLerpPlotSamples));
    EXPECT_NEAR(lesson.samples.front().norm, 1.0, 1e-15);
    EXPECT_NEAR(lesson.samples.back().norm, 1.0, 1e-15);
    for (const QuatLerpSample& sample : lesson.samples) {
        EXPECT_NEAR(sample.slerpTurnedDeg, sample.t * 339.0, 1e-9);
        if (sample.t > 0.0 && sample.t < 1.0) {
            EXPECT_LT(sample.norm, 1.0) << "t = " << sample.t;
        }
    }
    EXPECT_NEAR(lesson.lerpTurnedDeg, lesson.samples[25].lerpTurnedDeg, 1e-12);
}

// The right sword by q·p·q*: R of the direction scaled by ‖q_t‖²; the ghost
// by q·p·q⁻¹, full size; the left view's rotation is SLERP's at the same t.
TEST(QuatLerpLesson, TheRightSwordShrinksByTheLengthSquaredAndItsGhostDoesNot) {
    const Scene scene = lerpScene(0.25, false);
    const FrameDescription frame = describeFrame(scene, FrameOptions{});
    const QuatLerpLesson& lesson = frame.lesson.quatLerp;
    int bodies = 0;
    bool ghost = false;
    for (const DrawItem& item : frame.quat.items) {
        if (item.mesh != MeshKind::Body) continue;
        ++bodies;
        if (item.color.a < 1.0f) {
            ghost = true;
            EXPECT_NEAR(bodyScale(item), 1.0, 1e-6);
        } else {
            EXPECT_NEAR(bodyScale(item), lesson.norm * lesson.norm, 1e-6);
        }
    }
    EXPECT_EQ(bodies, 2);
    EXPECT_TRUE(ghost);
    const Quat slerpQ = quatFromAxisAngle({0.0, 0.0, 1.0}, degToRad(170.0 - 0.25 * 339.0));
    EXPECT_LT(glm::length(frame.euler.bodyRotation * glm::dvec3(1, 0, 0) - quatToMatrix(slerpQ) * glm::dvec3(1, 0, 0)),
              1e-12);
    EXPECT_TRUE(frame.euler.items.empty()) << "the left view holds the formulas and the plot";
    EXPECT_TRUE(lessonOwnsViews(scene));
}

TEST(QuatLerpLesson, TheFieldsRoundTrip) {
    const Scene scene = lerpScene(0.75, true);
    const auto load = parseScene(sceneToJson(scene), "s.json");
    ASSERT_TRUE(load.ok()) << load.error();
    EXPECT_EQ(load.value().scene.lesson.kind, LessonKind::QuatLerp);
    EXPECT_EQ(load.value().scene.lesson.lerpT, 0.75);
    EXPECT_TRUE(load.value().scene.lesson.lerpShorterArc);
}

}  // namespace
}  // namespace gimbal
