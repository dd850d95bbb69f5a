// state_panel.h — the read-only part of the control panel: for each view,
// the live rotation as a matrix, a quaternion (w, x, y, z), axis-angle, a
// rotation vector, and Euler angles re-extracted in the scene's sequence
// with the gimbal-lock flag.
//
// An ImGui window filling frame.panel; call between NewFrame() and Render().
// No GL here.
#pragma once

#include "scene/frame.h"
#include "ui/ui_context.h"

namespace gimbal {

void drawStatePanel(const Scene& scene, const FrameDescription& frame, const UiFonts& fonts);

}  // namespace gimbal
