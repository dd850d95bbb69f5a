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

// Independent of the code under test: the lecture's basic rotations written
// out, the intrinsic XYZ product, and the rotation angle from the trace.
glm::dmat3 rx(double deg) {
    const double r = deg * M_PI / 180.0, c = std::cos(r), s = std::sin(r);
    return glm::transpose(glm::dmat3(1, 0, 0, 0, c, -s, 0, s, c));  // rows written, GLM is column-major
}
glm::dmat3 ry(double deg) {
    const double r = deg * M_PI / 180.0, c = std::cos(r), s = std::sin(r);
    return glm::transpose(glm::dmat3(c, 0, s, 0, 1, 0, -s, 0, c));
}
glm::dmat3 rz(double deg) {
    const double r = deg * M_PI / 180.0, c = std::cos(r), s = std::sin(r);
    return glm::transpose(glm::dmat3(c, -s, 0, s, c, 0, 0, 0, 1));
}
glm::dmat3 xyz(const glm::dvec3& deg) { return rx(deg.x) * ry(deg.y) * rz(deg.z); }
double turnDeg(const glm::dmat3& a, const glm::dmat3& b) {
    const glm::dmat3 d = glm::transpose(a) * b;
    return std::acos(std::clamp((d[0][0] + d[1][1] + d[2][2] - 1.0) / 2.0, -1.0, 1.0)) * 180.0 / M_PI;
}
void expectSameRotation(const glm::dmat3& actual, const glm::dmat3& expected, const char* what) {
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            EXPECT_NEAR(actual[c][r], expected[c][r], 1e-12) << what << " [" << r << "][" << c << "]";
}

TEST(Path, TheEndsAreTheKeyframesThemselves) {
    const glm::dvec3 a(10, 20, 30);
    const glm::dvec3 b(90, 45, 90);
    for (PathInterpolation interpolation : {PathInterpolation::Slerp, PathInterpolation::Nlerp,
                                            PathInterpolation::QuatLerp, PathInterpolation::MatrixLerp}) {
        const Scene scene = pathScene(a, b, interpolation);
        expectSameRotation(eulerPathRotation(scene, 0.0), xyz(a), "left at t = 0");
        expectSameRotation(eulerPathRotation(scene, 1.0), xyz(b), "left at t = 1");
        expectSameRotation(rightPathMatrix(scene, 0.0), xyz(a), "right at t = 0");
        expectSameRotation(rightPathMatrix(scene, 1.0), xyz(b), "right at t = 1");
    }
}

