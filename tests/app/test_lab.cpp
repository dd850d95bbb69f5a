// The lab core without a window (src/app/lab.h): the same request through
// the panel, a key, a script line and a panel button gives the same Scene,
// and what the lab asks of the shell comes out as effects.
#include "app/lab.h"

#include "app/keys.h"
#include "app/presets.h"
#include "app/script.h"
#include "app/tour.h"
#include "assets/builtin_models.h"
#include "core/angles.h"
#include "core/axis_angle.h"
#include "core/basic_rotations.h"
#include "core/conventions.h"
#include "io/messages.h"
#include "scene/frame.h"
#include "scene/optimiser_frame.h"
#include "scene/path.h"
#include "scene/scene_json.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string_view>

namespace gimbal {
namespace {

// The tour step about `topic` (app/tour.h), by name: a step's number
// changes when one is put before it.
int stepAbout(std::string_view topic) {
    const std::optional<std::size_t> index = tourStepAbout(topic);
    EXPECT_TRUE(index.has_value()) << "no tour step about " << topic;
    return static_cast<int>(index.value_or(0));
}

// The scene as a file would hold it: every field, compared at once.
std::string state(const Lab& lab) { return sceneToJson(lab.scene()); }

Command scriptLine(const std::string& line) {
    auto parsed = parseScript(line + "\n", "test.txt", "");
    EXPECT_TRUE(parsed.ok()) << parsed.error();
    return parsed.ok() ? parsed.value().at(0).command : Command(cmd::Wait{});
}

Command key(int code, int mods = 0, bool touring = false) {
    const auto command = commandForKey(code, mods, false, touring);
    EXPECT_TRUE(command) << "key " << code;
    return command ? *command : Command(cmd::Wait{});
}

// The first tour step whose lesson is `kind` (the number of steps if none is).
int tourStepOf(LessonKind kind) {
    int step = 0;
    while (step < static_cast<int>(tourSteps().size()) && loadTourStep(step).value().lesson.kind != kind) ++step;
    return step;
}

template <class T>
std::vector<T> effectsOf(Lab& lab) {
    std::vector<T> found;
    for (Effect& effect : lab.takeEffects())
        if (auto* typed = std::get_if<T>(&effect)) found.push_back(std::move(*typed));
    return found;
}

class LabCore : public ::testing::Test {
protected:
    // Four labs, each started as gimbal-lab starts with no files.
    void SetUp() override {
        for (Lab& lab : labs_) {
            ASSERT_TRUE(lab.start("", "").ok());
            lab.takeEffects();
        }
    }
    void expectAllTheSame(const char* what) {
        for (std::size_t i = 1; i < std::size(labs_); ++i)
            EXPECT_EQ(state(labs_[i]), state(labs_[0])) << what << ": way " << i << " differs from the panel";
    }
    Lab labs_[4];
};

TEST_F(LabCore, TheSliderAKeyAndAScriptLineMoveAlphaAlike) {
    const std::string before = state(labs_[0]);
    labs_[0].execute(cmd::SetSlider{0, 5.0});  // what the panel's α slider sends when dragged to 5°
    labs_[1].execute(key(GLFW_KEY_Q));  // Q: α + 5°
    labs_[2].execute(scriptLine("set alpha 5"));
    labs_[3].execute(scriptLine("move α 5"));
    expectAllTheSame("α to 5°");
    EXPECT_NE(state(labs_[0]), before);
    EXPECT_DOUBLE_EQ(labs_[0].scene().eulerDeg.x, 5.0);
    // The quaternion side turned by the same 5° (scene_edit.h's slider movements).
    EXPECT_NEAR(labs_[0].scene().quatState.w, std::cos(degToRad(2.5)), 1e-12);
}

TEST_F(LabCore, TheSyncButtonSpaceEnterAndSyncAgree) {
    for (Lab& lab : labs_) {
        lab.execute(scriptLine("set beta 90"));
        lab.execute(scriptLine("set alpha 30"));
        lab.execute(cmd::ToggleSliderAxes{});  // the quaternion side now differs from the Euler side
    }
    labs_[0].execute(cmd::SyncQuatToEuler{});  // the panel's "q ← Euler" button
    labs_[1].execute(key(GLFW_KEY_SPACE));
    labs_[2].execute(key(GLFW_KEY_ENTER));
    labs_[3].execute(scriptLine("sync"));
    expectAllTheSame("q ← Euler");
    const glm::dmat3 euler = eulerToMatrix(labs_[0].scene().sequence, glm::dvec3(degToRad(30.0), degToRad(90.0), 0.0));
    const glm::dmat3 quat = quatToMatrix(labs_[0].scene().quatState);
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) EXPECT_NEAR(quat[c][r], euler[c][r], 1e-12);
}

// The Tools tab's typing row: three.js numbers typed and entered turn both
// sides to the orientation fromTool gives (what gimbal-convert --from-tool
// threejs:XYZ prints from), the sliders to its angles read back.
TEST_F(LabCore, NumbersTypedInAToolsFormSetBothSidesAsFromToolReadsThem) {
    Lab& lab = labs_[0];
    lab.execute(scriptLine("set alpha 20"));
    const std::vector<double> typed = {0.3, -1.1, 2.0};  // x, y, z in radians, order 'YXZ'
    lab.execute(cmd::SetOrientationFromTool{Tool::ThreeJs, "YXZ", typed});
    const auto expected = fromTool(Tool::ThreeJs, "YXZ", typed);
    ASSERT_TRUE(expected.ok()) << expected.error();
    const Quat want = canonical(expected.value());
    const Quat& got = lab.scene().quatState;
    EXPECT_NEAR(got.w, want.w, 1e-12);
    EXPECT_NEAR(got.x, want.x, 1e-12);
    EXPECT_NEAR(got.y, want.y, 1e-12);
    EXPECT_NEAR(got.z, want.z, 1e-12);
    // The Euler side shows the same orientation in the scene's sequence.
    const glm::dmat3 euler = eulerToMatrix(lab.scene().sequence, degToRad(lab.scene().eulerDeg));
    const glm::dmat3 quat = quatToMatrix(want);
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) EXPECT_NEAR(euler[c][r], quat[c][r], 1e-12);
    // And the tool writes back what was typed (off its lock, one solution).
    const std::vector<ToolForm> forms = toToolForms(Tool::ThreeJs, got, "YXZ");
    ASSERT_FALSE(forms.empty());
    for (std::size_t n = 0; n < 3; ++n) EXPECT_NEAR(forms[0].values[n].value, typed[n], 1e-9) << n;
    // A quaternion typed in glTF's (x, y, z, w) is normalised.
    lab.execute(cmd::SetOrientationFromTool{Tool::Gltf, "", {0.0, 0.0, 0.0, 2.0}});
    EXPECT_NEAR(lab.scene().quatState.w, 1.0, 1e-12);
    EXPECT_EQ(lab.scene().eulerDeg, glm::dvec3(0.0));  // no "-0.0°" on a slider
    EXPECT_TRUE(lab.panel().message.empty()) << lab.panel().message;
}

