// The picture and controls of the quaternion LERP lesson
// (scene/lesson_quat_lerp.cpp): against t, ‖q_t‖ of LERP (on the right
// scale, from 0 to 1) and the angle LERP, NLERP and SLERP have turned (on the
// left scale, to the whole turn: SLERP's a straight line, constant speed;
// LERP's and NLERP's one curve, as they point the same way), with a mark at
// the step's t; t and the shorter-arc toggle. See lesson_view.h.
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
namespace qlerpview {

using draw::Canvas;
using draw::text;
using draw::textSize;

const ImU32 kNorm = IM_COL32(120, 230, 120, 255);
const ImU32 kLerp = IM_COL32(255, 140, 40, 255);
const ImU32 kSlerp = IM_COL32(90, 210, 255, 255);
constexpr const char* kTitle = "‖q_t‖ and the angle turned, against t";
constexpr const char* kShortTitle = "Against t";

struct Curve {
    ImU32 color;
    LineStyle style;
    const char* name;
    const char* shortName;
};
const Curve kCurves[] = {{kNorm, LineStyle::Dotted, "‖q_t‖ (right scale)", "‖q_t‖"},
                         {kLerp, LineStyle::Solid, "LERP = NLERP angle", "LERP, NLERP"},
                         {kSlerp, LineStyle::Dashed, "SLERP angle", "SLERP"}};

std::string deg(double angleDeg) {
    char label[32];
    std::snprintf(label, sizeof label, "%.0f°", angleDeg);
    return label;
}

// The plot in a box; nothing when the box is too small to read.
// `compact` (in the panel, under the tab that names it): no title, short names.
void lerpPlot(const QuatLerpLesson& lesson, const UiFonts& fonts, float s, Canvas canvas, ImVec2 boxMin, ImVec2 boxMax,
              bool compact) {
    const float small = kBodyFontPixels * s;
    if (boxMax.y - boxMin.y < 5.0f * small || boxMax.x - boxMin.x < 140.0f * s || lesson.samples.empty()) return;
    ImDrawList* list = canvas.list;
    list->AddRectFilled(boxMin, boxMax, ink().box, 5.0f * s);
    draw::mark(canvas, boxMin, boxMax, "quaternion LERP plot", true);

    const float pad = 8.0f * s;
    const float innerWidth = boxMax.x - boxMin.x - 2.0f * pad;
    float legendY = boxMin.y + 4.0f * s;
    if (!compact) {
        const char* title = textSize(fonts.body, small, kTitle).x <= innerWidth ? kTitle : kShortTitle;
        text(canvas, fonts.body, small, ImVec2(boxMin.x + pad, legendY), ink().text, title);
        legendY += small + draw::gap(s);
    }
    float x = boxMin.x + pad;
    const float dash = kDashLength * s;
    const float sampleWidth = kLegendLineWidth * s + 4.0f * s;
    // The full names where they fit on one line, else the short ones.
    float fullWidth = 0.0f;
    for (const Curve& entry : kCurves) fullWidth += sampleWidth + textSize(fonts.body, small, entry.name).x + 12.0f * s;
    const bool shortNames = compact || fullWidth > innerWidth;
    for (const Curve& entry : kCurves) {
        const char* name = shortNames ? entry.shortName : entry.name;
        const float width = sampleWidth + textSize(fonts.body, small, name).x;
        if (x > boxMin.x + pad && x + width > boxMax.x - pad) {
            x = boxMin.x + pad;
            legendY += small + draw::gap(s);
        }
        addLegendLine(list, ImVec2(x, legendY + 0.55f * small), kLegendLineWidth * s, entry.color, 3.0f * s,
                      entry.style, dash);
        text(canvas, fonts.body, small, ImVec2(x + sampleWidth, legendY), ink().dimText, name);
        x += width + 12.0f * s;
    }

    // Angle labels on the left, ‖q_t‖ on the right, t below.
    const std::string whole = deg(lesson.wholeDeg);
    const float leftLabels = textSize(fonts.mono, small, "360°").x + 6.0f * s;
    const float rightLabels = textSize(fonts.mono, small, "0.5").x + 6.0f * s;
    const ImVec2 plotMin(boxMin.x + pad + leftLabels, legendY + small + 10.0f * s);
    const ImVec2 plotMax(boxMax.x - pad - rightLabels, boxMax.y - small - 8.0f * s);
    if (plotMax.y - plotMin.y < 20.0f * s || plotMax.x - plotMin.x < 40.0f * s) return;
    const double topDeg = std::max(lesson.wholeDeg, 1e-6);
    const auto xOf = [&](double t) { return plotMin.x + static_cast<float>(t) * (plotMax.x - plotMin.x); };
    const auto yOfShare = [&](double share) {
        return plotMax.y - static_cast<float>(std::clamp(share, 0.0, 1.0)) * (plotMax.y - plotMin.y);
    };
    // Grid at 0, ½, 1 of both scales: 0°, half and the whole turn; ‖q_t‖ 0, 0.5, 1.
    const bool roomForMiddle = plotMax.y - plotMin.y >= 2.0f * (small + draw::gap(s));
    for (const double share : {0.0, 0.5, 1.0}) {
        const float y = yOfShare(share);
        list->AddLine(ImVec2(plotMin.x, y), ImVec2(plotMax.x, y), ink().grid, 1.0f);
        if (share == 0.5 && !roomForMiddle) continue;
        const std::string angle = deg(share * lesson.wholeDeg);
        const ImVec2 angleSize = textSize(fonts.mono, small, angle);
        text(canvas, fonts.mono, small, ImVec2(plotMin.x - angleSize.x - 4.0f * s, y - 0.5f * angleSize.y),
             ink().dimText, angle);
        const char* length = share == 0.0 ? "0" : (share == 0.5 ? "0.5" : "1");
        text(canvas, fonts.mono, small, ImVec2(plotMax.x + 4.0f * s, y - 0.5f * angleSize.y), ink().dimText, length);
    }
    for (const double t : {0.0, 0.5, 1.0}) {
        const float at = xOf(t);
        list->AddLine(ImVec2(at, plotMin.y), ImVec2(at, plotMax.y), ink().grid, 1.0f);
        const char* label = t == 0.0 ? "t 0" : (t == 0.5 ? "0.5" : "1");
        const float width = textSize(fonts.mono, small, label).x;
        const float left = std::clamp(at - 0.5f * width, boxMin.x + pad, boxMax.x - pad - width);
        text(canvas, fonts.mono, small, ImVec2(left, plotMax.y + 2.0f * s), ink().dimText, label);
    }

    std::vector<ImVec2> norms, lerps, slerps;
    for (const QuatLerpSample& sample : lesson.samples) {
        norms.emplace_back(xOf(sample.t), yOfShare(sample.norm));
        lerps.emplace_back(xOf(sample.t), yOfShare(sample.lerpTurnedDeg / topDeg));
        slerps.emplace_back(xOf(sample.t), yOfShare(sample.slerpTurnedDeg / topDeg));
    }
    // SLERP's dashes over LERP's solid line, so both show where they meet
    // (along the whole of a short arc).
    addStyledPolyline(list, lerps, kLerp, 2.5f * s, LineStyle::Solid, dash);
    addStyledPolyline(list, slerps, kSlerp, 2.5f * s, LineStyle::Dashed, dash);
    addStyledPolyline(list, norms, kNorm, 2.5f * s, LineStyle::Dotted, dash);
    // The step's t, and each curve's value there.
    const float at = xOf(lesson.t);
    list->AddLine(ImVec2(at, plotMin.y), ImVec2(at, plotMax.y), ink().dimText, 1.0f * s);
    list->AddCircleFilled(ImVec2(at, yOfShare(lesson.norm)), 4.0f * s, kNorm);
    list->AddCircleFilled(ImVec2(at, yOfShare(lesson.lerpTurnedDeg / topDeg)), 4.0f * s, kLerp);
    list->AddCircleFilled(ImVec2(at, yOfShare(lesson.slerpTurnedDeg / topDeg)), 4.0f * s, kSlerp);
}

// Over the views: in the lower part of the left view (frame.lesson.area,
// empty while the panel shows the plot).
void drawQuatLerp(const FrameDescription& frame, const UiFonts& fonts, float s, const LessonSpace& space) {
    const glm::ivec4 area = frame.lesson.area;
    if (area.z <= 0 || area.w <= 0) return;
    const auto [boxMin, boxMax] = space.eulerPlotBox(area, s);
    lerpPlot(frame.lesson.quatLerp, fonts, s, space.canvas(OverlayArea::EulerView, space.firstGroup), boxMin, boxMax,
             false);
}

void quatLerpPanelPlot(const FrameDescription& frame, const UiFonts& fonts, float s, ImVec2 min, ImVec2 max) {
    lerpPlot(frame.lesson.quatLerp, fonts, s, Canvas{ImGui::GetWindowDrawList()}, min, max, true);
}

void quatLerpControls(const Scene& scene, float, float labelWidth, const CommandSink& act) {
    if (!draw::roomForRow()) return;
    LessonState lesson = scene.lesson;
    bool edited = false;
    const double lo = 0.0;
    const double hi = 1.0;
    draw::controlLabel("t", labelWidth);
    edited |= ImGui::SliderScalar("##lerp_t", ImGuiDataType_Double, &lesson.lerpT, &lo, &hi, "%.3f",
                                  ImGuiSliderFlags_AlwaysClamp);
    if (draw::roomForRow()) edited |= ImGui::Checkbox("shorter arc (q1 → −q1 when q0·q1 < 0)", &lesson.lerpShorterArc);
    if (edited) act(cmd::SetLesson{lesson});
}

}  // namespace qlerpview
}  // namespace

const LessonView& quatLerpLessonView() {
    static constexpr LessonView view{
        LessonKind::QuatLerp,        qlerpview::drawQuatLerp, qlerpview::quatLerpControls, nullptr, "LERP",
        qlerpview::quatLerpPanelPlot};
    return view;
}

}  // namespace gimbal
