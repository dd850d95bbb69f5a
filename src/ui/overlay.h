// overlay.h — the text and 2D marks drawn over the picture: each view's
// heading and readout, the lock meter, 3D labels, a small world-axes gizmo,
// the tour's step badge, the lesson's picture, and in the caption band the
// scene's title and caption (or, when there is none, the lock sentence).
//
// One layout places all of it: fixed places first (text blocks, badge,
// meter, gizmo, caption, lesson), then each label at the first free spot
// around its point. What finds no room is left out rather than drawn over
// something else; every box drawn is returned, so tests can check that no
// two overlap and none leaves its area.
//
// Draws into ImGui's background draw list between ImGui::NewFrame() and
// ImGui::Render(), so the renderer puts it on top of the 3D picture in the
// window and in headless images alike. No GL here.
#pragma once

#include "scene/frame.h"
#include "ui/lesson_draw.h"
#include "ui/ui_context.h"

#include <string>
#include <vector>

namespace gimbal {

struct OverlayExtras {
    std::string badge;  // "Step 3 / 11" in the right view's top right corner; empty: none
};

std::vector<OverlayBox> drawOverlay(const FrameDescription& frame, const UiFonts& fonts, float uiScale,
                                    const OverlayExtras& extras = {});

// The caption band's text: the title and caption in one line of prose.
std::string captionText(const std::string& title, const std::string& caption);
// The most lines the caption band holds; a longer caption is shortened.
inline constexpr int kMaxCaptionLines = 4;
// The band's height for `lines` lines of body text at UI scale `s`.
int captionBandHeight(int lines, float s);

}  // namespace gimbal
