// The built-in aircraft as the views draw it (docs/aircraft.md): its nose,
// wings and fin lie along the body axes that intrinsic ZYX turns about, so
// yaw, pitch and roll move them as their names say; the drawn model stays
// within the sword's reach, clear of the rings; and the lock at pitch ±90°
// (the nose straight down or up) is flagged, with the sliders' names in its
// sentence, and makes yaw and roll turn it about one line.

#include "app/presets.h"
#include "assets/builtin_models.h"
#include "core/quaternion.h"
#include "scene/frame.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace gimbal {
namespace {

// The model's own points that say its attitude: the nose's tip, the left
// wing's tip (+y), the fin's top, found in the parts of those names.
struct Landmarks {
    glm::vec3 nose{0.0f};
    glm::vec3 leftWing{0.0f};
    glm::vec3 finTop{0.0f};
    std::vector<glm::vec3> all;
};

Landmarks aircraftLandmarks() {
    auto aircraft = loadBuiltinModel(builtinModelFile(BuiltinModel::Aircraft));
    EXPECT_TRUE(aircraft.ok()) << aircraft.error();
    Landmarks marks;
    if (!aircraft.ok()) return marks;
    const Model& model = aircraft.value();
    for (const Primitive& primitive : model.primitives) {
        const std::string& part = model.materials.at(static_cast<std::size_t>(primitive.material)).name;
        for (const glm::vec3& p : primitive.positions) {
            marks.all.push_back(p);
            if (part == "nose" && p.x > marks.nose.x) marks.nose = p;
            if (part == "wings" && p.y > marks.leftWing.y) marks.leftWing = p;
            // Of the fin's top, the point on its middle plane.
            if (part == "fin" &&
                (p.z > marks.finTop.z || (p.z == marks.finTop.z && std::abs(p.y) < std::abs(marks.finTop.y))))
                marks.finTop = p;
        }
    }
    return marks;
}

const DrawItem& bodyItem(const ViewDescription& view) {
    const auto body = std::find_if(view.items.begin(), view.items.end(),
                                   [](const DrawItem& item) { return item.mesh == MeshKind::Body; });
    EXPECT_NE(body, view.items.end());
    return *body;
}

// Where the Euler view draws a point of the model: the built-in models are
// placed by swordPlacement (the renderer's setBody with fit off).
glm::vec3 drawn(const ViewDescription& view, const glm::vec3& modelPoint) {
    return glm::vec3(bodyItem(view).transform * swordPlacement() * glm::vec4(modelPoint, 1.0f));
}

Scene aerospace(double yawDeg, double pitchDeg, double rollDeg) {
    Scene scene;
    scene.sequence = *EulerSeq::parse("ZYX");
    scene.angleNames = AngleNames::Aerospace;
    scene.model = "builtin:aircraft";
    scene.eulerDeg = {yawDeg, pitchDeg, rollDeg};
    return scene;
}

void expectNear(const glm::vec3& actual, const glm::dvec3& expected, const std::string& what) {
    EXPECT_NEAR(actual.x, expected.x, 1e-4) << what;
    EXPECT_NEAR(actual.y, expected.y, 1e-4) << what;
    EXPECT_NEAR(actual.z, expected.z, 1e-4) << what;
}

TEST(AircraftViews, TheNoseWingsAndFinLieAlongTheBodyAxes) {
    const Landmarks marks = aircraftLandmarks();
    ASSERT_FALSE(marks.all.empty());
    const glm::mat4 placement = swordPlacement();
    // The nose's tip is where the sword's tip is: on +x at the body's reach.
    const glm::vec3 nose(placement * glm::vec4(marks.nose, 1.0f));
    expectNear(nose, {kBodyReach, 0.0, 0.0}, "the nose's tip, drawn");
    // The wings along y, the fin up along z, both of a size one sees.
    const glm::vec3 wing(placement * glm::vec4(marks.leftWing, 1.0f));
    const glm::vec3 fin(placement * glm::vec4(marks.finTop, 1.0f));
    EXPECT_GT(wing.y, 0.8f);
    EXPECT_LT(std::abs(wing.z), 0.1f * wing.y) << "a little dihedral, no more";
    EXPECT_GT(fin.z, 0.25f);
    EXPECT_LT(fin.x, -0.5f) << "the fin stands at the tail";
    EXPECT_LT(std::abs(fin.y), 0.05f);
    // Nothing reaches farther from the pivot than the nose.
    float reach = 0.0f;
    for (const glm::vec3& p : marks.all)
        reach = std::max(reach, glm::length(glm::vec3(placement * glm::vec4(p, 1.0f))));
    EXPECT_LE(reach, kBodyReach + 1e-5f);
}

// R = Rz(yaw)·Ry(pitch)·Rx(roll), with the lecture's matrices and z up: the
// nose goes to (cos p cos y, cos p sin y, −sin p), the left wing and the fin
// turn about it by the roll.
TEST(AircraftViews, YawPitchAndRollTurnTheNoseAndTheFinAsTheirNamesSay) {
    const Landmarks marks = aircraftLandmarks();
    ASSERT_FALSE(marks.all.empty());
    struct Case {
        double yaw, pitch, roll;
        glm::dvec3 nose, fin;  // directions
    };
    const double h = std::sqrt(0.5);
    const Case cases[] = {
        {0, 0, 0, {1, 0, 0}, {0, 0, 1}},
        {90, 0, 0, {0, 1, 0}, {0, 0, 1}},  // yaw turns the nose toward +y
        {-90, 0, 0, {0, -1, 0}, {0, 0, 1}},
        {0, -90, 0, {0, 0, 1}, {-1, 0, 0}},  // a negative pitch raises it: straight up
        {0, 90, 0, {0, 0, -1}, {1, 0, 0}},  // a positive one lowers it: straight down
        {0, -45, 0, {h, 0, h}, {-h, 0, h}},
        {0, 0, 90, {1, 0, 0}, {0, -1, 0}},  // roll turns the fin about the nose
        {0, 0, -90, {1, 0, 0}, {0, 1, 0}},
        {90, -45, 90, {0, h, h}, {1, 0, 0}},
    };
    for (const Case& c : cases) {
        const std::string what =
            "yaw " + std::to_string(c.yaw) + ", pitch " + std::to_string(c.pitch) + ", roll " + std::to_string(c.roll);
        const FrameDescription frame = describeFrame(aerospace(c.yaw, c.pitch, c.roll), FrameOptions{});
        const glm::vec3 nose = drawn(frame.euler, marks.nose);
        expectNear(nose, c.nose * static_cast<double>(kBodyReach), what + ": the nose");
        // The fin's top sits behind and above the pivot: its way up is the
        // body's z, which the part from the fin's root to its top follows.
        const glm::vec3 finUp = drawn(frame.euler, marks.finTop) - drawn(frame.euler, {marks.finTop.x, 0.0f, 0.0f});
        expectNear(glm::normalize(finUp), c.fin, what + ": the fin's way up");
    }
}

// Both views draw the aircraft alike: a scene whose quaternion side holds
// the same rotation puts the right view's nose where the left one's is.
TEST(AircraftViews, TheQuaternionViewDrawsTheSameAircraft) {
    const Landmarks marks = aircraftLandmarks();
    ASSERT_FALSE(marks.all.empty());
    Scene scene = aerospace(30.0, -60.0, 20.0);
    scene.quatState = matrixToQuat(eulerViewRotation(scene));
    const FrameDescription frame = describeFrame(scene, FrameOptions{});
    const glm::vec3 left = drawn(frame.euler, marks.nose);
    expectNear(drawn(frame.quat, marks.nose), glm::dvec3(left), "the right view's nose");
}

TEST(AircraftViews, TheLockAtPitchPlusOrMinus90IsFlaggedInTheSlidersNames) {
    const Landmarks marks = aircraftLandmarks();
    ASSERT_FALSE(marks.all.empty());
    for (const double pitch : {-90.0, 90.0}) {
        for (const double yaw : {0.0, 40.0}) {
            const FrameDescription frame = describeFrame(aerospace(yaw, pitch, 25.0), FrameOptions{});
            SCOPED_TRACE("pitch " + std::to_string(pitch) + ", yaw " + std::to_string(yaw));
            EXPECT_TRUE(frame.euler.atLock);
            EXPECT_TRUE(frame.euler.forms.euler.gimbalLock) << "the angles read back are at the lock too";
            EXPECT_EQ(frame.euler.lockSentence,
                      "pitch = " + std::string(pitch < 0 ? "-" : "") +
                          "90.0°: the inner ring's axis (X) lies along the outer ring's (Z) and two rings share "
                          "one plane; yaw and roll now turn the aircraft about the same axis.");
            // The nose straight up or down, whatever yaw and roll say.
            expectNear(drawn(frame.euler, marks.nose), {0.0, 0.0, pitch < 0 ? 1.0 : -1.0}, "the nose");
        }
        // Yaw and roll turn it about one line: at −90° only yaw + roll
        // matters, at +90° only yaw − roll.
        const double sign = pitch < 0 ? -1.0 : 1.0;
        const glm::dmat3 a = eulerViewRotation(aerospace(10.0, pitch, 30.0));
        const glm::dmat3 b = eulerViewRotation(aerospace(25.0, pitch, 30.0 + sign * 15.0));
        for (int col = 0; col < 3; ++col)
            EXPECT_NEAR(glm::length(a[col] - b[col]), 0.0, 1e-12) << "pitch " << pitch << ", column " << col;
    }
    // Near it, the sentence warns in the same names; far from it, none.
    EXPECT_EQ(describeFrame(aerospace(0.0, -80.0, 0.0), FrameOptions{}).euler.lockSentence,
              "pitch is 10.0° from the lock: yaw and roll turn the aircraft about nearly the same axis.");
    EXPECT_FALSE(describeFrame(aerospace(0.0, -80.0, 0.0), FrameOptions{}).euler.atLock);
    EXPECT_EQ(describeFrame(aerospace(0.0, -30.0, 0.0), FrameOptions{}).euler.lockSentence, "");
}

// The drawn aircraft lies within the sword's reach, so it turns clear of
// every ring and pin as the sword does; checked here in the sequences whose
// inner ring lies in the wings' plane (the middle axis z) and in ZYX.
TEST(AircraftViews, TheAircraftTurnsClearOfTheInnerRing) {
    const Landmarks marks = aircraftLandmarks();
    ASSERT_FALSE(marks.all.empty());
    for (const char* name : {"ZYX", "XZY", "YZX", "zyx"}) {
        for (const double a2 : {0.0, 45.0, -90.0}) {
            Scene scene = aerospace(30.0, a2, -60.0);
            scene.sequence = *EulerSeq::parse(name);
            const FrameDescription frame = describeFrame(scene, FrameOptions{});
            const auto ring = std::find_if(frame.euler.items.begin(), frame.euler.items.end(),
                                           [](const DrawItem& item) { return item.mesh == MeshKind::RingInner; });
            ASSERT_NE(ring, frame.euler.items.end());
            const glm::mat4 toRing = glm::inverse(ring->transform);
            float closest = 1e9f;
            for (const glm::vec3& p : marks.all) {
                const glm::vec3 local(toRing * glm::vec4(drawn(frame.euler, p), 1.0f));
                const float inPlane = std::hypot(local.x, local.y) - kRingRadius[2];
                closest = std::min(closest, std::hypot(inPlane, local.z) - kRingTubeRadius);
            }
            EXPECT_GE(closest, 0.05f) << name << " at a2 = " << a2;
        }
    }
}

TEST(AircraftViews, ThePresetShowsTheAircraftNoseUpWithTheAerospaceNames) {
    const auto index = findPreset("aerospace_pitch_lock");
    ASSERT_TRUE(index);
    const auto scene = loadPreset(*index);
    ASSERT_TRUE(scene.ok()) << scene.error();
    const Scene& preset = scene.value();
    EXPECT_EQ(preset.model, "builtin:aircraft");
    EXPECT_EQ(preset.sequence.name(), "ZYX");
    EXPECT_EQ(preset.angleNames, AngleNames::Aerospace);
    EXPECT_EQ(preset.eulerDeg.y, -90.0);
    const FrameDescription frame = describeFrame(preset, FrameOptions{});
    EXPECT_TRUE(frame.euler.atLock);
    // Both sides start at the same orientation.
    for (int col = 0; col < 3; ++col)
        EXPECT_NEAR(glm::length(frame.euler.bodyRotation[col] - frame.quat.bodyRotation[col]), 0.0, 1e-12);
    EXPECT_NE(preset.caption.find("yaw"), std::string::npos);
    EXPECT_NE(preset.caption.find("roll"), std::string::npos);
}

}  // namespace
}  // namespace gimbal
