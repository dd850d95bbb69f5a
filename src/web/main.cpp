// The web page's entry points (docs/web.md): main starts the page and its
// animation frames; the functions below are what page.js calls (listed in
// src/web/CMakeLists.txt's EXPORTED_FUNCTIONS).
#include <emscripten.h>

#include <string>
#include <vector>

#include "web/web_page.h"

namespace {

gimbal::WebPage& page() {
    static gimbal::WebPage thePage;
    return thePage;
}

void frame() { page().frame(); }

// The answers of the functions that return text live until the next call.
const char* keep(std::string text) {
    static std::string kept;
    kept = std::move(text);
    return kept.c_str();
}

}  // namespace

extern "C" {

// Names of files page.js wrote into /uploads, one per line.
EMSCRIPTEN_KEEPALIVE void gimbal_open_uploads(const char* names) {
    std::vector<std::string> list;
    std::string line;
    for (const char* c = names; *c != '\0'; ++c) {
        if (*c == '\n') {
            if (!line.empty()) list.push_back(line);
            line.clear();
        } else {
            line += *c;
        }
    }
    if (!line.empty()) list.push_back(line);
    page().openUploads(list);
}

EMSCRIPTEN_KEEPALIVE void gimbal_restart() { page().restart(); }
EMSCRIPTEN_KEEPALIVE void gimbal_tour_step(int step) { page().execute(gimbal::cmd::TourStep{step - 1}); }
EMSCRIPTEN_KEEPALIVE void gimbal_dismiss_message() { page().execute(gimbal::cmd::DismissMessage{}); }
EMSCRIPTEN_KEEPALIVE void gimbal_scale_ui(double factor) { page().execute(gimbal::cmd::ScaleUi{factor}); }
EMSCRIPTEN_KEEPALIVE void gimbal_screenshot() { page().execute(gimbal::cmd::Screenshot{}); }
EMSCRIPTEN_KEEPALIVE void gimbal_save() { page().execute(gimbal::cmd::Save{}); }
EMSCRIPTEN_KEEPALIVE void gimbal_open() { page().execute(gimbal::cmd::Open{}); }
EMSCRIPTEN_KEEPALIVE void gimbal_toggle_fullscreen() { page().execute(gimbal::cmd::ToggleFullscreen{}); }
EMSCRIPTEN_KEEPALIVE const char* gimbal_state() { return keep(page().stateJson()); }
EMSCRIPTEN_KEEPALIVE const char* gimbal_link_scene() { return keep(page().linkSceneJson()); }
EMSCRIPTEN_KEEPALIVE int gimbal_busy() { return page().busy() ? 1 : 0; }
EMSCRIPTEN_KEEPALIVE int gimbal_frames() { return page().framesDrawn(); }

}  // extern "C"

int main(int argc, char** argv) {
    const std::vector<std::string> args(argv + 1, argv + argc);
    if (!page().start(args)) return 1;
    // The browser's animation frames; main returns and the page lives on.
    emscripten_set_main_loop(frame, 0, false);
    return 0;
}
