// command_line.h — gimbal-lab's command line (DESIGN.md, "Command lines"):
//
//   gimbal-lab [SCENE.json | --tour [STEP]] [--model FILE.glb] [--fullscreen] [--ui-scale S]
//              [--palette standard|safe] [--window-size WxH] [--frames N] [--screenshot OUT.png]
//              [--bench-frames N] [--script FILE] [--dump-orientations OUT.json]
//
// Parsing only, no window: the tests check every rule here directly.
#pragma once

#include "scene/frame.h"

#include "core/result.h"
#include "scene/scene.h"

#include <optional>
#include <string>
#include <vector>

namespace gimbal {

inline constexpr float kMinUiScale = 0.25f;
inline constexpr float kMaxUiScale = 4.0f;
inline constexpr int kMinWindowSide = 200;
inline constexpr int kMaxWindowSide = 16384;
inline constexpr int kMaxFrames = 1000000;
// Frames drawn for --screenshot without --frames: ImGui settles a new window's
// layout in its first frame, so the second frame is the first true picture.
inline constexpr int kDefaultScreenshotFrames = 2;

struct AppOptions {
    std::string scenePath;
    std::string modelPath;
    bool fullscreen = false;
    float uiScale = 1.0f;  // multiplies the automatic scale (DPI and window size)
    Theme theme = Theme::Dark;
    std::optional<Palette> palette;  // over the scene's own, and kept through presets and the tour
    int windowWidth = 0;  // 0: chosen from the monitor
    int windowHeight = 0;
    int frames = 0;  // > 0: draw this many frames (after the script), then exit
    std::string screenshotPath;
    int benchFrames = 0;  // > 0: after the script, redraw this many frames, print timings as JSON, exit
    std::string scriptPath;
    std::string dumpPath;
    int tourStep = 0;  // > 0: start the lecture tour at this step (from 1)
    bool help = false;

    // True when no one is expected to watch: frames are counted, time is
    // simulated at 60 frames per second and the pointer is ignored, so the
    // same command gives the same pixels.
    bool automated() const { return frames > 0 || benchFrames > 0; }
};

// The usage text printed by --help.
const char* usageText();

// Reads argv[1..]; an error names the flag and what it expected.
Result<AppOptions> parseCommandLine(const std::vector<std::string>& args);

}  // namespace gimbal
