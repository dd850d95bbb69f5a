// gimbal-render — renders a scene headless through OSMesa to PNG.
//
//   gimbal-render [SCENE.json] -o OUT.png [--size WxH] [--t T] [--ui] [--model FILE]
//   gimbal-render SCENE.json --frames N -o 'frame_%03d.png'    (t from 0 to 1)
//   gimbal-render [SCENE.json] --bench N [--size WxH] [--ui]   (timing, no files)
//   gimbal-render SCENE.json --video OUT.mp4|OUT.gif [--frames N]  (a clip, through ffmpeg)
//
// Exit status 0 on success, 1 for a failure, 2 for a bad command line; one
// line on stderr either way. PNGs are written to a temporary name and
// renamed, so no partial or corrupt file is ever left behind.
#include <glad/gl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "assets/gltf_loader.h"
#include "headless/osmesa_context.h"
#include "headless/video.h"
#include "render/image.h"
#include "render/picture.h"
#include "render/timing.h"
#include "scene/scene_json.h"

namespace gimbal {
namespace {

constexpr int kMinSize = 16;
constexpr int kMaxSize = 8192;

struct Options {
    std::string scenePath;
    std::string outPath;
    std::string modelPath;
    int width = 1280;
    int height = 720;
    std::optional<double> t;
    bool ui = false;
    int frames = 0;
    int bench = 0;
    std::string videoPath;
    AntiAliasing antiAliasing = AntiAliasing::Auto;
    bool glInfo = false;
};

const char* kUsage =
    "usage: gimbal-render [SCENE.json] -o OUT.png [--size WxH] [--t T] [--ui] [--model FILE]\n"
    "                     [--frames N] [--video OUT.mp4|OUT.gif] [--bench N] [--aa auto|none|edges|fxaa|msaa]\n"
    "  -o OUT.png     output file; with --frames, a pattern with one %d (e.g. out_%03d.png)\n"
    "  --size WxH     image size, 16x16 to 8192x8192 (default 1280x720)\n"
    "  --t T          position on the scene's path, in [0, 1]\n"
    "  --ui           include the state panel under the two views\n"
    "  --model FILE   a .glb or .gltf to show instead of the sword\n"
    "  --frames N     render N frames over t = 0..1 of the scene's path\n"
    "  --video OUT    the path's frames as a clip, OUT.mp4 or OUT.gif (needs ffmpeg on PATH;\n"
    "                 60 frames at 30 per second unless --frames N)\n"
    "  --bench N      render N frames without writing files; print timings as JSON\n"
    "  --aa MODE      anti-aliasing (auto: edge strips on software GL, 4x MSAA on hardware)\n"
    "  --gl-info      print the OpenGL vendor, renderer and version, then exit\n";

[[noreturn]] void fail(int status, const std::string& message) {
    std::fprintf(stderr, "gimbal-render: %s\n", message.c_str());
    std::exit(status);
}

[[noreturn]] void usageError(const std::string& message) {
    fail(2, message + " (see gimbal-render --help)");
}

int parseCount(const std::string& flag, const std::string& text, int maximum) {
    char* end = nullptr;
    errno = 0;
    const long value = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || errno != 0 || value < 1 || value > maximum)
        usageError(flag + ": expected a whole number from 1 to " + std::to_string(maximum) + ", got \"" + text + "\"");
    return static_cast<int>(value);
}

void parseSize(const std::string& text, Options& options) {
    int w = 0;
    int h = 0;
    char extra = 0;
    if (std::sscanf(text.c_str(), "%dx%d%c", &w, &h, &extra) != 2)
        usageError("--size: expected WxH such as 1280x720, got \"" + text + "\"");
    if (w < kMinSize || h < kMinSize || w > kMaxSize || h > kMaxSize)
        usageError("--size: " + text + " is outside 16x16 to 8192x8192");
    options.width = w;
    options.height = h;
}

double parseT(const std::string& text) {
    char* end = nullptr;
    const double t = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(t) || t < 0.0 || t > 1.0)
        usageError("--t: expected a number in [0, 1], got \"" + text + "\"");
    return t;
}