// The totals against an integration of our own: 20,000 steps of the
// explicit product, each step's angle from the trace.
TEST(Path, TotalsAgreeWithAnIndependentIntegration) {
    const glm::dvec3 a(0, 0, 0);
    const glm::dvec3 b(90, 45, 90);
    const Scene scene = pathScene(a, b, PathInterpolation::Slerp);
    const PathTotals totals = measurePath(scene);
    double travelled = 0.0;
    constexpr int kSteps = 20000;
    glm::dmat3 previous = xyz(a);
    for (int i = 1; i <= kSteps; ++i) {
        const glm::dmat3 next = xyz(a + (b - a) * (static_cast<double>(i) / kSteps));
        travelled += turnDeg(previous, next);
        previous = next;
    }
    EXPECT_NEAR(totals.eulerTravelledDeg, travelled, 0.01);
    EXPECT_NEAR(totals.eulerTravelledDeg, 155.4, 0.05);  // docs/lecture.md
    EXPECT_NEAR(totals.geodesicDeg, turnDeg(xyz(a), xyz(b)), 1e-9);
    EXPECT_NEAR(totals.geodesicDeg, 148.6, 0.05);
    EXPECT_NEAR(totals.rightTravelledDeg, turnDeg(xyz(a), xyz(b)), 1e-6);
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

int itemCount(const ViewDescription& view, MeshKind kind) {
    return static_cast<int>(std::count_if(view.items.begin(), view.items.end(),
                                          [kind](const DrawItem& item) { return item.mesh == kind; }));
}

TEST(PathFrame, FollowedPathDrawsTheTipTrailOnAFaintSphereInBothViews) {
    Scene scene = pathScene({0, 0, 0}, {90, 45, 90}, PathInterpolation::Slerp);
    scene.path.t = 0.25;
    const FrameDescription frame = describeFrame(scene, FrameOptions{});
    for (const ViewDescription* view : {&frame.euler, &frame.quat}) {
        ASSERT_EQ(itemCount(*view, MeshKind::Globe), 1);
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

// The two trails differ by more than colour: the Euler path's is one solid
// line, the right view's is dashed (every other run of pieces left out).
TEST(PathFrame, TheEulerTrailIsSolidAndTheRightTrailDashed) {
    Scene scene = pathScene({0, 0, 0}, {90, 45, 90}, PathInterpolation::Slerp);
    for (const Palette palette : {Palette::Standard, Palette::Safe}) {
        SCOPED_TRACE(kPaletteNames.nameOf(palette));
        scene.view.palette = palette;
        const FrameDescription frame = describeFrame(scene, FrameOptions{});
        EXPECT_EQ(itemCount(frame.euler, MeshKind::Trail), kTrailSegments);
        EXPECT_EQ(itemCount(frame.quat, MeshKind::Trail), kTrailSegments / 2);
        // The dashes: the first piece starts at A, the next drawn one
        // kTrailDashPieces pieces later leaves a gap of as many.
        std::vector<glm::vec3> starts;
        for (const DrawItem& item : frame.quat.items)
            if (item.mesh == MeshKind::Trail) starts.emplace_back(item.transform[3]);
        ASSERT_GE(starts.size(), 2u + kTrailDashPieces);
        const std::vector<PathSample> samples = samplePath(scene, kTrailSegments + 1);
        EXPECT_LT(glm::length(starts[0] - glm::vec3(samples[0].rightTip)), 1e-5f);
        EXPECT_LT(glm::length(starts[kTrailDashPieces] - glm::vec3(samples[2 * kTrailDashPieces].rightTip)), 1e-5f);
        for (const DrawItem& item : frame.euler.items) {
            if (item.mesh == MeshKind::Trail) {
                EXPECT_EQ(item.color, paletteColors(palette).eulerTrail);
            }
        }
        for (const DrawItem& item : frame.quat.items) {
            if (item.mesh == MeshKind::Trail) {
                EXPECT_EQ(item.color, paletteColors(palette).rightTrail);
            }
        }
    }
}

TEST(PathFrame, NoTrailWhenHiddenOrNotFollowing) {
    Scene scene = pathScene({0, 0, 0}, {90, 45, 90}, PathInterpolation::Slerp);
    scene.view.showTrail = false;
    EXPECT_EQ(itemCount(describeFrame(scene, FrameOptions{}).quat, MeshKind::Trail), 0);
    scene.view.showTrail = true;
    scene.path.enabled = false;
    EXPECT_EQ(itemCount(describeFrame(scene, FrameOptions{}).euler, MeshKind::Trail), 0);
}

TEST(PathFrame, MatrixLerpReadoutGivesTheAxisLengths) {
    Scene scene = pathScene({0, 0, 0}, {0, 0, 90}, PathInterpolation::MatrixLerp);
    scene.path.t = 0.5;
    const FrameDescription frame = describeFrame(scene, FrameOptions{});
    ASSERT_GE(frame.quat.readout.size(), 2u);
    EXPECT_EQ(frame.quat.readout[0], "not a rotation: axes' lengths");
    EXPECT_EQ(frame.quat.readout[1], "x 0.707  y 0.707  z 1.000");
    EXPECT_EQ(frame.quat.readout[2], "x, y 90.0° apart: no shear");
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
