#include "ui/state_panel.h"

#include <imgui.h>

#include <cmath>

#include "core/angles.h"
#include "core/axis_angle.h"
#include "core/matrix.h"
#include "ui/lesson_view.h"
#include "ui/path_panel.h"

namespace gimbal {

namespace {

double clean(double v) { return std::abs(v) < 5e-5 ? 0.0 : v; }

void readouts(const char* name, const Scene& scene, const glm::dmat3& rotation, const UiFonts& fonts) {
    ImGui::PushFont(fonts.heading);
    ImGui::TextUnformatted(name);
    ImGui::PopFont();
    ImGui::PushFont(fonts.mono);
    ImGui::Text("R = | %7.4f %7.4f %7.4f |", clean(rotation[0][0]), clean(rotation[1][0]), clean(rotation[2][0]));
    ImGui::Text("    | %7.4f %7.4f %7.4f |", clean(rotation[0][1]), clean(rotation[1][1]), clean(rotation[2][1]));
    ImGui::Text("    | %7.4f %7.4f %7.4f |", clean(rotation[0][2]), clean(rotation[1][2]), clean(rotation[2][2]));
    const auto exact = asRotation(rotation, 1e-6);
    if (!exact.ok()) {
        ImGui::TextColored(ImVec4(1.0f, 0.6f, 0.2f, 1.0f), "not a rotation: ‖RᵀR − I‖ = %.4f",
                           orthogonalityError(rotation));
        ImGui::PopFont();
        return;
    }
    const Quat q = canonical(matrixToQuat(exact.value()));
    const AxisAngle aa = toAxisAngle(q);
    const glm::dvec3 rv = toRotationVector(q);
    const EulerAngles euler = matrixToEuler(scene.sequence, exact.value());
    ImGui::Text("q = (%.4f, %.4f, %.4f, %.4f)", clean(q.w), clean(q.x), clean(q.y), clean(q.z));
    ImGui::Text("axis (%.3f, %.3f, %.3f)  angle %.2f°", clean(aa.axis.x), clean(aa.axis.y), clean(aa.axis.z),
                clean(radToDeg(aa.angleRad)));
    ImGui::Text("rotation vector (%.4f, %.4f, %.4f) rad", clean(rv.x), clean(rv.y), clean(rv.z));
    ImGui::Text("%s = (%.2f°, %.2f°, %.2f°)", scene.sequence.name().c_str(), clean(radToDeg(euler.anglesRad.x)),
                clean(radToDeg(euler.anglesRad.y)), clean(radToDeg(euler.anglesRad.z)));
    if (euler.gimbalLock) {
        ImGui::SameLine();
        ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.3f, 1.0f), " gimbal lock");
    }
    ImGui::PopFont();
}

}  // namespace

void drawStatePanel(const Scene& scene, const FrameDescription& frame, const UiFonts& fonts) {
    if (frame.panel.z <= 0 || frame.panel.w <= 0) return;
    ImGui::SetNextWindowPos(ImVec2(static_cast<float>(frame.panel.x), static_cast<float>(frame.panel.y)));
    ImGui::SetNextWindowSize(ImVec2(static_cast<float>(frame.panel.z), static_cast<float>(frame.panel.w)));
    // No background: the renderer clears the panel strip (frame.h, panelColor).
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize |
                                   ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus;
    ImGui::Begin("State", nullptr, flags);
    // A scene that follows its path adds the path's speed plot and totals.
    if (ImGui::BeginTable("views", scene.path.enabled ? 3 : 2, ImGuiTableFlags_BordersInnerV)) {
        ImGui::TableNextColumn();
        readouts("Euler view", scene, frame.euler.bodyRotation, fonts);
        ImGui::TableNextColumn();
        readouts("Quaternion view", scene, frame.quat.bodyRotation, fonts);
        if (scene.path.enabled) {
            ImGui::TableNextColumn();
            drawPathSummary(scene, fonts, ImGui::GetFontSize() / kBodyFontPixels);
        }
        ImGui::EndTable();
    }
    ImGui::End();
    drawLessonState(scene, frame, fonts, ImGui::GetFontSize() / kBodyFontPixels);
}

}  // namespace gimbal