// True when the pattern holds exactly one integer conversion (%d, %03d) and
// no other conversion but %%.
bool isFramePattern(const std::string& pattern) {
    int conversions = 0;
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        if (pattern[i] != '%') continue;
        if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
            ++i;
            continue;
        }
        std::size_t j = i + 1;
        while (j < pattern.size() && (std::isdigit(static_cast<unsigned char>(pattern[j])) != 0)) ++j;
        if (j >= pattern.size() || pattern[j] != 'd' || j - i > 4) return false;
        ++conversions;
        i = j;
    }
    return conversions == 1;
}

Options parseArguments(int argc, char** argv) {
    Options options;
    auto value = [&](int& i, const std::string& flag) -> std::string {
        if (i + 1 >= argc) usageError(flag + ": missing value");
        return argv[++i];
    };
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "-h" || arg == "--help") {
            std::fputs(kUsage, stdout);
            std::exit(0);
        } else if (arg == "-o" || arg == "--output") {
            options.outPath = value(i, arg);
        } else if (arg == "--size") {
            parseSize(value(i, arg), options);
        } else if (arg == "--t") {
            options.t = parseT(value(i, arg));
        } else if (arg == "--gl-info") {
            options.glInfo = true;
        } else if (arg == "--ui") {
            options.ui = true;
        } else if (arg == "--model") {
            options.modelPath = value(i, arg);
        } else if (arg == "--frames") {
            options.frames = parseCount(arg, value(i, arg), 100000);
        } else if (arg == "--video") {
            options.videoPath = value(i, arg);
        } else if (arg == "--bench") {
            options.bench = parseCount(arg, value(i, arg), 1000000);
        } else if (arg == "--aa") {
            const std::string mode = value(i, arg);
            if (mode == "auto") options.antiAliasing = AntiAliasing::Auto;
            else if (mode == "none") options.antiAliasing = AntiAliasing::None;
            else if (mode == "edges") options.antiAliasing = AntiAliasing::Edges;
            else if (mode == "fxaa") options.antiAliasing = AntiAliasing::Fxaa;
            else if (mode == "msaa") options.antiAliasing = AntiAliasing::Msaa4;
            else usageError("--aa: expected auto, none, edges, fxaa or msaa, got \"" + mode + "\"");
        } else if (!arg.empty() && arg[0] == '-') {
            usageError("unknown option " + arg);
        } else if (options.scenePath.empty()) {
            options.scenePath = arg;
        } else {
            usageError("more than one scene given: " + options.scenePath + " and " + arg);
        }
    }
    if (options.glInfo) return options;
    if (!options.videoPath.empty()) {
        if (!options.outPath.empty() || options.bench > 0 || options.t)
            usageError("--video writes the clip itself: drop -o, --t and --bench");
        auto format = videoFormatOf(options.videoPath);
        if (!format) usageError(format.error());
        return options;
    }
    if (options.bench == 0 && options.outPath.empty()) usageError("no output file (-o OUT.png)");
    if (options.bench > 0 && (options.frames > 0 || !options.outPath.empty()))
        usageError("--bench writes no files: drop -o and --frames");
    if (options.frames > 0 && !isFramePattern(options.outPath))
        usageError("--frames: the output must be a pattern with one %d, such as frame_%03d.png");
    if (options.frames > 0 && options.t) usageError("--frames sets t itself: drop --t");
    return options;
}

Scene loadScene(const Options& options) {
    if (options.scenePath.empty()) return Scene{};
    auto loaded = readSceneFile(options.scenePath);
    if (!loaded) fail(1, loaded.error());
    for (const std::string& warning : loaded.value().warnings)
        std::fprintf(stderr, "gimbal-render: warning: %s\n", warning.c_str());
    return loaded.value().scene;
}

// The model to show: --model, else the scene's model (relative to the scene
// file), else the built-in sword. `fit` is true for anything but the sword.
Model loadBody(const Options& options, const Scene& scene, bool& fit) {
    std::string path = options.modelPath;
    if (path.empty() && !scene.model.empty()) {
        const std::filesystem::path modelPath(scene.model);
        path = modelPath.is_absolute()
                   ? scene.model
                   : (std::filesystem::path(options.scenePath).parent_path() / modelPath).string();
    }
    fit = !path.empty();
    auto model = path.empty() ? loadBuiltinSword() : loadModel(path);
    if (!model) fail(1, model.error());
    return model.value();
}

