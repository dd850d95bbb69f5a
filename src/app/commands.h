// commands.h — everything the lecture window can be asked to do, as one
// small value type.
//
// Keys, the mouse wheel, dropped files, the panel's buttons and scripted
// input (script.h) all become Commands, and the app carries every one out in
// the same function, so a test driving the window through a script goes
// through the code a lecturer's key press does. No GL, no GLFW here.
#pragma once

#include <string>
#include <vector>

namespace gimbal {

enum class CommandKind {
    SetSlider,        // slider = value (degrees)
    NudgeSlider,      // slider += value (degrees), kept inside its range unless beyondRange
    SetSequence,      // text: "XYZ", "zxz", ...
    SetSliderAxes,    // text: "world" or "body"
    ToggleSliderAxes,
    ToggleFrame,      // intrinsic ↔ extrinsic
    SyncQuatToEuler,
    ResetOrientation,
    Preset,           // count: index from 0, or text: a preset's file name
    NextPreset,
    PreviousPreset,
    ToggleTour,       // the lecture tour on (at the step last shown) / off
    NextStep,         // the tour's next / previous step (starts the tour when off)
    PreviousStep,
    TourStep,         // count: a tour step by index from 0
    FollowPath,       // count: 1 on, 0 off (scene_edit.h followPath)
    SetKeyframe,      // slider: 0 for A, 1 for B; x, y, value: its three angles (degrees)
    CaptureKeyframe,  // slider: 0 for A, 1 for B; takes the current orientation
    SetPathT,         // value: t in [0, 1]
    PlayPath,         // count: 1 play, 0 pause
    SetInterpolation, // text: "slerp", "nlerp", "lerp" or "matrix_lerp"
    Open,             // paths[0]: a scene (.json) or a model (.glb, .gltf)
    Drop,             // paths: files dropped on the window
    Save,             // paths[0]
    SetCamera,        // x = yaw°, y = pitch°, value = distance
    Orbit,            // x, y: a mouse drag in pixels
    Zoom,             // value: wheel steps, positive closer
    ResetCamera,
    Key,              // text: a key name, handled as if it were pressed
    Wait,             // count: frames to draw doing nothing else
    TogglePanel,
    ToggleCaption,    // the scene's title and caption on / off
    ToggleHelp,
    ToggleFullscreen,
    Screenshot,       // paths: empty for gimbal-lab-<time>.png, else the file
    DismissMessage,   // the error banner's button
    Escape,           // closes the help, else dismisses an error, else leaves fullscreen
    ScaleUi,          // value: factor on the UI scale (Ctrl+= and Ctrl+-)
    Quit,
};

struct Command {
    CommandKind kind = CommandKind::Wait;
    int slider = 0;
    int count = 0;
    double value = 0.0;
    double x = 0.0;
    double y = 0.0;
    bool beyondRange = false;  // NudgeSlider from a script: may step past the slider's ends
    std::string text;
    std::vector<std::string> paths;
    std::string source;  // the script line, or a description, for the dump and messages
};

}  // namespace gimbal
