// im_color.h — the picture's colours (frame.h, linear RGBA in [0, 1]) as the
// packed colours of ImGui's draw lists.
#pragma once

#include <imgui.h>

#include <glm/vec4.hpp>

#include "scene/frame.h"

namespace gimbal {

// The colours of text and marks over the picture and in the panel, for
// one theme (scene/frame.h). Body text keeps at least 7:1 contrast against
// what it stands on (tests/picture/test_contrast.cpp).
struct Ink {
    ImU32 text;  // over the views: headings, the caption
    ImU32 dimText;  // over the views: readouts, labels of meters and plots
    ImU32 shadow;  // text's one-pixel drop shadow (a light halo in the light theme)
    ImU32 grid;  // the faint grid lines of plots
    ImU32 box;  // behind the caption, the lesson's matrix and plots
    ImU32 plate;  // behind each line of body text over the views
    ImVec4 panelDim;  // the panel's secondary text: labels, units, scales
    ImVec4 lockText;  // "lock" in the readouts
    ImVec4 jumpText;  // a jump of the extracted angles, the shortcut keys in the help
    ImVec4 tabChosen;  // the panel's chosen tab
};

const Ink& inkFor(Theme theme);
// The ink of the UI context alive now (ui_context.h makes one at a time,
// as ImGui has one current context and style).
const Ink& ink();

inline ImU32 imColor(const glm::vec4& c, float alpha = 1.0f) {
    return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, c.a * alpha));
}

}  // namespace gimbal