TEST_F(LabCore, ABadNumberTypedInAToolsFormChangesNothingAndSaysWhy) {
    Lab& lab = labs_[0];
    lab.execute(scriptLine("set alpha 20"));
    lab.execute(scriptLine("set beta 40"));
    lab.takeEffects();
    const std::string before = state(lab);
    // Not finite: the panel's fields cannot hold it (they take digits, a
    // sign and a point), the command refuses it from any caller.
    lab.execute(cmd::SetOrientationFromTool{Tool::ThreeJs, "XYZ", {0.1, std::strtod("1e999", nullptr), 0.2}});
    EXPECT_EQ(state(lab), before);
    EXPECT_EQ(lab.panel().messageKind, MessageKind::Error);
    EXPECT_EQ(lab.panel().message, "threejs: y: inf is not a finite number");
    const auto printed = effectsOf<effect::PrintLine>(lab);
    ASSERT_EQ(printed.size(), 1u);
    EXPECT_EQ(printed[0].line, "error: threejs: y: inf is not a finite number");
    lab.execute(cmd::SetOrientationFromTool{Tool::Unity, "", {std::nan(""), 0.0, 0.0}});
    EXPECT_EQ(state(lab), before);
    EXPECT_EQ(lab.panel().message, "unity: x: nan is not a finite number");
    // A zero quaternion is no rotation; an unknown order is named.
    lab.execute(cmd::SetOrientationFromTool{Tool::Gltf, "", {0.0, 0.0, 0.0, 0.0}});
    EXPECT_EQ(state(lab), before);
    EXPECT_EQ(lab.panel().message, "gltf: quaternion (x, y, z, w) = (0, 0, 0, 0) has norm 0 and is not a rotation");
    lab.execute(cmd::SetOrientationFromTool{Tool::ThreeJs, "XYX", {0.1, 0.2, 0.3}});
    EXPECT_EQ(state(lab), before);
    EXPECT_EQ(lab.panel().messageKind, MessageKind::Error);
    // Where the angles do not act, typed numbers are a note and change nothing.
    lab.execute(cmd::TourStep{stepAbout("rotation_2d")});
    const std::string step = state(lab);
    lab.execute(cmd::SetOrientationFromTool{Tool::ThreeJs, "XYZ", {0.1, 0.2, 0.3}});
    EXPECT_EQ(state(lab), step);
    EXPECT_EQ(lab.panel().messageKind, MessageKind::Note);
}

TEST_F(LabCore, APresetFromThePanelADigitAndAScriptByNameOrNumber) {
    const int index = static_cast<int>(*findPreset("lock_xyz"));
    labs_[0].execute(cmd::Preset{index});  // the panel's preset list
    labs_[1].execute(key(GLFW_KEY_1 + index));
    labs_[2].execute(scriptLine("preset lock_xyz"));
    labs_[3].execute(scriptLine("preset " + std::to_string(index + 1)));
    expectAllTheSame("the lock preset");
    EXPECT_EQ(labs_[0].scene().eulerDeg.y, 90.0);
    EXPECT_EQ(labs_[0].panel().presetIndex, index);
}

TEST_F(LabCore, TheTourWalksWithTheClickerAndLeavesWithT) {
    Lab& lab = labs_[0];
    lab.execute(key(GLFW_KEY_T));
    ASSERT_TRUE(lab.touring());
    EXPECT_EQ(lab.tourIndex(), 0);
    // In the tour Space is the clicker's "next", through the key command of a script too.
    lab.execute(key(GLFW_KEY_SPACE, 0, lab.touring()));
    lab.execute(scriptLine("key PageDown"));
    EXPECT_EQ(lab.tourIndex(), 2);
    EXPECT_EQ(state(lab), sceneToJson(loadTourStep(2).value()));
    lab.execute(key(GLFW_KEY_T));
    EXPECT_FALSE(lab.touring());
    EXPECT_EQ(lab.panel().message, "Left the tour (T goes back to step 3)");
    lab.execute(cmd::NextStep{});  // back in at the step last shown
    EXPECT_EQ(lab.tourIndex(), 2);
}

// The web page's link: a step's scene as the lecturer moved it, saved and
// opened again, is that step again, in that pose, and the clicker goes on.
TEST_F(LabCore, ASavedStepResumedInTheTourKeepsItsPoseAndStepsOn) {
    const int lock = stepAbout("gimbal_lock");
    Lab& lecturer = labs_[0];
    lecturer.execute(cmd::TourStep{lock});
    lecturer.execute(cmd::SetSlider{0, 33.0});
    const std::string saved = (std::filesystem::path(::testing::TempDir()) / "resumed_step.json").string();
    ASSERT_TRUE(writeSceneFile(lecturer.scene(), saved).ok());

    Lab student;
    ASSERT_TRUE(student.start(saved, "").ok());
    EXPECT_FALSE(student.touring());
    ASSERT_TRUE(student.resumeTourAt(lock));
    EXPECT_EQ(student.tourIndex(), lock);
    EXPECT_EQ(state(student), state(lecturer));
    student.execute(key(GLFW_KEY_PAGE_DOWN, 0, student.touring()));
    EXPECT_EQ(student.tourIndex(), lock + 1);
    EXPECT_EQ(state(student), sceneToJson(loadTourStep(static_cast<std::size_t>(lock + 1)).value()));

    // A step the tour does not have changes nothing.
    Lab other;
    ASSERT_TRUE(other.start(saved, "").ok());
    EXPECT_FALSE(other.resumeTourAt(static_cast<int>(tourSteps().size())));
    EXPECT_FALSE(other.resumeTourAt(-1));
    EXPECT_FALSE(other.touring());
    std::filesystem::remove(saved);
}

