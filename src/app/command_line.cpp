#include "app/command_line.h"

#include <cctype>

#include "app/tour.h"
#include "io/numbers.h"

namespace gimbal {

namespace {

using Parsed = Result<AppOptions>;

bool parseCount(const std::string& text, int maximum, int& out) {
    return parseWholeNumber(text, 1, maximum, out) == NumberError::None;
}

bool parseScale(const std::string& text, float& out) {
    double value = 0.0;
    if (parseDecimalNumber(text, value) != NumberError::None || value < kMinUiScale || value > kMaxUiScale)
        return false;
    out = static_cast<float>(value);
    return true;
}

bool parseWindowSize(const std::string& text, int& width, int& height) {
    return parseSize(text, kMinWindowSide, kMaxWindowSide, width, height) == NumberError::None;
}

}  // namespace

const char* usageText() {
    return "usage: gimbal-lab [SCENE.json | --tour [STEP]] [--model FILE.glb] [--fullscreen] [--ui-scale S]\n"
           "                  [--theme dark|light] [--palette standard|safe] [--window-size WxH] [--frames N]\n"
           "                  [--screenshot OUT.png]\n"
           "                  [--bench-frames N] [--script FILE] [--dump-orientations OUT.json]\n"
           "  SCENE.json            a scene to open (docs/scene-format.md)\n"
           "  --tour [STEP]         start the lecture tour at STEP (from 1; default 1); in the tour\n"
           "                        PageDown, Right and Space go on, PageUp and Left go back; T leaves it\n"
           "  --model FILE          a .glb or .gltf to show instead of the sword, or builtin:aircraft\n"
           "  --fullscreen          start fullscreen (F11 toggles)\n"
           "  --ui-scale S          text and panel size, 0.25 to 4, times the automatic scale\n"
           "  --theme NAME          dark (default, for a darkened hall) or light (for a daylight room)\n"
           "  --palette P           the colours: standard, or safe (colour-blind safe); V switches\n"
           "  --window-size WxH     window size in screen pixels (default: from the monitor)\n"
           "  --frames N            draw N frames (after the script), then exit\n"
           "  --screenshot OUT.png  with --frames: save the last frame, panel included (default N: 2)\n"
           "  --bench-frames N      redraw N frames as fast as possible, print timings as JSON, exit\n"
           "                        (after the script, if any, which sets up what is measured)\n"
           "  --script FILE         scripted input, one command per frame (docs/window.md)\n"
           "  --dump-orientations OUT.json  write both sides' orientations after every script step\n"
           "Without a display, use gimbal-render for pictures.\n";
}

Result<AppOptions> parseCommandLine(const std::vector<std::string>& args) {
    AppOptions options;
    bool framesGiven = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        auto value = [&](std::string& out) {
            if (i + 1 >= args.size()) return false;
            out = args[++i];
            return true;
        };
        std::string v;
        const bool takesValue = arg == "--model" || arg == "--ui-scale" || arg == "--theme" || arg == "--palette" ||
                                arg == "--window-size" || arg == "--frames" || arg == "--screenshot" ||
                                arg == "--bench-frames" || arg == "--script" || arg == "--dump-orientations";
        if (takesValue && !value(v)) return Parsed::failure(arg + ": missing value");
        if (arg == "-h" || arg == "--help") {
            options.help = true;
        } else if (arg == "--tour") {
            const int count = static_cast<int>(tourSteps().size());
            options.tourStep = 1;
            // The step is optional: a following word that is not a flag or a
            // scene file is the step, and must be one.
            const std::string next = i + 1 < args.size() ? args[i + 1] : "";
            const bool negative =
                next.size() > 1 && next[0] == '-' && std::isdigit(static_cast<unsigned char>(next[1]));
            if (!next.empty() && (next[0] != '-' || negative) && next.find(".json") == std::string::npos) {
                const std::string& step = args[++i];
                if (!parseCount(step, count, options.tourStep))
                    return Parsed::failure("--tour: expected a step from 1 to " + std::to_string(count) + ", got \"" +
                                           step + "\"");
            }
        } else if (arg == "--fullscreen") {
            options.fullscreen = true;
        } else if (arg == "--model") {
            options.modelPath = v;
        } else if (arg == "--ui-scale") {
            if (!parseScale(v, options.uiScale))
                return Parsed::failure("--ui-scale: expected a number from 0.25 to 4, got \"" + v + "\"");
        } else if (arg == "--theme") {
            const auto theme = kThemeNames.parse(v);
            if (!theme) return Parsed::failure("--theme: expected " + kThemeNames.orList() + ", got \"" + v + "\"");
            options.theme = *theme;
        } else if (arg == "--palette") {
            options.palette = kPaletteNames.parse(v);
            if (!options.palette)
                return Parsed::failure("--palette: expected " + kPaletteNames.orList() + ", got \"" + v + "\"");
        } else if (arg == "--window-size") {
            if (!parseWindowSize(v, options.windowWidth, options.windowHeight))
                return Parsed::failure("--window-size: expected WxH from 200x200 to 16384x16384, got \"" + v + "\"");
        } else if (arg == "--frames") {
            if (!parseCount(v, kMaxFrames, options.frames))
                return Parsed::failure("--frames: expected a whole number from 1 to 1000000, got \"" + v + "\"");
            framesGiven = true;
        } else if (arg == "--bench-frames") {
            if (!parseCount(v, kMaxFrames, options.benchFrames))
                return Parsed::failure("--bench-frames: expected a whole number from 1 to 1000000, got \"" + v + "\"");
        } else if (arg == "--screenshot") {
            options.screenshotPath = v;
        } else if (arg == "--script") {
            options.scriptPath = v;
        } else if (arg == "--dump-orientations") {
            options.dumpPath = v;
        } else if (!arg.empty() && arg[0] == '-') {
            return Parsed::failure("unknown option " + arg);
        } else if (options.scenePath.empty()) {
            options.scenePath = arg;
        } else {
            return Parsed::failure("more than one scene given: " + options.scenePath + " and " + arg);
        }
    }
    if (options.help) return Parsed::success(options);
    if (options.tourStep > 0 && !options.scenePath.empty())
        return Parsed::failure("--tour starts at a tour step: drop the scene " + options.scenePath);
    if (!options.screenshotPath.empty() && !framesGiven) options.frames = kDefaultScreenshotFrames;
    if (options.benchFrames > 0 && (framesGiven || !options.screenshotPath.empty() || !options.dumpPath.empty()))
        return Parsed::failure("--bench-frames only measures: drop --frames, --screenshot and --dump-orientations");
    return Parsed::success(options);
}

}  // namespace gimbal
