// im_color.h — the picture's colours (frame.h, linear RGBA in [0, 1]) as the
// packed colours of ImGui's draw lists.
#pragma once

#include <imgui.h>

#include <glm/vec4.hpp>

namespace gimbal {

inline ImU32 imColor(const glm::vec4& c, float alpha = 1.0f) {
    return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, c.a * alpha));
}

}  // namespace gimbal