TEST_F(LabCore, ThePaletteFromAKeyAScriptLineOrACommandAndItStaysThroughPresetsAndTheTour) {
    labs_[0].execute(cmd::SetPalette{Palette::Safe});  // what --palette safe asks for
    labs_[1].execute(key(GLFW_KEY_V));
    labs_[2].execute(scriptLine("palette safe"));
    labs_[3].execute(scriptLine("key V"));
    expectAllTheSame("the safe palette");
    EXPECT_EQ(labs_[0].scene().view.palette, Palette::Safe);
    EXPECT_EQ(labs_[0].panel().message, "Palette: colour-blind safe (V changes it)");
    // The lecturer's choice outlives the scenes the lab brings in itself.
    Lab& lab = labs_[1];
    lab.execute(key(GLFW_KEY_2));
    EXPECT_EQ(lab.scene().view.palette, Palette::Safe);
    lab.execute(key(GLFW_KEY_T));
    ASSERT_TRUE(lab.touring());
    EXPECT_EQ(lab.scene().view.palette, Palette::Safe);
    lab.execute(key(GLFW_KEY_PAGE_DOWN, 0, true));
    EXPECT_EQ(lab.scene().view.palette, Palette::Safe);
    // V goes round: back to the standard colours.
    lab.execute(key(GLFW_KEY_V, 0, true));
    EXPECT_EQ(lab.scene().view.palette, Palette::Standard);
    EXPECT_EQ(lab.panel().message, "Palette: standard (V changes it)");
}

TEST_F(LabCore, WhatTheShellMustDoComesOutAsEffects) {
    Lab& lab = labs_[0];
    lab.execute(key(GLFW_KEY_F12));
    const auto shots = effectsOf<effect::SaveScreenshot>(lab);
    ASSERT_EQ(shots.size(), 1u);
    EXPECT_EQ(shots[0].path, "");  // a time-stamped name, chosen by the shell
    lab.execute(scriptLine("screenshot /tmp/x.png"));
    EXPECT_EQ(effectsOf<effect::SaveScreenshot>(lab).at(0).path, "/tmp/x.png");
    lab.execute(key(GLFW_KEY_F11));
    EXPECT_EQ(effectsOf<effect::ToggleFullscreen>(lab).size(), 1u);
    lab.execute(key(GLFW_KEY_Q, GLFW_MOD_CONTROL));
    EXPECT_EQ(effectsOf<effect::Quit>(lab).size(), 1u);

    // Escape closes the help first, then an error, and only then leaves fullscreen.
    lab.execute(key(GLFW_KEY_F1));
    EXPECT_TRUE(lab.panel().showHelp);
    lab.execute(key(GLFW_KEY_ESCAPE));
    EXPECT_FALSE(lab.panel().showHelp);
    EXPECT_TRUE(effectsOf<effect::LeaveFullscreen>(lab).empty());
    lab.execute(key(GLFW_KEY_ESCAPE));
    EXPECT_EQ(effectsOf<effect::LeaveFullscreen>(lab).size(), 1u);

    // Ctrl+S with an empty File field: an error on screen and on stderr, no file.
    lab.execute(key(GLFW_KEY_S, GLFW_MOD_CONTROL));
    EXPECT_EQ(lab.panel().message, "type a file name in the panel's File field first");
    EXPECT_EQ(lab.panel().messageKind, MessageKind::Error);
    const auto lines = effectsOf<effect::PrintLine>(lab);
    ASSERT_EQ(lines.size(), 1u);
    EXPECT_EQ(lines[0].line, "error: type a file name in the panel's File field first");
}

TEST_F(LabCore, OpeningAModelAsksTheShellToShowItAndABrokenSceneChangesNothing) {
    Lab& lab = labs_[0];
    lab.execute(cmd::Open{GIMBAL_SWORD_GLB});
    const auto shown = effectsOf<effect::ShowModel>(lab);
    ASSERT_EQ(shown.size(), 1u);
    EXPECT_TRUE(shown[0].fit);  // a model of the user's is fitted to the rings
    EXPECT_GT(shown[0].model.triangleCount(), 0u);
    EXPECT_EQ(lab.modelPath(), std::filesystem::absolute(GIMBAL_SWORD_GLB).string());
    EXPECT_EQ(lab.panel().messageKind, MessageKind::Note);

    lab.execute(scriptLine("set beta 45"));
    const std::string before = state(lab);
    const std::string broken = testing::TempDir() + "lab_broken.json";
    std::ofstream(broken) << "{\"euler\": [1, 2";
    lab.execute(cmd::Open{broken});
    EXPECT_EQ(state(lab), before);
    EXPECT_EQ(lab.panel().messageKind, MessageKind::Error);
    EXPECT_EQ(lab.panel().message.rfind(broken + ":", 0), 0u) << lab.panel().message;
    EXPECT_TRUE(effectsOf<effect::ShowModel>(lab).empty());
    std::filesystem::remove(broken);
}

