#include "app/orientation_dump.h"

#include <nlohmann/json.hpp>

#include "core/angles.h"
#include "core/axis_angle.h"
#include "core/matrix.h"
#include "io/files.h"
#include "scene/frame.h"

namespace gimbal {

namespace {

using nlohmann::json;

json rows(const glm::dmat3& m) {
    json out = json::array();
    for (int r = 0; r < 3; ++r) out.push_back({m[0][r], m[1][r], m[2][r]});
    return out;
}

json side(const Scene& scene, const glm::dmat3& rotation, const glm::dmat3* before) {
    json out;
    out["matrix"] = rows(rotation);
    const auto exact = asRotation(rotation, 1e-6);
    if (!exact.ok()) {
        out["not_a_rotation"] = true;
        return out;
    }
    const Quat q = canonical(matrixToQuat(exact.value()));
    out["quaternion"] = {q.w, q.x, q.y, q.z};
    const EulerAngles euler = matrixToEuler(scene.sequence, exact.value());
    out["extracted_deg"] = {radToDeg(euler.anglesRad.x), radToDeg(euler.anglesRad.y), radToDeg(euler.anglesRad.z)};
    out["gimbal_lock"] = euler.gimbalLock;
    if (before != nullptr) {
        const auto previous = asRotation(*before, 1e-6);
        if (previous.ok()) {
            const AxisAngle turn = toAxisAngle(matrixToQuat(exact.value() * glm::transpose(previous.value())));
            out["turn"] = {{"axis", {turn.axis.x, turn.axis.y, turn.axis.z}}, {"deg", radToDeg(turn.angleRad)}};
        }
    }
    return out;
}

}  // namespace

std::string OrientationDump::toJson() const {
    json steps = json::array();
    for (std::size_t i = 0; i < steps_.size(); ++i) {
        const DumpStep& step = steps_[i];
        const Scene& scene = step.scene;
        const glm::dmat3 euler = eulerViewRotation(scene);
        const glm::dmat3 quat = quatViewRotation(scene);
        glm::dmat3 eulerBefore(1.0);
        glm::dmat3 quatBefore(1.0);
        if (i > 0) {
            eulerBefore = eulerViewRotation(steps_[i - 1].scene);
            quatBefore = quatViewRotation(steps_[i - 1].scene);
        }
        json s;
        s["step"] = i;
        s["command"] = step.command;
        s["sequence"] = scene.sequence.name();
        s["slider_axes"] = kSliderAxesNames.nameOf(scene.sliderAxes);
        s["euler_deg"] = {scene.eulerDeg.x, scene.eulerDeg.y, scene.eulerDeg.z};
        s["euler"] = side(scene, euler, i > 0 ? &eulerBefore : nullptr);
        s["quat"] = side(scene, quat, i > 0 ? &quatBefore : nullptr);
        s["quat_state"] = {scene.quatState.w, scene.quatState.x, scene.quatState.y, scene.quatState.z};
        s["camera"] = {{"yaw_deg", scene.camera.yawDeg},
                       {"pitch_deg", scene.camera.pitchDeg},
                       {"distance", scene.camera.distance}};
        s["title"] = scene.title;
        s["model"] = step.model;
        s["path_enabled"] = scene.path.enabled;
        s["path"] = {{"a_deg", {scene.path.keyADeg.x, scene.path.keyADeg.y, scene.path.keyADeg.z}},
                     {"b_deg", {scene.path.keyBDeg.x, scene.path.keyBDeg.y, scene.path.keyBDeg.z}},
                     {"t", scene.path.t},
                     {"playing", scene.path.playing},
                     {"interpolation", kPathInterpolationNames.nameOf(scene.path.interpolation)}};
        s["message"] = step.message;
        s["message_kind"] = step.messageKind;
        s["error_banner_drawn"] = step.errorBannerDrawn;
        s["jump_highlight_drawn"] = step.jumpHighlightDrawn;
        s["help_drawn"] = step.helpDrawn;
        s["panel_shown"] = step.panelShown;
        s["caption_shown"] = step.captionShown;
        s["history_jump"] = step.historyJump;
        s["tour_step"] = step.tourStep;
        s["tour_steps"] = step.tourSteps;
        s["lesson"] = kLessonKindNames.nameOf(scene.lesson.kind);
        const auto rect = [](const glm::vec4& r) { return json{r.x, r.y, r.z, r.w}; };
        const glm::ivec4& area = step.lessonArea;
        s["layout"] = {{"alpha", rect(step.angleSliderRects[0])},
                       {"beta", rect(step.angleSliderRects[1])},
                       {"gamma", rect(step.angleSliderRects[2])},
                       {"file", rect(step.fileFieldRect)},
                       {"lesson_area", {area.x, area.y, area.z, area.w}}};
        steps.push_back(std::move(s));
    }
    // Invalid UTF-8 in a message (a file name, say) must not abort the dump.
    return json{{"gimbal_lab_orientations", 1}, {"steps", steps}}.dump(2, ' ', false, json::error_handler_t::replace) +
           "\n";
}

Result<bool> OrientationDump::write(const std::string& path, const std::vector<FileIdentity>& inputs) const {
    auto written = writeFileAtomic(path, toJson(), inputs);
    if (!written) return Result<bool>::failure(path + ": cannot write: " + written.error());
    return Result<bool>::success(true);
}

}  // namespace gimbal
