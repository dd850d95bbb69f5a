// app.h — gimbal-lab, the interactive lecture window: a GLFW window, the
// shared renderer (render/picture.h) and the control panel
// (ui/control_panel.h) over one Scene.
//
// Features: both views driven by the sliders (the quaternion side by slider
// movements: scene/scene_edit.h); camera orbit, zoom and reset with the
// mouse; keyboard shortcuts with a help overlay (keys.h); fullscreen; a UI
// scale that follows the window, the monitor's content scale and
// --ui-scale; presets; scenes opened, saved (atomically) and dropped on the
// window, models dropped or given with --model, each broken file shown as
// an error while the state and model stay; PNG screenshots; drawing only
// when something changes or moves; scripted input with an orientation dump,
// --frames/--screenshot and --bench-frames for tests and timing.
//
// Exit status: 0 on success, 1 for a runtime failure (no display, GL setup,
// a file given on the command line, a screenshot that cannot be written),
// 2 for a bad command line or script; one line on stderr for each.
#pragma once

#include "app/command_line.h"

namespace gimbal {

int runLectureWindow(const AppOptions& options);

}  // namespace gimbal