// A preset or tour step that names a built-in model shows it; the next one
// that names none shows the lecturer's own body again (the sword, or the
// model dropped), and a scene saved meanwhile names the aircraft.
TEST_F(LabCore, APresetThatNamesTheAircraftShowsItUntilTheNextPreset) {
    Lab& lab = labs_[0];
    const int aircraft = static_cast<int>(*findPreset("aerospace_pitch_lock"));
    const int lock = static_cast<int>(*findPreset("lock_xyz"));
    const auto shownAfter = [&](const Command& command) {
        lab.execute(command);
        return effectsOf<effect::ShowModel>(lab);
    };
    const std::size_t aircraftTriangles = loadBuiltinModel("aircraft.glb").value().triangleCount();
    const std::size_t swordTriangles = loadBuiltinSword().value().triangleCount();
    ASSERT_NE(aircraftTriangles, swordTriangles);

    auto shown = shownAfter(cmd::Preset{aircraft});
    ASSERT_EQ(shown.size(), 1u);
    EXPECT_EQ(shown[0].model.triangleCount(), aircraftTriangles);
    EXPECT_FALSE(shown[0].fit) << "a built-in model is placed by its known axes";
    EXPECT_EQ(lab.scene().model, "builtin:aircraft");
    EXPECT_EQ(lab.modelShown(), (ModelSource{"", BuiltinModel::Aircraft}));
    EXPECT_EQ(lab.scene().angleNames, AngleNames::Aerospace);
    EXPECT_TRUE(shownAfter(cmd::Preset{aircraft}).empty()) << "already shown";

    shown = shownAfter(cmd::Preset{lock});
    ASSERT_EQ(shown.size(), 1u);
    EXPECT_EQ(shown[0].model.triangleCount(), swordTriangles);
    EXPECT_EQ(lab.scene().model, "");
    EXPECT_EQ(lab.scene().angleNames, AngleNames::Greek);

    // A dropped model stays over a preset without one, gives way to the
    // aircraft and comes back after it, and after a tour step.
    ASSERT_EQ(shownAfter(cmd::Drop{{GIMBAL_SWORD_GLB}}).size(), 1u);
    EXPECT_TRUE(shownAfter(cmd::Preset{lock}).empty());
    EXPECT_EQ(shownAfter(cmd::Preset{aircraft}).at(0).model.triangleCount(), aircraftTriangles);
    const std::string file = std::filesystem::absolute(GIMBAL_SWORD_GLB).string();
    shown = shownAfter(cmd::TourStep{stepAbout("rotation_2d")});
    ASSERT_EQ(shown.size(), 1u);
    EXPECT_TRUE(shown[0].fit);
    EXPECT_EQ(lab.modelPath(), file);

    // Saved while the aircraft shows, the scene names it; opened again, it
    // shows it without reading anything but the scene.
    lab.execute(cmd::Preset{aircraft});
    lab.takeEffects();
    const std::string saved = testing::TempDir() + "lab_aircraft.json";
    lab.execute(cmd::Save{saved});
    const auto written = readSceneFile(saved);
    ASSERT_TRUE(written.ok()) << written.error();
    EXPECT_EQ(written.value().scene.model, "builtin:aircraft");
    EXPECT_EQ(written.value().scene.angleNames, AngleNames::Aerospace);
    EXPECT_TRUE(shownAfter(cmd::Open{saved}).empty());
    EXPECT_EQ(lab.modelShown(), (ModelSource{"", BuiltinModel::Aircraft}));
    // ...and a preset without a model keeps it: an opened scene's body is
    // the lecturer's own, as a dropped model is.
    EXPECT_TRUE(shownAfter(cmd::Preset{lock}).empty());
    EXPECT_EQ(lab.scene().model, "builtin:aircraft");
    std::filesystem::remove(saved);
}

TEST_F(LabCore, ANoteFadesAfterFourSecondsOfWallTimeHoweverFewFramesPassed) {
    Lab& lab = labs_[0];
    lab.note("Saved x.json");
    // An idle window wakes once, 3.9 s later, for one frame: the note stays...
    EXPECT_FALSE(lab.advance(0.25, 3.9));
    EXPECT_EQ(lab.panel().message, "Saved x.json");
    // ...and the next wake after the four seconds ends it, whatever share of
    // that time moves a path.
    EXPECT_TRUE(lab.advance(0.25, 0.2));
    EXPECT_TRUE(lab.panel().message.empty());
    // An error stays until it is dismissed.
    lab.error("broken.json: line 1: expected a value");
    EXPECT_FALSE(lab.advance(0.25, 60.0));
    EXPECT_EQ(lab.panel().messageKind, MessageKind::Error);
    lab.execute(key(GLFW_KEY_ESCAPE));
    EXPECT_TRUE(lab.panel().message.empty());
}

// The tour's lessons that own their views (R², drift, the optimiser, the
// double cover) and its followed paths (matrix LERP, SLERP against Euler
// LERP, S³) show views that do not follow α, β, γ:
// a key or a script line that would move them, or sync or reset the
// quaternion side behind them, changes nothing (the caption stays too), and
// a note says what drives the step.
TEST_F(LabCore, WhereTheAnglesDoNotActTheirKeysChangeNothingAndSaySo) {
    Lab& lab = labs_[0];
    const struct {
        const char* step;
        const char* drivenBy;
    } steps[] = {
        {"rotation_2d", "θ drives"},    {"matrix_drift", "round-off"},          {"optimiser", "iteration"},
        {"matrix_lerp", "path drives"}, {"slerp_vs_euler_lerp", "path drives"}, {"quaternion_sphere", "path drives"},
        {"double_cover", "θ drives"}};
    for (const auto& step : steps) {
        lab.execute(cmd::TourStep{stepAbout(step.step)});
        lab.takeEffects();
        const std::string before = state(lab);
        for (const Command& command :
             {key(GLFW_KEY_Q, 0, true), key(GLFW_KEY_S, 0, true), key(GLFW_KEY_E, 0, true), scriptLine("set alpha 30"),
              scriptLine("move gamma 10"), key(GLFW_KEY_BACKSPACE, 0, true), key(GLFW_KEY_ENTER, 0, true),
              scriptLine("sync"), scriptLine("reset")}) {
            lab.execute(command);
            EXPECT_EQ(state(lab), before) << step.step;
        }
        EXPECT_EQ(lab.panel().messageKind, MessageKind::Note);
        EXPECT_NE(lab.panel().message.find(step.drivenBy), std::string::npos)
            << step.step << ": " << lab.panel().message;
    }
    // The basic rotations' step is moved by them.
    lab.execute(cmd::TourStep{stepAbout("basic_rotations")});
    const double alpha = lab.scene().eulerDeg.x;
    lab.execute(key(GLFW_KEY_Q, 0, true));
    EXPECT_EQ(lab.scene().eulerDeg.x, alpha + kNudgeDeg);
}

