// orientation_dump.h — what --dump-orientations writes: both sides'
// orientations after every scripted step, so a test can show from the
// numbers what a lecturer sees (at the lock, α and γ turn the left sword
// about one world axis while the right sword turns about different ones).
//
//   {"gimbal_lab_orientations": 1, "steps": [
//     {"step": 0, "command": "(start)",
//      "sequence": "XYZ", "slider_axes": "world", "euler_deg": [α, β, γ],
//      "euler": {"matrix": [[row], [row], [row]], "quaternion": [w, x, y, z],
//                "extracted_deg": [a1, a2, a3], "gimbal_lock": false,
//                "turn": {"axis": [x, y, z], "deg": θ}},
//      "quat": { the same, for the right view },
//      "camera": {...}, "model": "", "path_enabled": false,
//      "path": {"a_deg": [...], "b_deg": [...], "t": 0, "playing": false, "interpolation": "slerp"},
//      "message": "", "message_kind": "none" | "note" | "error",
//      "error_banner_drawn": false, "jump_highlight_drawn": false,
//      "help_drawn": false, "panel_shown": true, "caption_shown": true,
//      "history_jump": false, "tour_step": 0, "tour_steps": 11,
//      "lesson": "none" | "rotation_2d" | "drift" | "optimiser"}, ...]}
// tour_step is the step shown, from 1, or 0 outside the tour. "layout":
// where the last frame drew the α, β, γ sliders and the File field
// ([x0, y0, x1, y1]) and the lesson's picture ([x, y, width, height]), in
// framebuffer pixels, zero when not drawn; the window tests click there. A window that
// was not automated (no --frames: driven by hand or by xdotool) ends with a
// step "(quit)", the state it was left in.
//
// Matrices are rows (v' = R·v). "turn" is the rotation from the previous
// step to this one in world axes, R_now·R_beforeᵀ, as axis and angle (the
// axis is (1, 0, 0) for no turn). Quaternions are canonical.
#pragma once

#include "core/result.h"
#include "io/files.h"
#include "scene/scene.h"

#include <glm/vec4.hpp>

#include <array>

#include <string>
#include <vector>

namespace gimbal {

struct DumpStep {
    std::string command;
    Scene scene;
    std::string model;  // the model shown, "" for the built-in sword
    std::string message;
    std::string messageKind;  // "none", "note" or "error"
    bool errorBannerDrawn = false;
    bool jumpHighlightDrawn = false;
    bool helpDrawn = false;
    bool panelShown = true;
    bool captionShown = true;
    bool historyJump = false;  // the quaternion side's newest history sample is a jump
    int tourStep = 0;  // from 1; 0 outside the tour
    int tourSteps = 0;
    // Where the last frame drew what a test clicks: (x0, y0, x1, y1) in
    // framebuffer pixels, zero when not drawn; the lesson's picture as
    // (x, y, width, height).
    std::array<glm::vec4, 3> angleSliderRects{};
    glm::vec4 fileFieldRect{0.0f};
    glm::ivec4 lessonArea{0};
};

class OrientationDump {
public:
    void add(DumpStep step) { steps_.push_back(std::move(step)); }
    std::size_t size() const { return steps_.size(); }
    std::string toJson() const;
    // Writes to a temporary file in the same folder and renames it, so a
    // reader never sees half a dump.
    // Atomically (io/files.h); never over one of `inputs`.
    Result<bool> write(const std::string& path, const std::vector<FileIdentity>& inputs = {}) const;

private:
    std::vector<DumpStep> steps_;
};

}  // namespace gimbal
