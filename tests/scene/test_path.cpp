// Paths between two keyframes (scene/path.h): the two views' ends, the
// angular speed, the angle travelled against the geodesic, and the trail
// the frame description draws.
#include "scene/frame.h"
#include "scene/path.h"
#include "scene/scene_edit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace gimbal {
namespace {

Scene pathScene(glm::dvec3 a, glm::dvec3 b, PathInterpolation interpolation) {
    Scene scene;
    scene.path.enabled = true;
    scene.path.keyADeg = a;
    scene.path.keyBDeg = b;
    scene.path.interpolation = interpolation;
    return scene;
}

void expectNear(const glm::dvec3& a, const glm::dvec3& b, double tolerance) {
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
    EXPECT_NEAR(a.z, b.z, tolerance);
}

TEST(Path, BothViewsStartAtAAndEndAtB) {
    for (PathInterpolation interpolation : {PathInterpolation::Slerp, PathInterpolation::Nlerp,
                                            PathInterpolation::QuatLerp, PathInterpolation::MatrixLerp}) {
        const Scene scene = pathScene({10, 20, 30}, {90, 45, 90}, interpolation);
        const std::vector<PathSample> samples = samplePath(scene, 9);
        ASSERT_EQ(samples.size(), 9u);
        EXPECT_EQ(samples.front().t, 0.0);
        EXPECT_EQ(samples.back().t, 1.0);
        expectNear(samples.front().eulerTip, samples.front().rightTip, 1e-12);
        expectNear(samples.back().eulerTip, samples.back().rightTip, 1e-12);
    }
}

TEST(Path, SlerpTurnsAtConstantSpeedAlongTheGeodesic) {
    const Scene scene = pathScene({0, 0, 0}, {90, 45, 90}, PathInterpolation::Slerp);
    const PathTotals totals = measurePath(scene);
    EXPECT_NEAR(totals.rightTravelledDeg, totals.geodesicDeg, 1e-6);
    for (const PathSample& sample : samplePath(scene, 17)) EXPECT_NEAR(sample.rightSpeedDeg, totals.geodesicDeg, 1e-3);
}

TEST(Path, EulerLerpTravelsFurtherThanTheGeodesic) {
    // The lecture's comparison: interpolating each angle on its own wanders.
    const Scene scene = pathScene({0, 0, 0}, {90, 45, 90}, PathInterpolation::Slerp);
    const PathTotals totals = measurePath(scene);
    EXPECT_GT(totals.eulerTravelledDeg, totals.geodesicDeg + 5.0);
    // Its speed is not constant either.
    double slowest = 1e9;
    double fastest = 0.0;
    for (const PathSample& sample : samplePath(scene, 33)) {
        slowest = std::min(slowest, sample.eulerSpeedDeg);
        fastest = std::max(fastest, sample.eulerSpeedDeg);
    }
    EXPECT_GT(fastest - slowest, 10.0);
}

TEST(Path, OneAxisEulerLerpIsTheGeodesic) {
    // About one axis alone the angles and the rotation move together.
    const Scene scene = pathScene({0, 0, 0}, {0, 0, 120}, PathInterpolation::Slerp);
    const PathTotals totals = measurePath(scene);
    EXPECT_NEAR(totals.geodesicDeg, 120.0, 1e-9);
    EXPECT_NEAR(totals.eulerTravelledDeg, 120.0, 1e-6);
}

TEST(Path, NlerpIsFastestHalfway) {
    const Scene scene = pathScene({0, 0, 0}, {0, 0, 150}, PathInterpolation::Nlerp);
    const std::vector<PathSample> samples = samplePath(scene, 3);
    EXPECT_GT(samples[1].rightSpeedDeg, 1.2 * samples[0].rightSpeedDeg);
    // Same arc, so the same angle in total.
    EXPECT_NEAR(measurePath(scene).rightTravelledDeg, 150.0, 1e-6);
}

TEST(Path, MatrixLerpShrinksTheTipInsideTheSphere) {
    // The lecture's counter-example: halfway to 90° about z, x shrinks to √0.5.
    const Scene scene = pathScene({0, 0, 0}, {0, 0, 90}, PathInterpolation::MatrixLerp);
    const std::vector<PathSample> samples = samplePath(scene, 3);
    EXPECT_NEAR(glm::length(samples[1].rightTip), std::sqrt(0.5), 1e-12);
    EXPECT_NEAR(glm::length(samples[1].eulerTip), 1.0, 1e-12);
}

TEST(Path, AngleBetweenRotations) {
    const glm::dmat3 identity(1.0);
    const glm::dmat3 rz90(0, 1, 0, -1, 0, 0, 0, 0, 1);  // columns
    EXPECT_NEAR(angleBetweenDeg(identity, rz90), 90.0, 1e-12);
    EXPECT_NEAR(angleBetweenDeg(rz90, rz90), 0.0, 1e-12);
    EXPECT_NEAR(angleBetweenDeg(identity, rz90 * rz90), 180.0, 1e-9);
}

int countOf(const ViewDescription& view, MeshKind kind) {
    return static_cast<int>(std::count_if(view.items.begin(), view.items.end(),
                                          [kind](const DrawItem& item) { return item.mesh == kind; }));
}

TEST(PathFrame, FollowedPathDrawsTheTipTrailOnAFaintSphereInBothViews) {
    Scene scene = pathScene({0, 0, 0}, {90, 45, 90}, PathInterpolation::Slerp);
    scene.path.t = 0.25;
    const FrameDescription frame = describeFrame(scene, FrameOptions{});
    for (const ViewDescription* view : {&frame.euler, &frame.quat}) {
        EXPECT_EQ(countOf(*view, MeshKind::Trail), kTrailSegments);
        ASSERT_EQ(countOf(*view, MeshKind::Globe), 1);
        for (const DrawItem& item : view->items) {
            if (item.mesh == MeshKind::Globe) {
                EXPECT_LT(item.color.a, 0.5f);
            }
        }
        // The current point sits at the sword tip: the body's x axis.
        const glm::vec3 tip = glm::mat3(view->bodyRotation) * glm::vec3(1, 0, 0);
        const bool marked = std::any_of(view->items.begin(), view->items.end(), [&](const DrawItem& item) {
            return item.mesh == MeshKind::Sphere && glm::length(glm::vec3(item.transform[3]) - tip) < 1e-5f;
        });
        EXPECT_TRUE(marked);
        int keyLabels = 0;
        for (const Label& label : view->labels) keyLabels += label.text == "A" || label.text == "B";
        EXPECT_EQ(keyLabels, 2);
    }
}

TEST(PathFrame, NoTrailWhenHiddenOrNotFollowing) {
    Scene scene = pathScene({0, 0, 0}, {90, 45, 90}, PathInterpolation::Slerp);
    scene.view.showTrail = false;
    EXPECT_EQ(countOf(describeFrame(scene, FrameOptions{}).quat, MeshKind::Trail), 0);
    scene.view.showTrail = true;
    scene.path.enabled = false;
    EXPECT_EQ(countOf(describeFrame(scene, FrameOptions{}).euler, MeshKind::Trail), 0);
}

TEST(PathFrame, MatrixLerpReadoutGivesTheAxisLengths) {
    Scene scene = pathScene({0, 0, 0}, {0, 0, 90}, PathInterpolation::MatrixLerp);
    scene.path.t = 0.5;
    const FrameDescription frame = describeFrame(scene, FrameOptions{});
    ASSERT_GE(frame.quat.readout.size(), 2u);
    EXPECT_EQ(frame.quat.readout[0], "not a rotation: unit x, y, z → lengths 0.707, 0.707, 1.000");
    EXPECT_EQ(frame.quat.readout[1], "x and y end 90.0° apart (90° when not sheared)");
}

TEST(PathEdit, FollowingANewPathStartsBothKeyframesWhereTheSlidersAre) {
    Scene scene;
    scene.eulerDeg = {10, 20, 30};
    followPath(scene, true);
    EXPECT_TRUE(scene.path.enabled);
    EXPECT_EQ(scene.path.keyADeg, scene.eulerDeg);
    EXPECT_EQ(scene.path.keyBDeg, scene.eulerDeg);
    // Nothing jumps: the left view shows the same angles as before.
    EXPECT_EQ(currentEulerDeg(scene), scene.eulerDeg);
}

TEST(PathEdit, FollowingAnExistingPathKeepsItsKeyframes) {
    Scene scene = pathScene({0, 0, 0}, {90, 45, 90}, PathInterpolation::Slerp);
    scene.path.enabled = false;
    followPath(scene, true);
    EXPECT_EQ(scene.path.keyBDeg, glm::dvec3(90, 45, 90));
    scene.path.playing = true;
    followPath(scene, false);
    EXPECT_FALSE(scene.path.enabled);
    EXPECT_FALSE(scene.path.playing);
}

TEST(PathEdit, CaptureTakesTheCurrentOrientation) {
    Scene scene = pathScene({0, 0, 0}, {90, 40, 20}, PathInterpolation::Slerp);
    scene.path.t = 0.5;
    captureKeyframe(scene, Keyframe::A);
    EXPECT_EQ(scene.path.keyADeg, glm::dvec3(45, 20, 10));  // the Euler-LERP point at t
    scene.path.enabled = false;
    scene.eulerDeg = {-5, 6, -7};
    captureKeyframe(scene, Keyframe::B);
    EXPECT_EQ(scene.path.keyBDeg, glm::dvec3(-5, 6, -7));
    EXPECT_EQ(scene.path.keyADeg, glm::dvec3(45, 20, 10));
}

}  // namespace
}  // namespace gimbal