double largestDifference(const glm::dmat3& a, const glm::dmat3& b) {
    double largest = 0.0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) largest = std::max(largest, std::abs(a[c][r] - b[c][r]));
    return largest;
}

// The S³ step's ball shows the right view's q: with the path followed it is the
// path's; followed no more, the sliders move the quaternion side, and each
// movement adds where q went to the ball's trail, with its sign (a full turn
// of γ ends at −q). q ← Euler and Reset both start the trail afresh.
TEST_F(LabCore, TheQuaternionSphereStepTrailsTheRightViewsQAsTheSlidersMoveIt) {
    Lab& lab = labs_[0];
    lab.execute(cmd::TourStep{stepAbout("quaternion_sphere")});
    ASSERT_EQ(lab.scene().lesson.kind, LessonKind::QuaternionSphere);
    ASSERT_TRUE(lab.scene().path.enabled);
    lab.execute(key(GLFW_KEY_E, 0, true));
    EXPECT_TRUE(lab.scene().lesson.sphereTrail.empty()) << "the path drives the views";
    lab.execute(scriptLine("path follow off"));
    const Quat start = lab.scene().quatState;
    for (int n = 0; n < 72; ++n) lab.execute(scriptLine("move gamma 5"));
    const std::vector<Quat>& trail = lab.scene().lesson.sphereTrail;
    ASSERT_EQ(trail.size(), 73u) << "where q started, then each movement";
    EXPECT_EQ(trail.front(), start);
    EXPECT_EQ(trail.back(), lab.scene().quatState);
    EXPECT_NEAR(glm::dot(trail.back(), start), -1.0, 1e-9) << "360° of γ take q to −q";
    const FrameDescription frame = describeFrame(lab.scene(), FrameOptions{});
    ASSERT_TRUE(frame.lesson.sphere.hasQ);
    EXPECT_EQ(frame.lesson.sphere.q, lab.scene().quatState);
    const bool trailDrawn = std::any_of(frame.lesson.sphere.curves.begin(), frame.lesson.sphere.curves.end(),
                                        [](const SphereCurve& c) { return c.kind == SphereCurveKind::Trail; });
    EXPECT_TRUE(trailDrawn);
    lab.execute(scriptLine("sync"));
    EXPECT_TRUE(lab.scene().lesson.sphereTrail.empty());
    lab.execute(scriptLine("move alpha 10"));
    EXPECT_EQ(lab.scene().lesson.sphereTrail.size(), 2u);
    lab.execute(scriptLine("reset"));
    EXPECT_TRUE(lab.scene().lesson.sphereTrail.empty());
    // The trail is the lab's, never the file's.
    lab.execute(scriptLine("move alpha 10"));
    EXPECT_EQ(sceneToJson(lab.scene()).find("trail\": ["), std::string::npos);
}

// The double cover's step turns both swords by its own θ: 360° is the same rotation as 0°
// with q = −1, 720° is q = 1 again.
TEST_F(LabCore, TheDoubleCoverStepTurnsBothSwordsByItsThetaAndNegatesQAtAFullTurn) {
    Lab& lab = labs_[0];
    lab.execute(cmd::TourStep{stepAbout("double_cover")});
    ASSERT_EQ(lab.scene().lesson.kind, LessonKind::QuaternionSphere);
    ASSERT_EQ(lab.scene().lesson.sphereSource, SphereSource::Turn);
    const auto at = [&](double thetaDeg) {
        LessonState lesson = lab.scene().lesson;
        lesson.angleDeg = thetaDeg;
        lab.execute(cmd::SetLesson{lesson});
        return describeFrame(lab.scene(), FrameOptions{});
    };
    const FrameDescription home = at(0.0);
    const FrameDescription once = at(360.0);
    const FrameDescription twice = at(720.0);
    for (const FrameDescription* frame : {&once, &twice}) {
        EXPECT_LT(largestDifference(frame->quat.bodyRotation, home.quat.bodyRotation), 1e-12);
        EXPECT_LT(largestDifference(frame->euler.bodyRotation, home.euler.bodyRotation), 1e-12);
    }
    EXPECT_NEAR(home.lesson.sphere.q.w, 1.0, 1e-15);
    EXPECT_NEAR(once.lesson.sphere.q.w, -1.0, 1e-15);
    EXPECT_NEAR(twice.lesson.sphere.q.w, 1.0, 1e-15);
    const FrameDescription quarter = at(90.0);
    EXPECT_LT(largestDifference(quarter.euler.bodyRotation, quarter.quat.bodyRotation), 1e-12)
        << "both swords turn by θ";
    EXPECT_LT(largestDifference(quarter.quat.bodyRotation, rotZ(degToRad(90.0))), 1e-12) << "about z";
}

// The drift step with float's own round-off: the panel's q readout and the view's
// ‖RᵀR − I‖ are one number written one way (the panel said 0.000 while the
// view said 7.63e-05).
TEST_F(LabCore, TheDriftStepsPanelAndViewWriteTheSameError) {
    Lab& lab = labs_[0];
    lab.execute(cmd::TourStep{stepAbout("matrix_drift")});
    ASSERT_EQ(lab.scene().lesson.kind, LessonKind::Drift);
    for (const double roundoffScale : {0.0, 1e5}) {
        LessonState lesson = lab.scene().lesson;
        lesson.driftRoundoffScale = roundoffScale;
        lab.execute(cmd::SetLesson{lesson});
        const FrameDescription frame = describeFrame(lab.scene(), FrameOptions{});
        ASSERT_FALSE(frame.euler.forms.isRotation);
        ASSERT_FALSE(frame.euler.readout.empty());
        // "‖RᵀR − I‖ = 7.63e-05   det …": the number after "= ".
        const std::string& view = frame.euler.readout[0];
        const std::size_t at = view.find("= ");
        ASSERT_NE(at, std::string::npos) << view;
        const std::string number = view.substr(at + 2, view.find(' ', at + 2) - at - 2);
        const std::string panel = notARotationReadout(frame.euler.forms.matrix);
        EXPECT_NE(panel.find(" " + number), std::string::npos)
            << "round-off × " << roundoffScale << ": the view says " << view << ", the panel " << panel;
    }
}

