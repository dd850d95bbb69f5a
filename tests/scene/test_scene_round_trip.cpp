// Writing and reading back: parseScene(sceneToJson(s)) == s bit for bit, the
// written form's key order and layout, and defaults for absent keys.

#include "scene/scene_json.h"
#include "scene_test_support.h"

#include "core/angles.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <random>

namespace gimbal {
namespace {

Scene reparsed(const Scene& scene) {
    const auto load = parseScene(sceneToJson(scene), "round-trip");
    EXPECT_TRUE(load.ok()) << load.error();
    if (!load.ok()) return Scene{};
    EXPECT_TRUE(load.value().warnings.empty());
    return load.value().scene;
}

TEST(SceneRoundTrip, EveryFieldNonDefault) {
    const Scene original = test::nonDefaultScene();
    test::expectSameScene(reparsed(original), original);
}

TEST(SceneRoundTrip, NonDefaultSceneReallyDiffersFromDefaultEverywhere) {
    // Guards the test above: a field left at its default would not prove
    // that it is written and read.
    const Scene a = test::nonDefaultScene();
    const Scene d;
    EXPECT_NE(a.title, d.title);
    EXPECT_NE(a.caption, d.caption);
    EXPECT_NE(a.sequence, d.sequence);
    EXPECT_NE(a.eulerDeg, d.eulerDeg);
    EXPECT_NE(a.quatState, d.quatState);
    EXPECT_NE(a.sliderAxes, d.sliderAxes);
    EXPECT_NE(a.angleNames, d.angleNames);
    EXPECT_NE(a.camera.yawDeg, d.camera.yawDeg);
    EXPECT_NE(a.camera.pitchDeg, d.camera.pitchDeg);
    EXPECT_NE(a.camera.distance, d.camera.distance);
    EXPECT_NE(a.camera.fovDeg, d.camera.fovDeg);
    EXPECT_NE(a.view.showRings, d.view.showRings);
    EXPECT_NE(a.view.showWorldAxes, d.view.showWorldAxes);
    EXPECT_NE(a.view.showLockMeter, d.view.showLockMeter);
    EXPECT_NE(a.view.showLostDirection, d.view.showLostDirection);
    EXPECT_NE(a.view.showRotationAxis, d.view.showRotationAxis);
    EXPECT_NE(a.view.showVectorSum, d.view.showVectorSum);
    EXPECT_NE(a.view.showTrail, d.view.showTrail);
    EXPECT_NE(a.path.enabled, d.path.enabled);
    EXPECT_NE(a.path.keyADeg, d.path.keyADeg);
    EXPECT_NE(a.path.keyBDeg, d.path.keyBDeg);
    EXPECT_NE(a.path.interpolation, d.path.interpolation);
    EXPECT_NE(a.path.t, d.path.t);
    EXPECT_NE(a.path.playing, d.path.playing);
    EXPECT_NE(a.path.loop, d.path.loop);
    EXPECT_NE(a.path.speed, d.path.speed);
    EXPECT_NE(a.lesson.kind, d.lesson.kind);
    EXPECT_NE(a.lesson.angleDeg, d.lesson.angleDeg);
    EXPECT_NE(a.lesson.vector.x, d.lesson.vector.x);
    EXPECT_NE(a.lesson.vector.y, d.lesson.vector.y);
    EXPECT_NE(a.lesson.driftSteps, d.lesson.driftSteps);
    EXPECT_NE(a.lesson.driftStepDeg, d.lesson.driftStepDeg);
    EXPECT_NE(a.lesson.driftRoundoffScale, d.lesson.driftRoundoffScale);
    EXPECT_NE(a.lesson.optimiserPreset, d.lesson.optimiserPreset);
    EXPECT_NE(a.lesson.optimiserGaussNewton, d.lesson.optimiserGaussNewton);
    EXPECT_NE(a.lesson.optimiserIteration, d.lesson.optimiserIteration);
    EXPECT_NE(a.model, d.model);
}

TEST(SceneRoundTrip, DefaultScene) { test::expectSameScene(reparsed(Scene{}), Scene{}); }

TEST(SceneRoundTrip, OnlyTheVersionGivesTheDefaults) {
    const auto load = parseScene(R"({"gimbal_lab_scene": 1})", "s.json");
    ASSERT_TRUE(load.ok()) << load.error();
    EXPECT_TRUE(load.value().warnings.empty());
    test::expectSameScene(load.value().scene, Scene{});
}

TEST(SceneRoundTrip, EveryEnumValue) {
    for (const EulerSeq& seq : EulerSeq::all()) {
        Scene s;
        s.sequence = seq;
        EXPECT_EQ(reparsed(s).sequence, seq) << seq.name();
    }
    for (auto interpolation : {PathInterpolation::Slerp, PathInterpolation::Nlerp, PathInterpolation::QuatLerp,
                               PathInterpolation::MatrixLerp}) {
        Scene s;
        s.path.interpolation = interpolation;
        EXPECT_EQ(reparsed(s).path.interpolation, interpolation);
    }
    for (auto axes : {SliderAxes::World, SliderAxes::Body}) {
        Scene s;
        s.sliderAxes = axes;
        EXPECT_EQ(reparsed(s).sliderAxes, axes);
    }
}

TEST(SceneRoundTrip, RandomScenesAreExact) {
    std::mt19937_64 random(20261214);
    std::uniform_real_distribution<double> angle(-720.0, 720.0);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::normal_distribution<double> gauss;
    for (int n = 0; n < 500; ++n) {
        Scene s;
        s.sequence = EulerSeq::all()[static_cast<std::size_t>(n) % 24];
        s.eulerDeg = {angle(random), angle(random), angle(random)};
        const auto q = normalized(Quat(gauss(random), gauss(random), gauss(random), gauss(random)));
        ASSERT_TRUE(q.ok());
        s.quatState = q.value();
        s.camera.yawDeg = angle(random);
        s.camera.pitchDeg = -89.0 + 178.0 * unit(random);
        s.camera.distance = 0.1 + 999.9 * unit(random);
        s.camera.fovDeg = 1.0 + 178.0 * unit(random);
        s.path.keyADeg = {angle(random), angle(random), angle(random)};
        s.path.keyBDeg = {angle(random), angle(random), angle(random)};
        s.path.t = unit(random);
        s.path.speed = 10.0 * unit(random);
        SCOPED_TRACE("scene " + std::to_string(n));
        test::expectSameScene(reparsed(s), s);
        if (HasFailure()) break;
    }
}

TEST(SceneRoundTrip, WritingIsStable) {
    const std::string once = sceneToJson(test::nonDefaultScene());
    const auto load = parseScene(once, "s.json");
    ASSERT_TRUE(load.ok()) << load.error();
    EXPECT_EQ(sceneToJson(load.value().scene), once);
}

TEST(SceneRoundTrip, KeysAreWrittenInTheDocumentedOrder) {
    const auto doc = nlohmann::ordered_json::parse(sceneToJson(test::nonDefaultScene()));
    std::vector<std::string> keys;
    for (const auto& item : doc.items()) keys.push_back(item.key());
    EXPECT_EQ(keys, (std::vector<std::string>{"gimbal_lab_scene", "title", "caption", "euler", "quaternion",
                                              "slider_axes", "camera", "view", "path", "lesson", "model"}));
    std::vector<std::string> pathKeys;
    for (const auto& item : doc["path"].items()) pathKeys.push_back(item.key());
    EXPECT_EQ(pathKeys, (std::vector<std::string>{"enabled", "a_deg", "b_deg", "interpolation", "t", "playing", "loop",
                                                  "speed"}));
    EXPECT_EQ(doc["gimbal_lab_scene"], 1);
}

TEST(SceneRoundTrip, SceneWithoutALessonWritesNone) {
    // Most scenes have no lesson; their files stay as they were.
    const auto doc = nlohmann::ordered_json::parse(sceneToJson(Scene{}));
    EXPECT_FALSE(doc.contains("lesson"));
}

TEST(SceneRoundTrip, WrittenFormIsPrettyAndCompactForArrays) {
    Scene s;
    s.eulerDeg = {30.0, 20.0, 40.0};
    const std::string text = sceneToJson(s);
    EXPECT_EQ(text.rfind("{\n  \"gimbal_lab_scene\": 1,\n  \"title\": \"\",\n", 0), 0u) << text;
    EXPECT_NE(
        text.find("\n  \"euler\": {\n    \"seq\": \"XYZ\",\n    \"deg\": [30.0, 20.0, 40.0],\n    \"angle_names\": "
                  "\"greek\"\n  },\n"),
        std::string::npos)
        << text;
    EXPECT_NE(text.find("\n  \"quaternion\": [1.0, 0.0, 0.0, 0.0],\n"), std::string::npos) << text;
    EXPECT_EQ(text.back(), '\n');
}

// The angles' names are a choice of the file (euler.angle_names), read and
// written through their name table; a scene without the key keeps α, β, γ.
TEST(SceneRoundTrip, TheAnglesNamesAreReadAndWritten) {
    const auto load = parseScene(
        R"({"gimbal_lab_scene": 1, "euler": {"seq": "ZYX", "deg": [0, -90, 0], "angle_names": "aerospace"}})",
        "s.json");
    ASSERT_TRUE(load.ok()) << load.error();
    EXPECT_EQ(load.value().scene.angleNames, AngleNames::Aerospace);
    const std::string text = sceneToJson(load.value().scene);
    EXPECT_NE(text.find("\"angle_names\": \"aerospace\""), std::string::npos) << text;
    EXPECT_EQ(reparsed(load.value().scene).angleNames, AngleNames::Aerospace);
    EXPECT_EQ(parseScene(R"({"gimbal_lab_scene": 1})", "s.json").value().scene.angleNames, AngleNames::Greek);
    const auto bad =
        parseScene(R"({"gimbal_lab_scene": 1, "euler": {"angle_names": "nautical"}})", "scenes/plane.json");
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error(),
              "scenes/plane.json: euler.angle_names: unknown value \"nautical\" (expected \"greek\" or \"aerospace\")");
}

TEST(SceneRoundTrip, NearlyUnitQuaternionIsNormalisedOnLoad) {
    const auto load = parseScene(R"({"gimbal_lab_scene": 1, "quaternion": [0.7071, 0, 0.7071, 0]})", "s.json");
    ASSERT_TRUE(load.ok()) << load.error();
    const Quat& q = load.value().scene.quatState;
    EXPECT_NEAR(norm(q), 1.0, 1e-15);
    EXPECT_NEAR(q.w, std::sqrt(0.5), 1e-15);
    EXPECT_NEAR(q.y, std::sqrt(0.5), 1e-15);
    EXPECT_TRUE(load.value().warnings.empty());
}

TEST(SceneRoundTrip, QuaternionSignIsKeptAsWritten) {
    // q and −q are one rotation, but the right view's state is kept exactly.
    const auto load = parseScene(R"({"gimbal_lab_scene": 1, "quaternion": [-1, 0, 0, 0]})", "s.json");
    ASSERT_TRUE(load.ok()) << load.error();
    EXPECT_EQ(load.value().scene.quatState.w, -1.0);
}

TEST(SceneRoundTrip, IntegersAndFloatsAreBothNumbers) {
    const auto load = parseScene(
        R"({"gimbal_lab_scene": 1, "euler": {"seq": "ZYZ", "deg": [1, 2.5, -3e1]}, "camera": {"distance": 12}})",
        "s.json");
    ASSERT_TRUE(load.ok()) << load.error();
    EXPECT_EQ(load.value().scene.eulerDeg, glm::dvec3(1.0, 2.5, -30.0));
    EXPECT_EQ(load.value().scene.camera.distance, 12.0);
    EXPECT_EQ(load.value().scene.sequence.name(), "ZYZ");
}

}  // namespace
}  // namespace gimbal
