// gimbal-lab --bench-frames N (lecture_window.h): the cost of a frame while
// the lecturer drags a slider, as one line of JSON.
#include "app/lecture_window.h"

#include <imgui.h>
#include <nlohmann/json.hpp>

#include <algorithm>

#include "io/files.h"
#include "io/messages.h"
#include "render/timing.h"

namespace gimbal {

int LectureWindow::bench() {
    // Every frame is drawn in full and the camera turns a little each time,
    // so nothing can be skipped or cached: the cost of a frame while the
    // lecturer drags a slider.
    // The script sets up the state to measure (a preset, the panel hidden),
    // one command per frame as always; those frames are not timed.
    while (!scriptFinished() && !quit_) {
        glfwPollEvents();
        stepScript();
        lab_.recordHistory();
        if (!drawFrame(kAutomatedFrameSeconds)) return exitStatus_;
        glfwSwapBuffers(window_->handle());
    }
    // A window made fullscreen reaches its size a few events later: the UI
    // scale of the size measured, as the loop would choose it.
    for (int i = 0; i < 3; ++i) {
        glfwPollEvents();
        if (!drawFrame(kAutomatedFrameSeconds)) return exitStatus_;
        glfwSwapBuffers(window_->handle());
    }
    if (const float scale = wantedUiScale(); scale != ui_->uiScale()) rebuildUi(scale);
    const int frames = options_.benchFrames;
    std::vector<double> total, events, panel, picture, finish, swap;
    const double yaw = lab_.scene().camera.yawDeg;
    // The timed frames are interactive ones, as while the lecturer drags a
    // slider; still frames (anti-aliased on software GL) are timed after them.
    benchmarking_ = true;
    renderer_->setInteractive(true);
    for (int i = 0; i < frames; ++i) {
        const Clock::time_point start = Clock::now();
        glfwPollEvents();
        deliverInput();
        std::vector<Command> pending;
        pending.swap(pending_);
        for (const Command& command : pending) execute(command);
        if (quit_ || glfwWindowShouldClose(window_->handle())) break;
        lab_.scene().camera.yawDeg = yaw + 360.0 * i / frames;
        lab_.recordHistory();
        const double tEvents = millisecondsSince(start);
        const Clock::time_point drawStart = Clock::now();
        if (!drawFrame(kAutomatedFrameSeconds)) return exitStatus_;
        const double tPicture = millisecondsSince(drawStart);
        const Clock::time_point finishStart = Clock::now();
        glFinish();
        const double tFinish = millisecondsSince(finishStart);
        const Clock::time_point swapStart = Clock::now();
        glfwSwapBuffers(window_->handle());
        const double tSwap = millisecondsSince(swapStart);
        total.push_back(millisecondsSince(start));
        events.push_back(tEvents);
        panel.push_back(lastPanel_.panelMs);
        picture.push_back(tPicture);
        finish.push_back(tFinish);
        swap.push_back(tSwap);
    }
    std::vector<double> still;
    renderer_->setInteractive(false);
    for (int i = 0; i < std::min(frames, 30); ++i) {
        const Clock::time_point start = Clock::now();
        lab_.scene().camera.yawDeg = yaw + 360.0 * i / frames;
        if (!drawFrame(kAutomatedFrameSeconds)) return exitStatus_;
        glFinish();
        glfwSwapBuffers(window_->handle());
        still.push_back(millisecondsSince(start));
    }
    // The floor under every frame in the same run, on the same load: a bare
    // clear of the window and its swap.
    std::vector<double> bare;
    for (int i = 0; i < std::min(frames, 60); ++i) {
        const Clock::time_point start = Clock::now();
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);  // as the renderer clears
        glFinish();
        glfwSwapBuffers(window_->handle());
        bare.push_back(millisecondsSince(start));
    }
    const glm::ivec2 fb = window_->framebufferSize();
    // What the UI hands the renderer each frame: llvmpipe's cost grows with
    // the number of triangles as much as with the pixels they cover.
    const ImDrawData* uiData = ImGui::GetDrawData();
    const int uiVertices = uiData != nullptr ? uiData->TotalVtxCount : 0;
    const int uiTriangles = uiData != nullptr ? uiData->TotalIdxCount / 3 : 0;
    const double median = percentile(total, 0.5);
    double sum = 0.0;
    for (double t : total) sum += t;
    nlohmann::ordered_json report;
    report["frames"] = total.size();
    report["width"] = fb.x;
    report["height"] = fb.y;
    report["ui_scale"] = rounded(ui_->uiScale());
    report["ms_median"] = rounded(median);
    report["ms_p95"] = rounded(percentile(total, 0.95));
    report["fps"] = rounded(median > 0.0 ? 1000.0 / median : 0.0, 1);
    report["fps_mean"] = rounded(sum > 0.0 ? 1000.0 * static_cast<double>(total.size()) / sum : 0.0, 1);
    report["stages_ms_median"] = {{"events", rounded(percentile(events, 0.5))},
                                  {"panel_ui", rounded(percentile(panel, 0.5))},
                                  {"picture_submit", rounded(percentile(picture, 0.5))},
                                  {"gl_finish", rounded(percentile(finish, 0.5))},
                                  {"swap", rounded(percentile(swap, 0.5))}};
    report["ui_vertices"] = uiVertices;
    report["ui_triangles"] = uiTriangles;
    report["baseline_clear_swap_ms_median"] = rounded(bare.empty() ? 0.0 : percentile(bare, 0.5));
    report["baseline_clear_swap_ms_p95"] = rounded(bare.empty() ? 0.0 : percentile(bare, 0.95));
    report["still_frames"] = still.size();
    report["still_ms_median"] = rounded(still.empty() ? 0.0 : percentile(still, 0.5));
    report["antialiasing"] = antiAliasingName(renderer_->antiAliasing());
    report["interactive_antialiasing"] = antiAliasingName(
        renderer_->antiAliasing() == AntiAliasing::Fxaa ? AntiAliasing::None : renderer_->antiAliasing());
    report["gl_renderer"] = cutText(renderer_->info().renderer, 200);
    writeStandardOutput(benchLine(report));
    return 0;
}

}  // namespace gimbal