// A preset's or a step's title and caption describe its set-up: the moves
// they invite keep them, leaving the set-up clears them (they described the
// preset after Reset both or another sequence).
TEST_F(LabCore, TheCaptionStaysForTheMovesItInvitesAndGoesWhenTheSetUpIsLeft) {
    Lab& lab = labs_[0];
    const auto captioned = [&] { return !lab.scene().title.empty() && !lab.scene().caption.empty(); };
    const Command invited[] = {key(GLFW_KEY_Q), key(GLFW_KEY_E),          key(GLFW_KEY_ENTER),
                               key(GLFW_KEY_B), scriptLine("orbit 40 0"), scriptLine("set gamma 12")};
    const Command leaving[] = {key(GLFW_KEY_BACKSPACE), key(GLFW_KEY_I), scriptLine("sequence ZXZ"),
                               scriptLine("path follow on")};
    for (const Command& leave : leaving) {
        lab.execute(cmd::Preset{1});  // the lock in XYZ
        ASSERT_TRUE(captioned());
        for (const Command& move : invited) lab.execute(move);
        EXPECT_TRUE(captioned()) << "a move the caption invites cleared it";
        lab.execute(leave);
        EXPECT_EQ(lab.scene().title, "");
        EXPECT_EQ(lab.scene().caption, "");
    }
    // Along a path: t and playing keep the step's words, another path does not.
    for (const Command& leave : {scriptLine("path interpolation slerp"), scriptLine("path b 10 20 30"),
                                 scriptLine("path capture a"), scriptLine("path follow off")}) {
        lab.execute(cmd::TourStep{stepAbout("matrix_lerp")});
        lab.execute(scriptLine("path t 0.25"));
        lab.execute(scriptLine("path play"));
        EXPECT_TRUE(captioned());
        lab.execute(leave);
        EXPECT_FALSE(captioned());
    }
    // A lesson's own rows are what its caption invites.
    lab.execute(cmd::TourStep{stepAbout("matrix_drift")});
    LessonState lesson = lab.scene().lesson;
    lesson.driftRoundoffScale = 0.0;
    lab.execute(cmd::SetLesson{lesson});
    EXPECT_TRUE(captioned());
}

// The composition step plays the lecture's two moves with the t its caption names: at
// t = 2 the left view ends at q1·q0 (move 2 about world x), the right at
// q0·q1 (about the sword's own x); the sliders' keys turn neither.
TEST_F(LabCore, TheCompositionStepPlaysBothOrdersWithTheTItNames) {
    Lab& lab = labs_[0];
    lab.execute(cmd::TourStep{stepAbout("composition")});
    ASSERT_NE(lab.scene().caption.find("Drag t"), std::string::npos) << lab.scene().caption;
    ASSERT_EQ(lab.scene().lesson.kind, LessonKind::Composition);
    LessonState lesson = lab.scene().lesson;
    lesson.compositionT = 2.0;
    lab.execute(cmd::SetLesson{lesson});
    const Quat q0 = quatAbout(Axis::Y, degToRad(90.0));
    const Quat q1 = quatAbout(Axis::X, degToRad(-30.0));
    const Quat q1q0 = canonical(hamilton(q1, q0));
    const Quat q0q1 = canonical(hamilton(q0, q1));
    for (int i = 0; i < 2; ++i) {
        const FrameDescription frame = describeFrame(lab.scene(), FrameOptions{});
        EXPECT_LT(angleBetween(frame.euler.forms.q, q1q0), 1e-9);
        EXPECT_LT(angleBetween(frame.quat.forms.q, q0q1), 1e-9);
        for (int k = 0; k < 6; ++k) lab.execute(key(GLFW_KEY_A, 0, true));
    }
    EXPECT_GT(angleBetween(q1q0, q0q1), 0.1) << "the two products are one orientation";
}

// The composition step's Play runs t on at kCompositionPlaySpeed through both moves and
// stops at 2; the window keeps drawing while it plays.
TEST_F(LabCore, TheCompositionStepPlaysItsTToTheEnd) {
    Lab& lab = labs_[0];
    lab.execute(cmd::TourStep{stepAbout("composition")});
    LessonState lesson = lab.scene().lesson;
    lesson.compositionT = 0.0;
    lesson.compositionPlaying = true;
    lab.execute(cmd::SetLesson{lesson});
    EXPECT_TRUE(isPlaying(lab.scene()));
    lab.advance(1.0, 1.0);
    EXPECT_DOUBLE_EQ(lab.scene().lesson.compositionT, kCompositionPlaySpeed);
    lab.advance(2.5, 2.5);
    EXPECT_DOUBLE_EQ(lab.scene().lesson.compositionT, 1.75);
    EXPECT_TRUE(isPlaying(lab.scene()));
    lab.advance(1.0, 1.0);
    EXPECT_EQ(lab.scene().lesson.compositionT, 2.0) << "it stops at the end of move 2";
    EXPECT_FALSE(isPlaying(lab.scene()));
    EXPECT_FALSE(lab.scene().path.playing) << "the path is not what plays";
}

// The quaternion step says ‖q‖ stays 1: the right view says so beside q, after the moves
// the caption asks for.
TEST_F(LabCore, TheQuaternionStepShowsTheNormItTalksAbout) {
    Lab& lab = labs_[0];
    lab.execute(cmd::TourStep{stepAbout("quaternions")});
    ASSERT_NE(lab.scene().caption.find("‖q‖"), std::string::npos);
    for (int i = 0; i < 7; ++i) lab.execute(key(GLFW_KEY_E, 0, true));
    const FrameDescription frame = describeFrame(lab.scene(), FrameOptions{});
    EXPECT_NE(std::find(frame.quat.readout.begin(), frame.quat.readout.end(), "‖q‖ = 1.000000"),
              frame.quat.readout.end());
}

