// commands.h — everything gimbal-lab can be asked to do, each as its own
// type, parsed once where it comes from (a key, the panel, a script line, a
// dropped file) and carried out in one place (app/lab.h). A slider dragged
// in the panel, Q pressed, "move alpha 5" in a script: the same command, the
// same code, the same Scene. No GL, no GLFW, no ImGui here.
#pragma once

#include "core/conventions.h"
#include "core/euler.h"
#include "scene/scene.h"
#include "scene/scene_edit.h"

#include <glm/vec3.hpp>

#include <functional>
#include <string>
#include <variant>
#include <vector>

namespace gimbal {

// A key as the window reports it: a GLFW_KEY_* code and GLFW_MOD_* bits
// (app/keys.h maps them), or a character for keys known by it ('?').
struct KeyPress {
    int key = -1;
    int mods = 0;
    unsigned int codepoint = 0;
};

namespace cmd {

// The orientation.
struct SetSlider {
    int slider = 0;
    double deg = 0.0;
};
// slider += deg, kept inside its range unless beyondRange (a script's move
// may step β past a lock on purpose).
struct NudgeSlider {
    int slider = 0;
    double deg = 0.0;
    bool beyondRange = false;
};
struct SetSequence {
    EulerSeq sequence;
};
struct SetSliderAxes {
    SliderAxes axes = SliderAxes::World;
};
struct ToggleSliderAxes {};
struct ToggleFrame {};  // intrinsic ↔ extrinsic
struct SyncQuatToEuler {};
struct ResetOrientation {};
// Numbers typed in another tool's form (core/conventions.h, fromTool): three
// angles in the tool's unit and variant, or four quaternion numbers
// (x, y, z, w) for a tool that writes one. Both sides take the orientation:
// the quaternion side exactly, the sliders its angles read back in the
// scene's sequence (the reverse of q ← Euler). A bad number changes nothing.
struct SetOrientationFromTool {
    Tool tool = Tool::ThreeJs;
    std::string variant;  // "" for the tool's default
    std::vector<double> numbers;
};
// A tour step's own parameters (θ, the drift, the optimiser's settings).
struct SetLesson {
    LessonState lesson;
};

// Presets and the lecture tour (indices from 0).
struct Preset {
    int index = 0;
};
struct NextPreset {};
struct PreviousPreset {};
struct ToggleTour {};  // on at the step last shown, or off
struct NextStep {};  // starts the tour when off
struct PreviousStep {};
struct TourStep {
    int index = 0;
};

// The path between keyframes A and B.
struct FollowPath {
    bool on = true;
};
struct SetKeyframe {
    Keyframe which = Keyframe::A;
    glm::dvec3 deg{0.0};
};
struct CaptureKeyframe {
    Keyframe which = Keyframe::A;
};
struct SetPathT {
    double t = 0.0;
};
struct PlayPath {
    bool play = true;
};
struct SetPathLoop {
    bool loop = true;
};
struct SetPathSpeed {
    double perSecond = 0.25;
};
struct SetInterpolation {
    PathInterpolation interpolation = PathInterpolation::Slerp;
};

// Files: "" for the file named in the panel's File field.
struct Open {
    std::string path;
};  // a scene (.json) or a model (.glb, .gltf)
struct Drop {
    std::vector<std::string> paths;
};
struct Save {
    std::string path;
};
struct Screenshot {
    std::string path;
};  // "" for gimbal-lab-<time>.png

// The camera of both views.
struct SetCamera {
    double yawDeg = 0.0;
    double pitchDeg = 0.0;
    double distance = 1.0;
};
struct Orbit {
    double dx = 0.0;
    double dy = 0.0;
};  // a mouse drag, pixels
struct Zoom {
    double steps = 0.0;
};  // wheel steps, positive closer
struct ResetCamera {};

// The window.
struct Key {
    KeyPress press;
};  // handled as if it were pressed
struct Wait {
    int frames = 1;
};  // frames with nothing else (scripts)
struct TogglePanel {};
struct ToggleCaption {};
struct ToggleHelp {};
struct ToggleFullscreen {};
struct DismissMessage {};
struct Escape {};  // closes the help, else dismisses an error, else leaves fullscreen
struct ScaleUi {
    double factor = 1.0;
};
// The colours (scene.h's Palette): set one, or go on to the next (V).
struct SetPalette {
    Palette palette = Palette::Standard;
};
struct NextPalette {};
struct Quit {};

}  // namespace cmd

using Command =
    std::variant<cmd::SetSlider, cmd::NudgeSlider, cmd::SetSequence, cmd::SetSliderAxes, cmd::ToggleSliderAxes,
                 cmd::ToggleFrame, cmd::SyncQuatToEuler, cmd::ResetOrientation, cmd::SetOrientationFromTool,
                 cmd::SetLesson, cmd::Preset, cmd::NextPreset, cmd::PreviousPreset, cmd::ToggleTour, cmd::NextStep,
                 cmd::PreviousStep, cmd::TourStep, cmd::FollowPath, cmd::SetKeyframe, cmd::CaptureKeyframe,
                 cmd::SetPathT, cmd::PlayPath, cmd::SetPathLoop, cmd::SetPathSpeed, cmd::SetInterpolation, cmd::Open,
                 cmd::Drop, cmd::Save, cmd::Screenshot, cmd::SetCamera, cmd::Orbit, cmd::Zoom, cmd::ResetCamera,
                 cmd::Key, cmd::Wait, cmd::TogglePanel, cmd::ToggleCaption, cmd::ToggleHelp, cmd::ToggleFullscreen,
                 cmd::DismissMessage, cmd::Escape, cmd::ScaleUi, cmd::SetPalette, cmd::NextPalette, cmd::Quit>;

// Where the panel sends what the lecturer asked for; the lab carries it out
// at once, so the frame being drawn shows it.
using CommandSink = std::function<void(const Command&)>;

}  // namespace gimbal
