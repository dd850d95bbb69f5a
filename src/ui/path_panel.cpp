#include "ui/path_panel.h"

#include "ui/lesson_draw.h"

#include "ui/im_color.h"
#include "ui/line_style.h"

#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cstdio>

#include "scene/frame.h"
#include "scene/path.h"
#include "scene/scene_edit.h"

namespace gimbal {

namespace {

// Samples of the speed plot, and the speed a path may be given while playing.
constexpr double kSpeedMin = 0.02;
constexpr double kSpeedMax = 2.0;
constexpr double kTMin = 0.0;
constexpr double kTMax = 1.0;
constexpr double kKeyMinDeg = -180.0;
constexpr double kKeyMaxDeg = 180.0;

// Three angles of one keyframe and the button that captures it.
void keyframeRow(const Scene& scene, Keyframe which, float labelWidth, const CommandSink& act) {
    const char* name = which == Keyframe::A ? "A" : "B";
    const glm::dvec3& keyDeg = which == Keyframe::A ? scene.path.keyADeg : scene.path.keyBDeg;
    ImGui::PushID(name);
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted(name);
    ImGui::SameLine(labelWidth);
    const char* capture = "← now";
    const float button = ImGui::CalcTextSize(capture).x + 2.0f * ImGui::GetStyle().FramePadding.x;
    ImGui::SetNextItemWidth(
        std::max(60.0f, ImGui::GetContentRegionAvail().x - button - ImGui::GetStyle().ItemSpacing.x));
    double values[3] = {keyDeg.x, keyDeg.y, keyDeg.z};
    if (ImGui::DragScalarN("##angles", ImGuiDataType_Double, values, 3, 0.5f, &kKeyMinDeg, &kKeyMaxDeg, "%.1f°",
                           ImGuiSliderFlags_AlwaysClamp))
        act(cmd::SetKeyframe{which, {values[0], values[1], values[2]}});
    ImGui::SameLine();
    if (ImGui::Button(capture)) act(cmd::CaptureKeyframe{which});
    ImGui::PopID();
}

}  // namespace

const char* interpolationLabel(PathInterpolation interpolation) {
    switch (interpolation) {
        case PathInterpolation::Slerp: return "SLERP";
        case PathInterpolation::Nlerp: return "NLERP";
        case PathInterpolation::QuatLerp: return "quaternion LERP";
        case PathInterpolation::MatrixLerp: return "matrix LERP";
    }
    return "SLERP";
}

void drawPathSummary(const Scene& scene, const UiFonts& fonts, float s) {
    const std::shared_ptr<const PathMeasures> measures = pathMeasures(scene);
    const PathMeasures& m = *measures;
    const char* right = interpolationLabel(scene.path.interpolation);
    const PaletteColors& colors = paletteColors(scene.view.palette);
    ImGui::TextColored(ink().panelDim, "angular speed");
    // Each curve's line, in its colour and style, then its name.
    const auto legend = [&](const glm::vec4& color, LineStyle style, const char* name) {
        ImGui::SameLine();
        const ImVec2 at = ImGui::GetCursorScreenPos();
        const float lineHeight = ImGui::GetTextLineHeight();
        ImGui::Dummy(ImVec2(kLegendLineWidth * s, lineHeight));
        addLegendLine(ImGui::GetWindowDrawList(), ImVec2(at.x, at.y + 0.5f * lineHeight), kLegendLineWidth * s,
                      imColor(color), 2.0f * s, style, kDashLength * s);
        ImGui::SameLine();
        ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(imColor(color)), "%s", name);
    };
    legend(colors.eulerTrail, kEulerTrailStyle, "Euler-LERP");
    legend(colors.rightTrail, kRightTrailStyle, right);

    double top = 1.0;
    for (const PathSample& sample : m.samples) top = std::max({top, sample.eulerSpeedDeg, sample.rightSpeedDeg});
    top *= 1.1;

