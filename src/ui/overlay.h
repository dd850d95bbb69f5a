// overlay.h — the text and 2D marks drawn over the 3D views: each view's
// heading and readout, the lock meter and its sentence, 3D labels, a small
// world-axes gizmo, and the scene's title and caption.
//
// Draws into ImGui's background draw list between ImGui::NewFrame() and
// ImGui::Render(), so the renderer puts it on top of the 3D picture in the
// window and in headless images alike. No GL here.
#pragma once

#include "scene/frame.h"
#include "ui/ui_context.h"

namespace gimbal {

void drawOverlay(const FrameDescription& frame, const UiFonts& fonts, float uiScale);

}  // namespace gimbal