// The axis-angle step gives something to do: Q, and the right sword's r does not move by
// the 5° about x that Q turned it (Euler vectors do not add). Its readout
// said so before the press: log(R₂·R₁) is where Q takes r, r₁ + r₂ is not.
TEST_F(LabCore, TheAxisAngleStepsKeyShowsThatEulerVectorsDoNotAdd) {
    Lab& lab = labs_[0];
    lab.execute(cmd::TourStep{stepAbout("axis_angle")});
    ASSERT_NE(lab.scene().caption.find("Press Q"), std::string::npos);
    const FrameDescription first = describeFrame(lab.scene(), FrameOptions{});
    const glm::dvec3 before = first.quat.forms.rotationVector;
    const VectorSum predicted = vectorSum(first.quat.forms.q);
    for (const char* line : {"r₁ + r₂ = (", "log(R₂·R₁) = ("}) {
        EXPECT_TRUE(std::any_of(first.quat.readout.begin(), first.quat.readout.end(),
                                [&](const std::string& shown) { return shown.rfind(line, 0) == 0; }))
            << "no readout line \"" << line << "…\"";
    }
    lab.execute(key(GLFW_KEY_Q, 0, true));
    const glm::dvec3 after = describeFrame(lab.scene(), FrameOptions{}).quat.forms.rotationVector;
    const glm::dvec3 turn(degToRad(kNudgeDeg), 0.0, 0.0);
    EXPECT_EQ(kNudgeDeg, kVectorSumStepDeg);  // the caption's r₂ = 5° about x
    EXPECT_GT(glm::length(after - before - turn), 0.01) << "r changed by the turn's own r";
    EXPECT_GT(glm::length(after - before), 0.01) << "Q did not turn the right sword";
    EXPECT_NEAR(glm::length(after - predicted.composed), 0.0, 1e-9) << "log(R₂·R₁) is not where Q took r";
    EXPECT_GT(glm::length(predicted.sum - predicted.composed), 0.01);
}

// The lock step's words against its picture: at the lock the outer and middle rings
// lie in one plane (the inner ring's axis lies along the outer ring's), not
// the outer and the inner.
TEST_F(LabCore, TheLockStepNamesTheRingsThatShareAPlane) {
    Lab& lab = labs_[0];
    lab.execute(cmd::TourStep{stepAbout("gimbal_lock")});
    const std::string& caption = lab.scene().caption;
    EXPECT_NE(caption.find("outer and middle rings share one plane"), std::string::npos) << caption;
    EXPECT_NE(caption.find("inner ring's axis (z) lies along the outer ring's (x)"), std::string::npos) << caption;
    const FrameDescription frame = describeFrame(lab.scene(), FrameOptions{});
    glm::vec3 normal[3];
    for (const DrawItem& item : frame.euler.items) {
        // A ring's mesh lies around its model z: the plane's normal.
        const int k = item.mesh == MeshKind::RingOuter    ? 0
                      : item.mesh == MeshKind::RingMiddle ? 1
                      : item.mesh == MeshKind::RingInner  ? 2
                                                          : -1;
        if (k >= 0) normal[k] = glm::normalize(glm::vec3(item.transform[2]));
    }
    EXPECT_NEAR(std::abs(glm::dot(normal[0], normal[1])), 1.0f, 1e-5f) << "outer and middle are not coplanar";
    EXPECT_LT(std::abs(glm::dot(normal[0], normal[2])), 0.99f) << "outer and inner are coplanar";
}

// The matrix LERP step's words against its numbers: halfway the matrix LERP takes the
// sword (its unit x, along ŷ at A) to the lecture's R·u = (0, 0.5, −0.5) of
// length √0.5; the unit z shrinks too and the unit y keeps its length.
TEST_F(LabCore, TheMatrixLerpStepSaysWhatShrinks) {
    Lab& lab = labs_[0];
    lab.execute(cmd::TourStep{stepAbout("matrix_lerp")});
    const std::string& caption = lab.scene().caption;
    EXPECT_NE(caption.find("(0, 0.5, −0.5)"), std::string::npos) << caption;
    EXPECT_NE(caption.find("unit x and z shrink, y keeps 1"), std::string::npos) << caption;
    EXPECT_EQ(caption.find("shrinks ŷ"), std::string::npos) << caption;
    const FrameDescription frame = describeFrame(lab.scene(), FrameOptions{});
    const glm::dvec3 sword = frame.quat.bodyRotation * glm::dvec3(1.0, 0.0, 0.0);
    EXPECT_NEAR(sword.x, 0.0, 1e-12);
    EXPECT_NEAR(sword.y, 0.5, 1e-12);
    EXPECT_NEAR(sword.z, -0.5, 1e-12);
    ASSERT_GE(frame.quat.readout.size(), 2u);
    EXPECT_EQ(frame.quat.readout[1], "x 0.707  y 1.000  z 0.707");
}

TEST_F(LabCore, APlayingPathMovesByThePlaySecondsOnly) {
    Lab& lab = labs_[0];
    lab.execute(scriptLine("path a 0 0 0"));
    lab.execute(scriptLine("path b 90 0 0"));
    lab.execute(scriptLine("path play"));
    const double speed = lab.scene().path.speed;
    lab.advance(0.25, 10.0);  // a stall of 10 s: the path moves by a capped frame
    EXPECT_DOUBLE_EQ(lab.scene().path.t, speed * 0.25);
}

