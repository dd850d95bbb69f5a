#include "ui/overlay.h"

#include <imgui.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace gimbal {

namespace {

ImU32 toColor(const glm::vec4& c, float alpha = 1.0f) {
    return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, c.a * alpha));
}

const ImU32 kText = IM_COL32(232, 236, 242, 255);
const ImU32 kDimText = IM_COL32(170, 178, 192, 255);
const ImU32 kShadow = IM_COL32(0, 0, 0, 160);

// Text with a one-pixel shadow, readable over any part of the picture.
void text(ImDrawList* list, ImFont* font, float size, ImVec2 at, ImU32 color, const std::string& s,
          float wrapWidth = 0.0f) {
    list->AddText(font, size, ImVec2(at.x + 1.0f, at.y + 1.0f), kShadow, s.c_str(), nullptr, wrapWidth);
    list->AddText(font, size, at, color, s.c_str(), nullptr, wrapWidth);
}

// World point to pixel position; false when behind the camera.
bool project(const ViewDescription& view, const glm::vec3& world, ImVec2& out) {
    const glm::vec4 clip = view.projection * view.view * glm::vec4(world, 1.0f);
    if (clip.w <= 1e-4f) return false;
    const glm::vec3 ndc = glm::vec3(clip) / clip.w;
    out.x = static_cast<float>(view.viewport.x) + (ndc.x * 0.5f + 0.5f) * static_cast<float>(view.viewport.z);
    out.y = static_cast<float>(view.viewport.y) + (0.5f - ndc.y * 0.5f) * static_cast<float>(view.viewport.w);
    return true;
}

void drawAxesGizmo(ImDrawList* list, const ViewDescription& view, const UiFonts& fonts, float s, float bottom) {
    const ImVec2 origin(static_cast<float>(view.viewport.x) + 46.0f * s, bottom - 46.0f * s);
    const glm::mat3 rotation(view.view);
    std::array<int, 3> order{0, 1, 2};
    // Far axes first, so the nearest is drawn on top.
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return (rotation * glm::vec3(a == 0, a == 1, a == 2)).z <
                                         (rotation * glm::vec3(b == 0, b == 1, b == 2)).z; });
    const char* names[3] = {"x", "y", "z"};
    for (int axis : order) {
        const glm::vec3 d = rotation * glm::vec3(axis == 0, axis == 1, axis == 2);
        const ImVec2 tip(origin.x + d.x * 30.0f * s, origin.y - d.y * 30.0f * s);
        const ImU32 color = toColor(axisColor(static_cast<Axis>(axis)));
        list->AddLine(origin, tip, color, 3.0f * s);
        text(list, fonts.body, 15.0f * s, ImVec2(tip.x + d.x * 6.0f * s - 4.0f * s, tip.y - d.y * 6.0f * s - 8.0f * s),
             color, names[axis]);
    }
}

void drawLockMeter(ImDrawList* list, const ViewDescription& view, const UiFonts& fonts, float s) {
    const float width = 190.0f * s;
    const float height = 14.0f * s;
    const float right = static_cast<float>(view.viewport.x + view.viewport.z) - 16.0f * s;
    const ImVec2 topLeft(right - width, static_cast<float>(view.viewport.y) + 40.0f * s);
    const float fill = static_cast<float>(std::clamp(1.0 - view.lockDistanceDeg / 90.0, 0.0, 1.0));
    const float warning = lockWarningWeight(view.lockDistanceDeg);
    const glm::vec4 calm(0.35f, 0.75f, 0.70f, 1.0f);
    const glm::vec4 locked(0.95f, 0.22f, 0.18f, 1.0f);
    const glm::vec4 color = view.atLock ? locked : calm + (warningColor() - calm) * warning;

    text(list, fonts.body, 16.0f * s, ImVec2(topLeft.x, topLeft.y - 21.0f * s), kDimText, "lock meter");
    list->AddRectFilled(topLeft, ImVec2(right, topLeft.y + height), IM_COL32(255, 255, 255, 40), 3.0f * s);
    list->AddRectFilled(topLeft, ImVec2(topLeft.x + width * fill, topLeft.y + height), toColor(color), 3.0f * s);
    char status[64];
    if (view.atLock)
        std::snprintf(status, sizeof status, "GIMBAL LOCK");
    else
        std::snprintf(status, sizeof status, "%.1f° from lock", view.lockDistanceDeg);
    text(list, fonts.body, 16.0f * s, ImVec2(topLeft.x, topLeft.y + height + 3.0f * s),
         view.atLock ? toColor(locked) : kText, status);
}

