// The picture and controls of the sword story at the lock
// (scene/lesson_lock_turn.cpp): the Euler angles of the turned orientation
// against the turn, each in its ring's colour and a line style of its own,
// the turn shown marked; the turn's slider. See lesson_view.h.
#include "ui/lesson_view.h"

#include "ui/im_color.h"
#include "ui/lesson_draw.h"
#include "ui/line_style.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace gimbal {

namespace {

using draw::Canvas;

// An angle curve is broken where it jumps by more than this between two
// samples (a wrap at ±180° or the jump at the lock), not drawn across it.
constexpr double kBreakDeg = 45.0;

void lockTurnPlot(const LockTurnLesson& lesson, Palette palette, const UiFonts& fonts, float s, Canvas canvas,
                  ImVec2 boxMin, ImVec2 boxMax, bool compact) {
    const float size = kBodyFontPixels * s;
    const float pad = 6.0f * s;
    if (lesson.samples.empty() || boxMax.y - boxMin.y < 5.0f * size || boxMax.x - boxMin.x < 120.0f * s) return;
    ImDrawList* list = canvas.list;
    list->AddRectFilled(boxMin, boxMax, ink().box, 4.0f * s);
    draw::mark(canvas, boxMin, boxMax, "lock turn plot", true);
    const PaletteColors& colors = paletteColors(palette);
    const char* names[3] = {"α", "β", "γ"};
    const LineStyle styles[3] = {LineStyle::Solid, LineStyle::Dashed, LineStyle::Dotted};
    // The legend: the title (left out in the panel, whose tab names it),
    // then a line sample per angle, the name in text ink.
    ImVec2 at(boxMin.x + pad, boxMin.y + pad);
    if (!compact) {
        const char* title = "angles against the turn";
        if (draw::textSize(fonts.body, size, title).x <= boxMax.x - boxMin.x - 2.0f * pad) {
            draw::text(canvas, fonts.body, size, at, ink().text, title);
            at.y += size + draw::gap(s);
        }
    }
    for (int i = 0; i < 3; ++i) {
        const float width = kLegendLineWidth * s + 0.3f * size + draw::textSize(fonts.body, size, names[i]).x;
        addLegendLine(list, ImVec2(at.x, at.y + 0.55f * size), kLegendLineWidth * s, imColor(colors.rings[i]), 2.0f * s,
                      styles[i], kDashLength * s);
        draw::text(canvas, fonts.body, size, ImVec2(at.x + kLegendLineWidth * s + 0.3f * size, at.y), ink().text,
                   names[i]);
        at.x += width + 1.2f * size;
    }
    const float labelWidth = draw::textSize(fonts.mono, size, "-180°").x + pad;
    const ImVec2 plotMin(boxMin.x + pad + labelWidth, at.y + size + pad);
    const ImVec2 plotMax(boxMax.x - pad, boxMax.y - pad - size);
    if (plotMax.y - plotMin.y < 2.0f * size) return;
    const double range = lesson.turnRangeDeg;
    const auto xOf = [&](double turnDeg) {
        return plotMin.x + static_cast<float>((turnDeg + range) / (2.0 * range)) * (plotMax.x - plotMin.x);
    };
    const auto yOf = [&](double angleDeg) {
        return plotMax.y - static_cast<float>((angleDeg + 180.0) / 360.0) * (plotMax.y - plotMin.y);
    };
    for (double grid : {-180.0, -90.0, 0.0, 90.0, 180.0}) {
        const float y = yOf(grid);
        list->AddLine(ImVec2(plotMin.x, y), ImVec2(plotMax.x, y), ink().grid, 1.0f);
        if (grid == 90.0 || grid == -90.0) continue;  // every other label: they stay a line apart
        char label[16];
        std::snprintf(label, sizeof label, "%.0f°", grid);
        draw::text(canvas, fonts.mono, size, ImVec2(boxMin.x + pad, y - 0.5f * size), ink().dimText, label);
    }
    for (int i = 0; i < 3; ++i) {
        std::vector<ImVec2> run;
        const auto flush = [&] {
            if (run.size() > 1)
                addStyledPolyline(list, run, imColor(colors.rings[i]), 2.0f * s, styles[i], kDashLength * s);
            run.clear();
        };
        double previous = lesson.samples.front().anglesDeg[i];
        for (const LockTurnSample& sample : lesson.samples) {
            const double angle = sample.anglesDeg[i];
            if (std::abs(angle - previous) > kBreakDeg) flush();
            run.emplace_back(xOf(sample.turnDeg), yOf(angle));
            previous = angle;
        }
        flush();
    }
    const float shown = xOf(std::clamp(lesson.turnDeg, -range, range));
    list->AddLine(ImVec2(shown, plotMin.y), ImVec2(shown, plotMax.y), IM_COL32(255, 255, 255, 150), 1.5f * s);
    char footer[64];
    std::snprintf(footer, sizeof footer, "turn %.0f° … %.0f°", -range, range);
    if (draw::textSize(fonts.mono, size, footer).x <= plotMax.x - plotMin.x)
        draw::text(canvas, fonts.mono, size, ImVec2(plotMin.x, plotMax.y + 0.5f * pad), ink().dimText, footer);
}

void drawLockTurn(const FrameDescription& frame, const UiFonts& fonts, float s, const LessonSpace& space) {
    const glm::ivec4 area = frame.lesson.area;
    if (area.z <= 0 || area.w <= 0) return;
    const ImVec2 boxMin(static_cast<float>(area.x) + draw::margin(s),
                        std::max(static_cast<float>(area.y), space.quatTop) + draw::gap(s));
    const ImVec2 boxMax(static_cast<float>(area.x + area.z) - draw::margin(s),
                        static_cast<float>(area.y + area.w) - draw::margin(s));
    lockTurnPlot(frame.lesson.lockTurn, frame.palette, fonts, s, space.canvas(OverlayArea::QuatView, space.firstGroup),
                 boxMin, boxMax, false);
}

void lockTurnPanelPlot(const FrameDescription& frame, const UiFonts& fonts, float s, ImVec2 min, ImVec2 max) {
    lockTurnPlot(frame.lesson.lockTurn, frame.palette, fonts, s, Canvas{ImGui::GetWindowDrawList()}, min, max, true);
}

void turnControls(const Scene& scene, float, float labelWidth, const CommandSink& act) {
    LessonState lesson = scene.lesson;
    const double lo = -60.0;
    const double hi = 60.0;
    if (!draw::roomForRow()) return;
    draw::controlLabel("turn", labelWidth);
    if (ImGui::SliderScalar("##turn", ImGuiDataType_Double, &lesson.angleDeg, &lo, &hi, "%.1f° about the lost axis"))
        act(cmd::SetLesson{lesson});
}

}  // namespace

const LessonView& lockTurnLessonView() {
    static constexpr LessonView view{
        LessonKind::LockTurn, drawLockTurn, turnControls, nullptr, "Angles", lockTurnPanelPlot,
    };
    return view;
}

}  // namespace gimbal