Image readBack(const OsMesaContext& context) {
    glFinish();
    Image image;
    image.width = context.width();
    image.height = context.height();
    image.rgba = context.pixels();
    flipRows(image);  // OSMesa's rows are bottom-up, PNG's top-down
    for (std::size_t p = 3; p < image.rgba.size(); p += 4) image.rgba[p] = 255;  // opaque output
    return image;
}

std::string framePath(const std::string& pattern, int index) {
    std::vector<char> buffer(pattern.size() + 32);
    std::snprintf(buffer.data(), buffer.size(), pattern.c_str(), index);
    return buffer.data();
}

// The resident set size in KiB (VmRSS of /proc/self/status), or -1 where
// there is none.
long residentKib() {
    std::FILE* status = std::fopen("/proc/self/status", "r");
    if (status == nullptr) return -1;
    long kib = -1;
    char line[256];
    while (std::fgets(line, sizeof line, status) != nullptr) {
        if (std::sscanf(line, "VmRSS: %ld kB", &kib) == 1) break;
    }
    std::fclose(status);
    return kib;
}

void runBench(const Options& options, Renderer& renderer, UiContext& ui, const Scene& scene) {
    using Clock = std::chrono::steady_clock;
    PictureOptions picture;
    picture.width = options.width;
    picture.height = options.height;
    picture.showPanel = options.ui;
    // Reserved up front, so that the timings themselves do not show up as
    // growth of the resident set.
    std::vector<double> frameMs;
    std::vector<double> baselineMs;
    frameMs.reserve(static_cast<std::size_t>(options.bench));
    baselineMs.reserve(static_cast<std::size_t>(options.bench));
    // The floor: clearing the same buffer and reading it back, nothing drawn.
    // Timed after every frame rather than in a run of its own, so that both
    // see the same load on a shared machine.
    std::vector<std::uint8_t> pixels(static_cast<std::size_t>(options.width) * options.height * 4);
    const auto clearAndReadBack = [&](int i) {
        const auto start = Clock::now();
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glViewport(0, 0, options.width, options.height);
        glClearColor(0.1f, 0.1f, 0.1f + 0.001f * static_cast<float>(i % 100), 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glReadPixels(0, 0, options.width, options.height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
        return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    };
    long rssStartKib = -1;
    for (int i = 0; i < options.bench; ++i) {
        Scene animated = scene;
        animated.camera.yawDeg += 360.0 * i / options.bench;  // a changing picture, not a cached one
        // A scene with a path travels along it, as the window does in play.
        if (scene.path.enabled) animated.path.t = options.bench == 1 ? 0.0 : static_cast<double>(i) / (options.bench - 1);
        const auto start = Clock::now();
        auto drawn = drawPicture(renderer, ui, animated, picture);
        if (!drawn) fail(1, drawn.error());
        glFinish();
        frameMs.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
        baselineMs.push_back(clearAndReadBack(i));
        // After the first frame: what it allocates once (shaders, fonts,
        // buffers) is not growth.
        if (i == 0) rssStartKib = residentKib();
    }
    const long rssEndKib = residentKib();
    const double median = percentile(frameMs, 0.5);
    const double baseline = percentile(baselineMs, 0.5);
    std::printf(
        "{\"frames\": %d, \"width\": %d, \"height\": %d, \"ui\": %s, \"ms_median\": %.3f, \"ms_p95\": %.3f, "
        "\"fps\": %.1f, \"baseline_clear_readback_ms_median\": %.3f, \"ratio_to_baseline\": %.2f, "
        "\"rss_kib_after_first_frame\": %ld, \"rss_kib_after_last_frame\": %ld, "
        "\"antialiasing\": \"%s\", \"gl_renderer\": \"%s\"}\n",
        options.bench, options.width, options.height, options.ui ? "true" : "false", median,
        percentile(frameMs, 0.95), 1000.0 / median, baseline, median / baseline,
        rssStartKib, rssEndKib, antiAliasingName(renderer.antiAliasing()),
        jsonEscape(renderer.info().renderer).c_str());
}

// The path from t = 0 to 1 as a clip (--video).
constexpr int kVideoFrames = 60;
constexpr int kVideoFps = 30;

void writeVideo(const Options& options, const std::string& ffmpeg, Renderer& renderer, UiContext& ui,
                const OsMesaContext& context, Scene scene, const PictureOptions& picture) {
    const int frames = options.frames > 0 ? options.frames : kVideoFrames;
    auto opened = VideoWriter::open(ffmpeg, options.videoPath, videoFormatOf(options.videoPath).value(),
                                    options.width, options.height, kVideoFps);
    if (!opened) fail(1, opened.error());
    std::unique_ptr<VideoWriter> video = opened.take();
    // fail() exits without unwinding: the writer is closed first, so that
    // ffmpeg ends and its half-written temporary file is removed.
    const auto stop = [&](const std::string& message) {
        video.reset();
        fail(1, message);
    };
    for (int i = 0; i < frames; ++i) {
        scene.path.t = frames == 1 ? 0.0 : static_cast<double>(i) / (frames - 1);
        auto drawn = drawPicture(renderer, ui, scene, picture);
        if (!drawn) stop(drawn.error());
        auto added = video->add(readBack(context));
        if (!added) stop(added.error());
    }
    auto finished = video->finish();
    if (!finished) stop(finished.error());
}

void printGlInfo() {
    auto context = OsMesaContext::create(kMinSize, kMinSize);
    if (!context) fail(1, context.error());
    auto info = loadGl(OsMesaContext::loader());
    if (!info) fail(1, info.error());
    std::printf("GL_VENDOR: %s\nGL_RENDERER: %s\nGL_VERSION: %s\n", info.value().vendor.c_str(),
                info.value().renderer.c_str(), info.value().version.c_str());
}

int run(int argc, char** argv) {
    const Options options = parseArguments(argc, argv);
    if (options.glInfo) {
        printGlInfo();
        return 0;
    }
    Scene scene = loadScene(options);
    if (options.t || options.frames > 0 || !options.videoPath.empty()) {
        if (!scene.path.enabled)
            usageError(std::string(options.t ? "--t" : !options.videoPath.empty() ? "--video" : "--frames") +
                       ": the scene has no path (path.enabled is false)");
    }
    // Before anything is rendered: without ffmpeg there is no clip.
    const std::string ffmpeg = options.videoPath.empty() ? "" : findFfmpeg();
    if (!options.videoPath.empty() && ffmpeg.empty())
        fail(1, "--video needs ffmpeg, which is not on PATH; install it, or write a PNG sequence with --frames N -o "
                "'frame_%03d.png'");
    if (options.t) scene.path.t = *options.t;
    bool fit = false;
    const Model body = loadBody(options, scene, fit);

    auto context = OsMesaContext::create(options.width, options.height);
    if (!context) fail(1, context.error());
    RendererOptions rendererOptions;
    rendererOptions.antiAliasing = options.antiAliasing;
    auto created = Renderer::create(OsMesaContext::loader(), rendererOptions);
    if (!created) fail(1, created.error());
    std::unique_ptr<Renderer> renderer = created.take();
    renderer->setBody(body, fit);
    // Text scales with the image, so every size shows the same layout; a
    // portrait image is measured as the landscape one turned on its side.
    const double longSide = std::max(options.width, options.height);
    const double shortSide = std::min(options.width, options.height);
    UiContext ui(static_cast<float>(std::clamp(std::min(longSide / 1280.0, shortSide / 720.0), 0.25, 8.0)));
    uploadFonts(*renderer, ui);

    if (options.bench > 0) {
        runBench(options, *renderer, ui, scene);
        return 0;
    }
    PictureOptions picture;
    picture.width = options.width;
    picture.height = options.height;
    picture.showPanel = options.ui;
    if (!options.videoPath.empty()) {
        writeVideo(options, ffmpeg, *renderer, ui, *context.value(), scene, picture);
        return 0;
    }
    const int frames = std::max(options.frames, 1);
    for (int i = 0; i < frames; ++i) {
        if (options.frames > 0) scene.path.t = frames == 1 ? 0.0 : static_cast<double>(i) / (frames - 1);
        auto drawn = drawPicture(*renderer, ui, scene, picture);
        if (!drawn) fail(1, drawn.error());
        const std::string path = options.frames > 0 ? framePath(options.outPath, i) : options.outPath;
        auto written = writePngAtomic(readBack(*context.value()), path);
        if (!written) fail(1, written.error());
    }
    return 0;
}

}  // namespace
}  // namespace gimbal

int main(int argc, char** argv) { return gimbal::run(argc, argv); }