// `bottom`: the lowest y free for this view's marks (above the caption).
void drawView(ImDrawList* list, const ViewDescription& view, const UiFonts& fonts, float s, float bottom) {
    const ImVec2 corner(static_cast<float>(view.viewport.x) + 16.0f * s, static_cast<float>(view.viewport.y) + 12.0f * s);
    text(list, fonts.heading, 21.0f * s, corner, kText, view.heading);
    float y = corner.y + 28.0f * s;
    for (const std::string& line : view.readout) {
        text(list, fonts.mono, 16.0f * s, ImVec2(corner.x, y), kDimText, line);
        y += 20.0f * s;
    }
    for (const Label& label : view.labels) {
        ImVec2 at;
        if (!project(view, label.positionWorld, at)) continue;
        // Keep labels inside the view, clear of the heading and the caption.
        const ImVec2 size = fonts.body->CalcTextSizeA(16.0f * s, FLT_MAX, 0.0f, label.text.c_str());
        const float left = static_cast<float>(view.viewport.x) + 6.0f * s;
        const float right = static_cast<float>(view.viewport.x + view.viewport.z) - size.x - 6.0f * s;
        at.x = std::clamp(at.x - 6.0f * s, left, std::max(left, right));
        at.y = std::clamp(at.y - 9.0f * s, y + 4.0f * s, std::max(y + 4.0f * s, bottom - size.y - 4.0f * s));
        text(list, fonts.body, 16.0f * s, at, toColor(label.color), label.text);
    }
    if (view.showLockMeter) drawLockMeter(list, view, fonts, s);
    if (!view.lockSentence.empty()) {
        const float wrap = static_cast<float>(view.viewport.z) - 116.0f * s;
        const ImVec2 size = fonts.body->CalcTextSizeA(17.0f * s, FLT_MAX, wrap, view.lockSentence.c_str());
        const ImVec2 at(corner.x + 84.0f * s, bottom - size.y - 10.0f * s);
        text(list, fonts.body, 17.0f * s, at, toColor(view.atLock ? glm::vec4(1.0f, 0.55f, 0.35f, 1.0f) : warningColor()),
             view.lockSentence, wrap);
    }
    drawAxesGizmo(list, view, fonts, s, bottom);
}

// Draws the title and caption centred at the bottom of the views; returns the
// top of the box (or the views' bottom when there is nothing to show).
float drawCaption(ImDrawList* list, const FrameDescription& frame, const UiFonts& fonts, float s) {
    const float bottom = static_cast<float>(frame.euler.viewport.y + frame.euler.viewport.w);
    if (frame.title.empty() && frame.caption.empty()) return bottom;
    const float wrap = static_cast<float>(frame.width) - 60.0f * s;
    const std::string line = frame.title.empty() ? frame.caption
                             : frame.caption.empty() ? frame.title
                                                     : frame.title + " — " + frame.caption;
    const ImVec2 size = fonts.body->CalcTextSizeA(17.0f * s, FLT_MAX, wrap, line.c_str());
    const ImVec2 at(0.5f * (static_cast<float>(frame.width) - size.x), bottom - size.y - 12.0f * s);
    list->AddRectFilled(ImVec2(at.x - 10.0f * s, at.y - 6.0f * s), ImVec2(at.x + size.x + 10.0f * s, at.y + size.y + 6.0f * s),
                        IM_COL32(10, 12, 18, 170), 5.0f * s);
    text(list, fonts.body, 17.0f * s, at, kText, line, wrap);
    return at.y - 6.0f * s;
}

}  // namespace

void drawOverlay(const FrameDescription& frame, const UiFonts& fonts, float uiScale) {
    ImDrawList* list = ImGui::GetBackgroundDrawList();
    // A hairline between the two views.
    const float split = static_cast<float>(frame.quat.viewport.x);
    list->AddLine(ImVec2(split, static_cast<float>(frame.quat.viewport.y)),
                  ImVec2(split, static_cast<float>(frame.quat.viewport.y + frame.quat.viewport.w)),
                  IM_COL32(255, 255, 255, 40), 1.0f);
    const float captionTop = drawCaption(list, frame, fonts, uiScale);
    drawView(list, frame.euler, fonts, uiScale, captionTop);
    drawView(list, frame.quat, fonts, uiScale, captionTop);
}

}  // namespace gimbal
