// The picture and controls of the matrix drift lesson
// (scene/lesson_drift.cpp): ‖RᵀR − I‖ of the plain and the re-orthonormalised
// float matrix and |‖q‖ − 1| of the normalised float quaternion against the
// step, on a log scale; the number of products, the step and the round-off
// exaggeration. See lesson_view.h.
#include "ui/lesson_view.h"

#include "ui/im_color.h"
#include "ui/lesson_draw.h"

#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <limits>

namespace gimbal {

namespace {

using draw::Canvas;
using draw::text;
using draw::textSize;

// The curves: the plain matrix drifts (warning orange), the
// re-orthonormalised one and the quaternion stay down.
const ImU32 kPlain = IM_COL32(255, 140, 40, 255);
const ImU32 kReortho = IM_COL32(90, 210, 255, 255);
const ImU32 kQuat = IM_COL32(120, 230, 120, 255);
constexpr const char* kTitle = "Error against the number of products (log scales)";
constexpr const char* kShortTitle = "Error against products (log)";
// The log scale's floor: errors of 0 (a quaternion whose length rounds to
// exactly 1) are drawn on it.
constexpr double kPlotFloor = 1e-9;

// The plot in a box: its title, the legend and the three curves; nothing
// when the box is too small to read.
// `compact` (in the panel, under the tab that names it): no title, and the
// legend's short names on one line.
void driftPlot(const DriftLesson& lesson, const UiFonts& fonts, float s, Canvas canvas, ImVec2 boxMin, ImVec2 boxMax,
               bool compact) {
    const float small = kBodyFontPixels * s;
    if (boxMax.y - boxMin.y < 5.0f * small || boxMax.x - boxMin.x < 120.0f * s) return;
    ImDrawList* list = canvas.list;
    list->AddRectFilled(boxMin, boxMax, ink().box, 5.0f * s);
    draw::mark(canvas, boxMin, boxMax, "drift plot", true);

    const float pad = 8.0f * s;
    const float innerWidth = boxMax.x - boxMin.x - 2.0f * pad;
    float legendY = boxMin.y + 4.0f * s;
    if (!compact) {
        const std::string title = textSize(fonts.body, small, kTitle).x <= innerWidth ? kTitle : kShortTitle;
        text(canvas, fonts.body, small, ImVec2(boxMin.x + pad, legendY), ink().text, title);
        legendY += small + draw::gap(s);
    }
    // The legend under the title, its entries flowing onto a second line
    // when the box is narrow.
    float x = boxMin.x + pad;
    const struct {
        ImU32 color;
        const char* name;
        const char* shortName;
    } legend[] = {{kPlain, "‖RᵀR − I‖ float matrix", "matrix"},
                  {kReortho, "re-orthonormalised", "Gram–Schmidt"},
                  {kQuat, "|‖q‖ − 1|", "|‖q‖ − 1|"}};
    for (const auto& entry : legend) {
        const char* name = compact ? entry.shortName : entry.name;
        const float width = 18.0f * s + textSize(fonts.body, small, name).x;
        if (x > boxMin.x + pad && x + width > boxMax.x - pad) {
            x = boxMin.x + pad;
            legendY += small + draw::gap(s);
        }
        list->AddLine(ImVec2(x, legendY + 0.55f * small), ImVec2(x + 14.0f * s, legendY + 0.55f * small), entry.color,
                      3.0f * s);
        text(canvas, fonts.body, small, ImVec2(x + 18.0f * s, legendY), ink().dimText, name);
        x += width + 12.0f * s;
    }

    // The plot area, with decade labels on the left.
    const float labelWidth = textSize(fonts.mono, small, "1e-10").x + 6.0f * s;
    const ImVec2 plotMin(boxMin.x + 8.0f * s + labelWidth, legendY + small + 10.0f * s);
    const ImVec2 plotMax(boxMax.x - 10.0f * s, boxMax.y - small - 8.0f * s);
    if (plotMax.y - plotMin.y < 20.0f * s) return;
    double highest = kPlotFloor * 10.0;
    for (const DriftSample& sample : lesson.samples)
        highest = std::max({highest, sample.matrixOrthoError, sample.reorthoOrthoError, sample.quatNormError});
    const double topDecade = std::max(std::ceil(std::log10(highest)), -6.0);
    const double bottomDecade = std::log10(kPlotFloor);
    const auto yOf = [&](double value) {
        const double l = std::log10(std::max(value, kPlotFloor));
        return plotMax.y -
               static_cast<float>((l - bottomDecade) / (topDecade - bottomDecade)) * (plotMax.y - plotMin.y);
    };
    // The step on a log scale too: a random walk of round-off grows as √n,
    // a straight line here, and the first products are not squeezed into a pixel.
    const double lastDecade = std::max(std::log10(static_cast<double>(lesson.steps)), 1.0);
    const auto xOf = [&](int step) {
        return plotMin.x + static_cast<float>(std::log10(std::max(step, 1)) / lastDecade) * (plotMax.x - plotMin.x);
    };
    const int decades = static_cast<int>(topDecade - bottomDecade);
    // Labels no closer than a line apart.
    const float perDecade = (plotMax.y - plotMin.y) / static_cast<float>(std::max(decades, 1));
    const int every = std::max(1, static_cast<int>(std::ceil((small + draw::gap(s)) / std::max(perDecade, 1.0f))));
    for (int d = 0; d <= decades; d += every) {
        const double decade = bottomDecade + d;
        const float y = yOf(std::pow(10.0, decade));
        list->AddLine(ImVec2(plotMin.x, y), ImVec2(plotMax.x, y), ink().grid, 1.0f);
        char label[16];
        std::snprintf(label, sizeof label, "1e%d", static_cast<int>(decade));
        const ImVec2 size = textSize(fonts.mono, small, label);
        text(canvas, fonts.mono, small, ImVec2(plotMin.x - size.x - 4.0f * s, y - 0.5f * size.y), ink().dimText, label);
    }
    list->AddLine(ImVec2(plotMin.x, plotMax.y), ImVec2(plotMax.x, plotMax.y), IM_COL32(255, 255, 255, 60), 1.0f);
    // Step labels at 1, 10, 100, … and the last step, where they do not collide.
    float labelsEnd = -FLT_MAX;
    char stepsLabel[32];
    std::snprintf(stepsLabel, sizeof stepsLabel, "%d products", lesson.steps);
    const float lastLabelX = plotMax.x - textSize(fonts.mono, small, stepsLabel).x;
    for (int step = 1; step < lesson.steps; step *= 10) {
        char label[16];
        std::snprintf(label, sizeof label, "%d", step);
        const float at = xOf(step);
        list->AddLine(ImVec2(at, plotMin.y), ImVec2(at, plotMax.y), ink().grid, 1.0f);
        const float width = textSize(fonts.mono, small, label).x;
        if (at - 0.5f * width < labelsEnd + 6.0f * s || at + 0.5f * width > lastLabelX - 6.0f * s) continue;
        text(canvas, fonts.mono, small, ImVec2(std::max(at - 0.5f * width, plotMin.x), plotMax.y + 2.0f * s),
             ink().dimText, label);
        labelsEnd = at + 0.5f * width;
    }
    text(canvas, fonts.mono, small, ImVec2(lastLabelX, plotMax.y + 2.0f * s), ink().dimText, stepsLabel);

    const auto curve = [&](double DriftSample::*field, ImU32 color) {
        ImVec2 previous(xOf(lesson.samples.front().step), yOf(lesson.samples.front().*field));
        for (const DriftSample& sample : lesson.samples) {
            const ImVec2 point(xOf(sample.step), yOf(sample.*field));
            list->AddLine(previous, point, color, 2.0f * s);
            previous = point;
        }
    };
    curve(&DriftSample::quatNormError, kQuat);
    curve(&DriftSample::reorthoOrthoError, kReortho);
    curve(&DriftSample::matrixOrthoError, kPlain);
}

// Over the views: in the lower part of the left view (frame.lesson.area,
// empty while the panel shows the plot).
void drawDrift(const FrameDescription& frame, const UiFonts& fonts, float s, const LessonSpace& space) {
    const DriftLesson& lesson = frame.lesson.drift;
    const glm::ivec4 area = frame.lesson.area;
    if (lesson.samples.empty() || area.z <= 0 || area.w <= 0) return;
    const auto [boxMin, boxMax] = space.eulerPlotBox(area, s);
    driftPlot(lesson, fonts, s, space.canvas(OverlayArea::EulerView, space.firstGroup), boxMin, boxMax, false);
}

void driftPanelPlot(const FrameDescription& frame, const UiFonts& fonts, float s, ImVec2 min, ImVec2 max) {
    if (frame.lesson.drift.samples.empty()) return;
    driftPlot(frame.lesson.drift, fonts, s, Canvas{ImGui::GetWindowDrawList()}, min, max, true);
}

void driftControls(const Scene& scene, float, float labelWidth, const CommandSink& act) {
    LessonState lesson = scene.lesson;
    bool edited = false;
    int steps = lesson.driftSteps;
    const int minSteps = 1;
    const int maxSteps = 20000;
    if (!draw::roomForRow()) return;
    draw::controlLabel("products", labelWidth);
    if (ImGui::SliderScalar("##steps", ImGuiDataType_S32, &steps, &minSteps, &maxSteps, "%d",
                            ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp)) {
        lesson.driftSteps = steps;
        edited = true;
    }
    const double minStep = 0.01;
    const double maxStep = 30.0;
    if (!draw::roomForRow()) {
        if (edited) act(cmd::SetLesson{lesson});
        return;
    }
    draw::controlLabel("step", labelWidth);
    edited |= ImGui::SliderScalar("##step", ImGuiDataType_Double, &lesson.driftStepDeg, &minStep, &maxStep,
                                  "%.2f° about (1, 2, 3)", ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
    const double minScale = 0.0;
    const double maxScale = 1e6;
    if (draw::roomForRow()) {
        draw::controlLabel("round-off", labelWidth);
        edited |= ImGui::SliderScalar("##roundoff", ImGuiDataType_Double, &lesson.driftRoundoffScale, &minScale,
                                      &maxScale, lesson.driftRoundoffScale == 0.0 ? "float's own" : "× %.0f",
                                      ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
    }
    if (edited) act(cmd::SetLesson{lesson});
}

}  // namespace

const LessonView& driftLessonView() {
    static constexpr LessonView view{LessonKind::Drift, drawDrift, driftControls, nullptr, "Drift", driftPanelPlot};
    return view;
}

}  // namespace gimbal