    const ImVec2 topLeft = ImGui::GetCursorScreenPos();
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const float lineHeight = ImGui::GetTextLineHeightWithSpacing();
    const ImVec2 size(avail.x, avail.y - lineHeight - ImGui::GetStyle().ItemSpacing.y);
    if (size.x < 40.0f * s || size.y < 0.5f * lineHeight) return;  // no room for the plot in the panel
    ImGui::Dummy(size);
    ImDrawList* list = ImGui::GetWindowDrawList();
    const ImVec2 bottomRight(topLeft.x + size.x, topLeft.y + size.y);
    list->AddRectFilled(topLeft, bottomRight, IM_COL32(255, 255, 255, 16), 3.0f * s);
    const auto xOf = [&](double t) { return topLeft.x + static_cast<float>(t) * size.x; };
    const auto yOf = [&](double speed) { return bottomRight.y - static_cast<float>(speed / top) * size.y; };
    // The geodesic's constant speed: a path on it travels A→B in the least angle.
    list->AddLine(ImVec2(topLeft.x, yOf(m.totals.geodesicDeg)), ImVec2(bottomRight.x, yOf(m.totals.geodesicDeg)),
                  IM_COL32(255, 255, 255, 60), 1.0f);
    const auto curve = [&](bool rightView, const glm::vec4& color, LineStyle style) {
        std::vector<ImVec2> points;
        for (const PathSample& sample : m.samples)
            points.emplace_back(xOf(sample.t), yOf(rightView ? sample.rightSpeedDeg : sample.eulerSpeedDeg));
        addStyledPolyline(list, points, imColor(color), 2.0f * s, style, kDashLength * s);
    };
    curve(false, colors.eulerTrail, kEulerTrailStyle);
    curve(true, colors.rightTrail, kRightTrailStyle);
    list->AddLine(ImVec2(xOf(scene.path.t), topLeft.y), ImVec2(xOf(scene.path.t), bottomRight.y),
                  IM_COL32(255, 255, 255, 170), 1.5f * s);

    // The scale in the plot's corner; the line across is the geodesic's speed.
    char scale[48];
    std::snprintf(scale, sizeof scale, "%.0f°/t", top);
    list->AddText(ImVec2(topLeft.x + 4.0f * s, topLeft.y + 2.0f * s), ImGui::GetColorU32(ink().panelDim), scale);
    ImGui::PushFont(fonts.mono);
    ImGui::Text("turned %.1f° and %.1f°; geodesic %.1f°", m.totals.eulerTravelledDeg, m.totals.rightTravelledDeg,
                m.totals.geodesicDeg);
    ImGui::PopFont();
}

void drawPathControls(const Scene& scene, const UiFonts& fonts, float s, const CommandSink& act) {
    const PathState& path = scene.path;
    const float labelWidth = 60.0f * s;
    // The panel never scrolls: rows that do not fit are left out, the
    // summary and the interpolation first.
    const auto room = draw::roomForRow;

    if (ImGui::Button(path.playing ? "Pause" : "Play")) act(cmd::PlayPath{!path.playing});
    ImGui::SameLine();
    bool loop = path.loop;
    if (ImGui::Checkbox("loop", &loop)) act(cmd::SetPathLoop{loop});
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-FLT_MIN);
    double speed = path.speed;
    if (ImGui::SliderScalar("##speed", ImGuiDataType_Double, &speed, &kSpeedMin, &kSpeedMax, "%.2f t/s",
                            ImGuiSliderFlags_AlwaysClamp | ImGuiSliderFlags_Logarithmic))
        act(cmd::SetPathSpeed{speed});

    if (!room()) return;
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted("t");
    ImGui::SameLine(labelWidth);
    ImGui::SetNextItemWidth(-FLT_MIN);
    double t = path.t;
    if (ImGui::SliderScalar("##t", ImGuiDataType_Double, &t, &kTMin, &kTMax, "t = %.3f", ImGuiSliderFlags_AlwaysClamp))
        act(cmd::SetPathT{t});

    if (room()) keyframeRow(scene, Keyframe::A, labelWidth, act);
    if (room()) keyframeRow(scene, Keyframe::B, labelWidth, act);
    if (!room()) return;

    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted("right");
    ImGui::SameLine(labelWidth);
    ImGui::SetNextItemWidth(-FLT_MIN);
    if (ImGui::BeginCombo("##interpolation", interpolationLabel(path.interpolation))) {
        for (PathInterpolation choice : {PathInterpolation::Slerp, PathInterpolation::Nlerp,
                                         PathInterpolation::QuatLerp, PathInterpolation::MatrixLerp}) {
            if (ImGui::Selectable(interpolationLabel(choice), choice == path.interpolation))
                act(cmd::SetInterpolation{choice});
        }
        ImGui::EndCombo();
    }
    if (room()) drawPathSummary(scene, fonts, s);
}

}  // namespace gimbal