// The quaternion-LERP step (found by its lesson): its keyframes 21° apart
// go the long way as shipped; its rows' SetLesson takes the shorter arc and
// moves t, while α, β, γ leave the step as it is.
TEST_F(LabCore, TheQuaternionLerpStepsToggleTakesTheShorterArc) {
    Lab& lab = labs_[0];
    const int step = tourStepOf(LessonKind::QuatLerp);
    lab.execute(cmd::TourStep{step});
    ASSERT_EQ(lab.scene().lesson.kind, LessonKind::QuatLerp);
    EXPECT_NEAR(describeLesson(lab.scene()).quatLerp.wholeDeg, 339.0, 1e-9);
    LessonState lesson = lab.scene().lesson;
    lesson.lerpShorterArc = true;
    lesson.lerpT = 0.5;
    lesson.kind = LessonKind::None;  // the kind stays the step's
    lab.execute(cmd::SetLesson{lesson});
    ASSERT_EQ(lab.scene().lesson.kind, LessonKind::QuatLerp);
    const QuatLerpLesson shorter = describeLesson(lab.scene()).quatLerp;
    EXPECT_NEAR(shorter.wholeDeg, 21.0, 1e-9);
    EXPECT_NEAR(shorter.slerpTurnedDeg, 10.5, 1e-9);
    const glm::dmat3 before = quatViewRotation(lab.scene());
    lab.execute(cmd::SetSlider{0, 40.0});
    EXPECT_EQ(quatViewRotation(lab.scene()), before) << "the lesson owns the views";
}

// The Hamilton step (found by its lesson): as shipped a·b and b·a are 120°
// apart; its rows' SetLesson giving b a's axis makes them agree, four zeros
// for a leave both swords at b, and α, β, γ leave the step as it is.
TEST_F(LabCore, TheHamiltonStepsProductsAgreeOnASharedAxisAndAZeroFallsBack) {
    Lab& lab = labs_[0];
    const int step = tourStepOf(LessonKind::Hamilton);
    lab.execute(cmd::TourStep{step});
    ASSERT_EQ(lab.scene().lesson.kind, LessonKind::Hamilton);
    EXPECT_NEAR(describeLesson(lab.scene()).hamilton.apartDeg, 120.0, 1e-9);
    LessonState lesson = lab.scene().lesson;
    lesson.hamiltonB.axis = lesson.hamiltonA.axis;
    lab.execute(cmd::SetLesson{lesson});
    EXPECT_TRUE(describeLesson(lab.scene()).hamilton.commute);
    lesson.hamiltonB.axis = {1.0, 0.0, 0.0};
    lesson.hamiltonA.asNumbers = true;
    lesson.hamiltonA.numbers = Quat(0.0, 0.0, 0.0, 0.0);
    lab.execute(cmd::SetLesson{lesson});
    const HamiltonLesson zero = describeLesson(lab.scene()).hamilton;
    EXPECT_FALSE(zero.a.usable);
    const glm::dmat3 byB = quatToMatrix(enteredQuatOf(lesson.hamiltonB));
    EXPECT_EQ(quatViewRotation(lab.scene()), byB);
    EXPECT_EQ(describeFrame(lab.scene(), FrameOptions{}).euler.bodyRotation, byB);
    const glm::dmat3 before = quatViewRotation(lab.scene());
    lab.execute(cmd::SetSlider{0, 40.0});
    EXPECT_EQ(quatViewRotation(lab.scene()), before) << "the lesson owns the views";
}

TEST_F(LabCore, WhatIsDerivedIsWorkedOutWhenItsInputsChangeNotWhileDrawing) {
    Lab& lab = labs_[0];
    // The optimiser lesson: its runs come with the tour step.
    const int step = tourStepOf(LessonKind::Optimiser);
    lab.execute(cmd::TourStep{step});
    ASSERT_EQ(lab.scene().lesson.kind, LessonKind::Optimiser);
    const OptimiserRuns* runs = lab.scene().lesson.optimiserRuns.get();
    ASSERT_NE(runs, nullptr);
    EXPECT_TRUE(runs->matches(lab.scene().lesson));
    // A frame described from the Scene uses them as they are.
    describeFrame(lab.scene(), FrameOptions{});
    lab.execute(cmd::SetSlider{0, 10.0});
    EXPECT_EQ(lab.scene().lesson.optimiserRuns.get(), runs);
    // Another method: run again, once, when it is chosen.
    LessonState gaussNewton = lab.scene().lesson;
    gaussNewton.optimiserGaussNewton = true;
    lab.execute(cmd::SetLesson{gaussNewton});
    ASSERT_NE(lab.scene().lesson.optimiserRuns.get(), runs);
    EXPECT_TRUE(lab.scene().lesson.optimiserRuns->gaussNewton);

    // A path: its plot follows the keyframes, not t.
    lab.execute(scriptLine("preset path_euler_vs_slerp"));
    const PathMeasures* measures = lab.scene().path.measures.get();
    ASSERT_NE(measures, nullptr);
    lab.execute(scriptLine("path t 0.75"));
    EXPECT_EQ(lab.scene().path.measures.get(), measures);
    lab.execute(scriptLine("path b 10 20 30"));
    ASSERT_NE(lab.scene().path.measures.get(), measures);
    EXPECT_EQ(lab.scene().path.measures->keyBDeg, glm::dvec3(10, 20, 30));
    EXPECT_EQ(lab.scene().path.measures->totals.geodesicDeg, measurePath(lab.scene()).geodesicDeg);
}

TEST(LabStart, TheBuiltInSwordIsShownUnfittedUnderTheProgramsTitle) {
    Lab lab;
    ASSERT_TRUE(lab.start("", "").ok());
    std::vector<Effect> effects = lab.takeEffects();
    ASSERT_EQ(effects.size(), 2u);
    ASSERT_TRUE(std::holds_alternative<effect::ShowModel>(effects[0]));
    EXPECT_FALSE(std::get<effect::ShowModel>(effects[0]).fit);
    ASSERT_TRUE(std::holds_alternative<effect::SetTitle>(effects[1]));
    EXPECT_EQ(std::get<effect::SetTitle>(effects[1]).title, "Gimbal Lab");
    EXPECT_EQ(lab.modelPath(), "");

    // A plain start says what to do first, and where the keys are.
    EXPECT_NE(lab.scene().caption.find("Drag β"), std::string::npos) << lab.scene().caption;
    EXPECT_NE(lab.scene().caption.find("F1: keys"), std::string::npos) << lab.scene().caption;

    Lab missing;
    const auto failed = missing.start("/nonexistent/scene.json", "");
    ASSERT_FALSE(failed.ok());
    EXPECT_EQ(failed.error(), "/nonexistent/scene.json: file not found");
    EXPECT_TRUE(missing.takeEffects().empty());
}

}  // namespace
}  // namespace gimbal
