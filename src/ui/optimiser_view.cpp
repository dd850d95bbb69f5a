#include "ui/optimiser_view.h"

#include "ui/im_color.h"
#include "ui/lesson_draw.h"
#include "ui/lesson_view.h"
#include "ui/line_style.h"

#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>

#include "core/angles.h"
#include "core/optimiser.h"
#include "scene/optimiser_frame.h"

namespace gimbal {

namespace {

// Errors below the runs' tolerance are drawn on the floor of the scale.
constexpr double kFloorRad = 1e-9;

// The plot in a box: its title and legend, both curves and the iteration
// shown; nothing when the box is too small to read.
// `compact` (in the panel, under the tab that names it): no title.
void optimiserPlot(const OptimiserLesson& lesson, Palette palette, const UiFonts& fonts, float s, draw::Canvas canvas,
                   ImVec2 boxMin, ImVec2 boxMax, bool compact) {
    const float size = kBodyFontPixels * s;
    const float pad = 6.0f * s;
    if (boxMax.y - boxMin.y < 5.0f * size || boxMax.x - boxMin.x < 60.0f) return;
    ImDrawList* list = canvas.list;
    list->AddRectFilled(boxMin, boxMax, ink().box, 4.0f * s);
    draw::mark(canvas, boxMin, boxMax, "optimiser plot", true);

    // The title, then which curve is which: a line sample in the colour and
    // line style of the tip path, the name in text ink (a coloured name
    // falls under 7:1 on the light panel), each entry flowing onto the next
    // line when the box is narrow (left out when it is narrower than the entry).
    const PaletteColors& colors = paletteColors(palette);
    ImVec2 at(boxMin.x + pad, boxMin.y + pad);
    const auto entry = [&](const char* text, ImU32 color, const glm::vec4* lineColor, LineStyle style) {
        const float lineWidth = lineColor != nullptr ? kLegendLineWidth * s + 0.3f * size : 0.0f;
        const float width = lineWidth + draw::textSize(fonts.body, size, text).x;
        if (width > boxMax.x - boxMin.x - 2.0f * pad) return;
        if (at.x > boxMin.x + pad && at.x + width > boxMax.x - pad) {
            at.x = boxMin.x + pad;
            at.y += size + draw::gap(s);
        }
        if (lineColor != nullptr)
            addLegendLine(list, ImVec2(at.x, at.y + 0.55f * size), kLegendLineWidth * s, imColor(*lineColor), 2.0f * s,
                          style, kDashLength * s);
        draw::text(canvas, fonts.body, size, ImVec2(at.x + lineWidth, at.y), color, text);
        at.x += width + 1.5f * size;
    };
    if (!compact) entry("error against iteration (log)", ink().text, nullptr, kEulerTrailStyle);
    entry("Euler angles", ink().text, &colors.eulerTrail, kEulerTrailStyle);
    entry("on the rotation", ink().text, &colors.rightTrail, kRightTrailStyle);
    const float left = boxMin.x + pad + draw::textSize(fonts.mono, size, "1e-9").x + pad;
    const ImVec2 plotMin(left, at.y + size + pad + 0.5f * size);
    const ImVec2 plotMax(boxMax.x - pad, boxMax.y - 2.0f * pad - size);
    if (plotMax.x - plotMin.x < 20.0f || plotMax.y - plotMin.y < 20.0f) return;

    const std::size_t last = std::max(lesson.eulerErrorRad.size(), lesson.tangentErrorRad.size());
    const double iterations = static_cast<double>(std::max<std::size_t>(last, 2) - 1);
    double top = 1e-9;
    for (double e : lesson.eulerErrorRad) top = std::max(top, e);
    for (double e : lesson.tangentErrorRad) top = std::max(top, e);
    const double topLog = std::ceil(std::log10(top));
    const double floorLog = std::log10(kFloorRad);
    const auto xOf = [&](double k) { return plotMin.x + static_cast<float>(k / iterations) * (plotMax.x - plotMin.x); };
    const auto yOf = [&](double e) {
        const double l = std::log10(std::max(e, kFloorRad));
        return plotMax.y - static_cast<float>((l - floorLog) / (topLog - floorLog)) * (plotMax.y - plotMin.y);
    };
    char label[32];
    // Every third decade, or fewer, so the labels stay a line apart.
    const float perDecade = (plotMax.y - plotMin.y) / static_cast<float>(std::max(topLog - floorLog, 1.0));
    const double every =
        std::max(3.0, static_cast<double>(std::ceil((size + draw::gap(s)) / std::max(perDecade, 1.0f))));
    for (double decade = floorLog; decade <= topLog; decade += every) {
        const float y = yOf(std::pow(10.0, decade));
        list->AddLine(ImVec2(plotMin.x, y), ImVec2(plotMax.x, y), ink().grid, 1.0f);
        std::snprintf(label, sizeof label, "1e%.0f", decade);
        draw::text(canvas, fonts.mono, size, ImVec2(boxMin.x + pad, y - 0.5f * size), ink().dimText, label);
    }
    const auto curve = [&](const std::vector<double>& errors, const glm::vec4& color, LineStyle style) {
        std::vector<ImVec2> points;
        for (std::size_t k = 0; k < errors.size(); ++k)
            points.emplace_back(xOf(static_cast<double>(k)), yOf(errors[k]));
        addStyledPolyline(list, points, imColor(color), 2.0f * s, style, kDashLength * s);
    };
    curve(lesson.tangentErrorRad, colors.rightTrail, kRightTrailStyle);
    curve(lesson.eulerErrorRad, colors.eulerTrail, kEulerTrailStyle);
    const float shown =
        xOf(static_cast<double>(std::min<std::size_t>(static_cast<std::size_t>(lesson.iteration), last - 1)));
    list->AddLine(ImVec2(shown, plotMin.y), ImVec2(shown, plotMax.y), IM_COL32(255, 255, 255, 150), 1.5f * s);

    char footer[160];
    std::snprintf(footer, sizeof footer, "Euler %zu, rotation %zu iterations (of %.0f)",
                  lesson.eulerErrorRad.size() - 1, lesson.tangentErrorRad.size() - 1, iterations);
    if (draw::textSize(fonts.mono, size, footer).x <= boxMax.x - pad - plotMin.x)
        draw::text(canvas, fonts.mono, size, ImVec2(plotMin.x, plotMax.y + pad), ink().dimText, footer);
}

}  // namespace

void drawOptimiserPlot(const FrameDescription& frame, const UiFonts& fonts, float s, const LessonSpace& space) {
    const glm::ivec4& area = frame.lesson.area;
    if (frame.lesson.kind != LessonKind::Optimiser || area.z < 60 || area.w < 40) return;
    const ImVec2 boxMin(static_cast<float>(area.x), std::max(static_cast<float>(area.y), space.quatTop + draw::gap(s)));
    const ImVec2 boxMax(static_cast<float>(area.x + area.z), static_cast<float>(area.y + area.w));
    optimiserPlot(frame.lesson.optimiser, frame.palette, fonts, s,
                  space.canvas(OverlayArea::QuatView, space.firstGroup), boxMin, boxMax, false);
}

void drawOptimiserPanelPlot(const FrameDescription& frame, const UiFonts& fonts, float s, ImVec2 min, ImVec2 max) {
    if (frame.lesson.kind != LessonKind::Optimiser) return;
    optimiserPlot(frame.lesson.optimiser, frame.palette, fonts, s, draw::Canvas{ImGui::GetWindowDrawList()}, min, max,
                  true);
}

void drawOptimiserControls(const Scene& scene, float labelWidth, const CommandSink& act) {
    const LessonState& lesson = scene.lesson;
    LessonState changed = lesson;
    bool edited = false;
    const auto label = [&](const char* name) {
        ImGui::AlignTextToFramePadding();
        ImGui::TextUnformatted(name);
        ImGui::SameLine(labelWidth);
    };
    if (!draw::roomForRow()) return;
    label("target");
    for (const OptimiserPreset& preset : optimiserPresets()) {
        if (ImGui::RadioButton(preset.name, lesson.optimiserPreset == preset.name)) {
            changed.optimiserPreset = preset.name;
            edited = true;
        }
        ImGui::SameLine();
    }
    ImGui::NewLine();
    if (!draw::roomForRow()) {
        if (edited) act(cmd::SetLesson{changed});
        return;
    }
    label("method");
    if (const auto first = draw::twoChoices("gradient descent", "Gauss–Newton", !lesson.optimiserGaussNewton, false)) {
        changed.optimiserGaussNewton = !*first;
        edited = true;
    }
    const auto kept = optimiserRuns(lesson);
    const OptimiserComparison& runs = kept->comparison;
    const int last = std::max(runs.euler.iterations, runs.tangent.iterations);
    if (!draw::roomForRow()) {
        if (edited) act(cmd::SetLesson{changed});
        return;
    }
    label("iteration");
    ImGui::SetNextItemWidth(-FLT_MIN);
    int iteration = std::min(lesson.optimiserIteration, last);
    const int first = 0;
    if (ImGui::SliderScalar("##iteration", ImGuiDataType_S32, &iteration, &first, &last, "%d",
                            ImGuiSliderFlags_AlwaysClamp)) {
        changed.optimiserIteration = iteration;
        edited = true;
    }
    if (edited) act(cmd::SetLesson{changed});
}

const LessonView& optimiserLessonView() {
    static constexpr LessonView view{
        LessonKind::Optimiser,
        drawOptimiserPlot,
        [](const Scene& scene, float, float labelWidth, const CommandSink& act) {
            drawOptimiserControls(scene, labelWidth, act);
        },
        nullptr,
        "Error",
        drawOptimiserPanelPlot,
    };
    return view;
}

}  // namespace gimbal
