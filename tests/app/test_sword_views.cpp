// The sword as the views draw it, checked over what the lecturer can open:
// every tour step and every preset, at the window's size. Each view's
// default camera shows the sword's turn side-on (never nearly along the
// line of sight, along a path too) and the sword large on screen, as large
// on the right as on the left; the drawn sword (the built-in model, placed
// by swordPlacement) is most of the inner ring's diameter, turns clear of
// every ring and pin, and the lost direction's arrows stay clear of it at
// the lock.

#include "app/presets.h"
#include "app/tour.h"
#include "assets/builtin_models.h"
#include "core/angles.h"
#include "scene/frame.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace gimbal {
namespace {

const DrawItem* bodyOf(const ViewDescription& view) {
    const auto body = std::find_if(view.items.begin(), view.items.end(),
                                   [](const DrawItem& item) { return item.mesh == MeshKind::Body; });
    return body == view.items.end() ? nullptr : &*body;
}

// --- The drawn sword and the rings -----------------------------------------

std::vector<glm::vec3> drawnSwordVertices() {
    auto sword = loadBuiltinSword();
    EXPECT_TRUE(sword.ok()) << sword.error();
    std::vector<glm::vec3> vertices;
    if (!sword.ok()) return vertices;
    const glm::mat4 placement = swordPlacement();
    for (const Primitive& primitive : sword.value().primitives)
        for (const glm::vec3& p : primitive.positions) vertices.emplace_back(placement * glm::vec4(p, 1.0f));
    return vertices;
}

float reachOf(const std::vector<glm::vec3>& vertices) {
    float reach = 0.0f;
    for (const glm::vec3& v : vertices) reach = std::max(reach, glm::length(v));
    return reach;
}

TEST(SwordViews, TheDrawnSwordIsMostOfTheInnerRingsDiameterAndReachesTheTipsSphere) {
    const std::vector<glm::vec3> vertices = drawnSwordVertices();
    ASSERT_FALSE(vertices.empty());
    float low = 1e9f;
    float high = -1e9f;
    for (const glm::vec3& v : vertices) {
        low = std::min(low, v.x);
        high = std::max(high, v.x);
    }
    EXPECT_GE((high - low) / (2.0f * kRingRadius[2]), 0.70f) << "drawn from " << low << " to " << high;
    // Its tip is where the trails put it, and nothing reaches farther.
    EXPECT_NEAR(high, kBodyReach, 1e-5f);
    EXPECT_NEAR(low, -kBodyReach, 1e-5f) << "the middle of its length on the pivot";
    EXPECT_LE(reachOf(vertices), kBodyReach + 1e-5f);
}

// Distance from p to a ring's tube surface (negative inside the tube), the
// ring a torus of `radius` about its item's local z; `toLocal` is the
// inverse of the item's transform.
float toRing(const glm::mat4& toLocal, float radius, const glm::vec3& p) {
    const glm::vec3 local = glm::vec3(toLocal * glm::vec4(p, 1.0f));
    const float inPlane = std::hypot(local.x, local.y) - radius;
    return std::hypot(inPlane, local.z) - kRingTubeRadius;
}

// Distance from p to a pin: a cylinder of kPinRadius from a to b.
float toPin(const glm::vec3& a, const glm::vec3& b, const glm::vec3& p) {
    const float s = std::clamp(glm::dot(p - a, b - a) / glm::dot(b - a, b - a), 0.0f, 1.0f);
    return glm::length(p - (a + s * (b - a))) - kPinRadius;
}

// The closest the drawn sword comes to a ring or a pin of the Euler view.
float closestGap(const ViewDescription& view, const std::vector<glm::vec3>& sword) {
    const DrawItem* body = bodyOf(view);
    EXPECT_NE(body, nullptr);
    if (body == nullptr) return 0.0f;
    std::vector<glm::vec3> placed;
    placed.reserve(sword.size());
    for (const glm::vec3& v : sword) placed.emplace_back(body->transform * glm::vec4(v, 1.0f));
    float closest = 1e9f;
    for (const DrawItem& item : view.items) {
        if (item.mesh == MeshKind::Pin) {
            const glm::vec3 a = glm::vec3(item.transform * glm::vec4(0, 0, 0, 1));
            const glm::vec3 b = glm::vec3(item.transform * glm::vec4(0, 0, 1, 1));
            for (const glm::vec3& p : placed) closest = std::min(closest, toPin(a, b, p));
            continue;
        }
        const int ring = item.mesh == MeshKind::RingOuter    ? 0
                         : item.mesh == MeshKind::RingMiddle ? 1
                         : item.mesh == MeshKind::RingInner  ? 2
                                                             : -1;
        if (ring < 0) continue;
        const glm::mat4 toLocal = glm::inverse(item.transform);
        for (const glm::vec3& p : placed) closest = std::min(closest, toRing(toLocal, kRingRadius[ring], p));
    }
    return closest;
}

TEST(SwordViews, TheSwordTurnsClearOfEveryRingAndPinInEverySequence) {
    const std::vector<glm::vec3> sword = drawnSwordVertices();
    ASSERT_FALSE(sword.empty());
    // A twentieth of the tip's reach: a gap one sees on screen.
    constexpr float kMinGap = 0.05f;
    // Both locks (0° and 90°) among them.
    const double angles[] = {-120.0, -45.0, 0.0, 60.0, 90.0};
    for (const char* name : {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ",
                             "xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"}) {
        Scene scene;
        scene.sequence = *EulerSeq::parse(name);
        for (double a1 : angles)
            for (double a2 : angles)
                for (double a3 : angles) {
                    scene.eulerDeg = {a1, a2, a3};
                    const float gap = closestGap(describeFrame(scene, FrameOptions{}).euler, sword);
                    EXPECT_GE(gap, kMinGap) << name << " (" << a1 << ", " << a2 << ", " << a3 << ")";
                }
    }
}

TEST(SwordViews, AtTheLockTheLostDirectionsArrowsStartBeyondTheSword) {
    const float reach = reachOf(drawnSwordVertices());
    ASSERT_GT(reach, 0.0f);
    for (const char* name : {"XYZ", "ZXZ", "xyz", "YXZ", "ZYX"}) {
        Scene scene;
        scene.sequence = *EulerSeq::parse(name);
        // Tait–Bryan sequences lock at a2 = 90°, proper ones at 0°.
        scene.eulerDeg = {20.0, scene.sequence.isProper() ? 0.0 : 90.0, 30.0};
        const FrameDescription frame = describeFrame(scene, FrameOptions{});
        ASSERT_TRUE(frame.euler.atLock) << name;
        int arrows = 0;
        for (const DrawItem& item : frame.euler.items) {
            if (item.mesh != MeshKind::Arrow) continue;
            ++arrows;
            const glm::vec3 start = glm::vec3(item.transform[3]);
            EXPECT_GE(glm::length(start), reach + 0.05f) << name << ": an arrow starts inside the sword's reach";
        }
        EXPECT_EQ(arrows, 2) << name;
    }
}

// --- What every step and preset shows -------------------------------------

// A sword that points within this angle of the line of sight is foreshortened
// to sin(45°) ≈ 71 % of its length or less, and its turn with it: the tour's
// first steps, at 25°, showed a stub whose turn one could not see.
constexpr double kMinAngleFromSightDeg = 45.0;
// The sword's drawn length, tip to pommel, as a share of its view's height
// (side-on it is about 0.47 at the cameras' distance of 8).
constexpr double kMinScreenShare = 0.30;
// The window's size at its first start on a 1920×1080 screen, with the panel.
FrameOptions windowOptions() {
    FrameOptions options;
    options.width = 1632;
    options.height = 918;
    options.showPanel = true;
    return options;
}

struct NamedScene {
    std::string name;
    Scene scene;
};

std::vector<NamedScene> everyStepAndPreset() {
    std::vector<NamedScene> all;
    for (std::size_t i = 0; i < tourSteps().size(); ++i) {
        auto step = loadTourStep(i);
        EXPECT_TRUE(step.ok()) << step.error();
        if (step.ok()) all.push_back({"tour step " + tourSteps()[i].fileName, step.value()});
    }
    for (std::size_t i = 0; i < presets().size(); ++i) {
        auto preset = loadPreset(i);
        EXPECT_TRUE(preset.ok()) << preset.error();
        if (preset.ok()) all.push_back({"preset " + presets()[i].fileName, preset.value()});
    }
    return all;
}

// The states a scene shows: itself, or along its path from A to B.
std::vector<Scene> statesOf(const Scene& scene) {
    if (!scene.path.enabled) return {scene};
    std::vector<Scene> states;
    constexpr int kSamples = 16;
    for (int k = 0; k <= kSamples; ++k) {
        Scene state = scene;
        state.path.t = static_cast<double>(k) / kSamples;
        states.push_back(state);
    }
    return states;
}

glm::vec3 drawnPoint(const DrawItem& body, float swordX) {
    return glm::vec3(body.transform * swordPlacement() * glm::vec4(swordX, 0.0f, 0.0f, 1.0f));
}

// Pixels from the view's top-left corner.
glm::vec2 onScreen(const ViewDescription& view, const glm::vec3& world) {
    const glm::vec4 clip = view.projection * view.view * glm::vec4(world, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return {(ndc.x * 0.5f + 0.5f) * static_cast<float>(view.viewport.z),
            (0.5f - ndc.y * 0.5f) * static_cast<float>(view.viewport.w)};
}

struct SwordOnScreen {
    double angleFromSightDeg = 0.0;
    double lengthPx = 0.0;
    double share = 0.0;  // of the view's height
};

SwordOnScreen measure(const ViewDescription& view, const DrawItem& body) {
    const glm::vec3 tip = drawnPoint(body, kSwordTipX);
    const glm::vec3 pommel = drawnPoint(body, kSwordPommelX);
    const glm::vec3 eye = glm::vec3(glm::inverse(view.view)[3]);
    const glm::vec3 sight = glm::normalize(0.5f * (tip + pommel) - eye);
    const glm::vec3 along = glm::normalize(tip - pommel);
    SwordOnScreen out;
    out.angleFromSightDeg = radToDeg(std::acos(std::min(1.0, std::abs(static_cast<double>(glm::dot(sight, along))))));
    out.lengthPx = glm::length(onScreen(view, tip) - onScreen(view, pommel));
    out.share = out.lengthPx / view.viewport.w;
    return out;
}

TEST(SwordViews, EveryStepAndPresetShowsTheSwordSideOnAndLarge) {
    const std::vector<NamedScene> all = everyStepAndPreset();
    ASSERT_EQ(all.size(), tourSteps().size() + presets().size());
    for (const NamedScene& named : all) {
        for (const Scene& state : statesOf(named.scene)) {
            const FrameDescription frame = describeFrame(state, windowOptions());
            for (const ViewDescription* view : {&frame.euler, &frame.quat}) {
                const DrawItem* body = bodyOf(*view);
                if (body == nullptr) continue;  // a flat lesson picture (the R² step's left view)
                const SwordOnScreen seen = measure(*view, *body);
                SCOPED_TRACE(named.name + (view == &frame.euler ? ", Euler view" : ", quaternion view") +
                             (state.path.enabled ? ", t = " + std::to_string(state.path.t) : ""));
                EXPECT_GE(seen.angleFromSightDeg, kMinAngleFromSightDeg) << "the sword points nearly at the camera";
                // Matrix LERP's product and quaternion LERP's q·p·q* shrink the
                // sword on purpose (the lessons): the share asked of it shrinks
                // as the drawn x̂ does.
                const double shrink = glm::length(glm::mat3(body->transform) * glm::vec3(1.0f, 0.0f, 0.0f));
                EXPECT_GE(seen.share, kMinScreenShare * std::min(1.0, shrink))
                    << "the sword is " << seen.lengthPx << " px long";
            }
        }
    }
}

// Both views share the scene's camera: where they show the same rotation,
// the right sword is as large on screen as the left one.
TEST(SwordViews, WhereBothViewsShowTheSameRotationBothSwordsAreTheSameSize) {
    int compared = 0;
    for (const NamedScene& named : everyStepAndPreset()) {
        const FrameDescription frame = describeFrame(named.scene, windowOptions());
        const DrawItem* left = bodyOf(frame.euler);
        const DrawItem* right = bodyOf(frame.quat);
        if (left == nullptr || right == nullptr) continue;
        double apart = 0.0;
        for (int c = 0; c < 3; ++c)
            apart = std::max(apart, glm::length(frame.euler.bodyRotation[c] - frame.quat.bodyRotation[c]));
        if (apart > 1e-9) continue;
        ++compared;
        EXPECT_NEAR(measure(frame.euler, *left).lengthPx, measure(frame.quat, *right).lengthPx, 1.0) << named.name;
    }
    EXPECT_GE(compared, 5) << "the lock presets, at least, show one rotation on both sides";
}

}  // namespace
}  // namespace gimbal
