// gimbal-render — renders a scene headless through EGL or OSMesa to PNG.
//
//   gimbal-render [SCENE.json] -o OUT.png [--size WxH] [--t T] [--ui] [--model FILE]
//   gimbal-render SCENE.json --frames N -o 'frame_%03d.png'    (t from 0 to 1)
//   gimbal-render [SCENE.json] --bench N [--size WxH] [--ui]   (timing, no files)
//   gimbal-render SCENE.json --video OUT.mp4|OUT.gif [--frames N]  (a clip, through ffmpeg)
//   gimbal-render --info                                       (the context it would use)
//   any of them with --backend auto|egl|osmesa [--device N]    (headless/context.h)
//
// Exit status 0 on success, 1 for a failure, 2 for a bad command line, 128 +
// the signal after SIGINT, SIGTERM or SIGHUP; one line on stderr either way.
// Every output goes through the one atomic writer (io/files.h): no partial
// or corrupt file is ever left behind, not even on a signal, and nothing is
// written over a device, a FIFO, a link or one of the inputs.
#include <glad/gl.h>

#include <limits.h>
#include <nlohmann/json.hpp>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <new>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "assets/builtin_models.h"
#include "assets/gltf_loader.h"
#include "headless/context.h"
#include "headless/video.h"
#include "io/files.h"
#include "io/messages.h"
#include "io/numbers.h"
#include "io/signals.h"
#include "picture/picture.h"
#include "render/image.h"
#include "render/timing.h"
#include "scene/scene_edit.h"
#include "scene/scene_json.h"

namespace gimbal {
namespace {

constexpr int kMinSize = 16;
constexpr int kMaxSize = 8192;
constexpr int kMaxDevice = 1023;

struct Options {
    std::string scenePath;
    std::string outPath;
    std::string modelPath;
    int width = 1280;
    int height = 720;
    std::optional<double> t;
    bool ui = false;
    SideTab uiTab = SideTab::Scene;
    int frames = 0;
    int bench = 0;
    std::string videoPath;
    AntiAliasing antiAliasing = AntiAliasing::Auto;
    Theme theme = Theme::Dark;
    std::optional<Palette> palette;  // over the scene's own
    Backend backend = Backend::Auto;
    std::optional<int> device;  // an EGL device's index (eglQueryDevicesEXT)
    bool info = false;
    bool help = false;
};

const char* kUsage =
    "usage: gimbal-render [SCENE.json] -o OUT.png [--size WxH] [--t T] [--ui] [--ui-tab TAB]\n"
    "                     [--model FILE] [--frames N] [--video OUT.mp4|OUT.gif] [--bench N]\n"
    "                     [--aa auto|none|edges|fxaa|msaa] [--theme dark|light] [--palette standard|safe]\n"
    "                     [--backend auto|egl|osmesa] [--device N]\n"
    "  -o OUT.png     output file; with --frames, a pattern with one %d (e.g. out_%03d.png)\n"
    "  --size WxH     image size, 16x16 to 8192x8192 (default 1280x720)\n"
    "  --t T          position on the scene's path, in [0, 1]\n"
    "  --ui           include the control panel under the two views, as gimbal-lab shows it\n"
    "  --ui-tab TAB   the panel with its right-hand tab open: scene (default), numbers,\n"
    "                 plot (History, Path or the lesson's plot) or tools (implies --ui)\n"
    "  --model FILE   a .glb or .gltf to show instead of the sword, or a built-in model:\n"
    "                 builtin:sword, builtin:aircraft\n"
    "  --frames N     render N frames over t = 0..1 of the scene's path\n"
    "  --video OUT    the path's frames as a clip, OUT.mp4 or OUT.gif (needs ffmpeg on PATH;\n"
    "                 60 frames at 30 per second unless --frames N)\n"
    "  --bench N      render N frames without writing files; print timings as JSON\n"
    "  --aa MODE      anti-aliasing (auto: edge strips on software GL, 4x MSAA on hardware)\n"
    "  --theme NAME   dark (default) or light, as gimbal-lab --theme\n"
    "  --palette P    the colours, over the scene's: standard, or safe (colour-blind safe)\n"
    "  --backend B    the GL context: egl, osmesa, or auto (default: EGL when it gives\n"
    "                 OpenGL 3.3 core, else OSMesa)\n"
    "  --device N     draw on EGL device N (--info lists them), such as a GPU\n"
    "  --info         print the backend, the OpenGL vendor, renderer and version and the\n"
    "                 EGL devices, then exit (--gl-info: the same)\n";

// A failure anywhere ends the run in main, the one place that prints it and
// exits: thrown, so that destructors close ffmpeg and remove temporaries on
// the way (io/files.h, headless/video.h).
struct Failure {
    int status;
    std::string message;
};

[[noreturn]] void fail(int status, const std::string& message) { throw Failure{status, message}; }

void warn(const std::string& message) {
    std::fprintf(stderr, "gimbal-render: warning: %s\n", oneLine(message).c_str());
}

[[noreturn]] void usageError(const std::string& message) { fail(2, message + " (see gimbal-render --help)"); }

int parseCount(const std::string& flag, const std::string& text, int maximum) {
    int value = 0;
    if (parseWholeNumber(text, 1, maximum, value) != NumberError::None)
        usageError(flag + ": expected a whole number from 1 to " + std::to_string(maximum) + ", got \"" + text + "\"");
    return value;
}

void parseSizeOption(const std::string& text, Options& options) {
    const NumberError error = parseSize(text, kMinSize, kMaxSize, options.width, options.height);
    if (error == NumberError::NotANumber) usageError("--size: expected WxH such as 1280x720, got \"" + text + "\"");
    if (error == NumberError::OutOfRange) usageError("--size: " + text + " is outside 16x16 to 8192x8192");
}

// The value `table` gives `name`, for a flag that takes one of its names.
template <class E, std::size_t N>
E parseName(const std::string& flag, const std::string& name, const NameTable<E, N>& table) {
    const auto parsed = table.parse(name);
    if (!parsed) usageError(flag + ": expected " + table.orList() + ", got \"" + name + "\"");
    return *parsed;
}

double parseT(const std::string& text) {
    double t = 0.0;
    if (parseDecimalNumber(text, t) != NumberError::None || t < 0.0 || t > 1.0)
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
            options.help = true;
            return options;
        } else if (arg == "-o" || arg == "--output") {
            options.outPath = value(i, arg);
        } else if (arg == "--size") {
            parseSizeOption(value(i, arg), options);
        } else if (arg == "--t") {
            options.t = parseT(value(i, arg));
        } else if (arg == "--info" || arg == "--gl-info") {
            options.info = true;
        } else if (arg == "--backend") {
            options.backend = parseName(arg, value(i, arg), kBackendNames);
        } else if (arg == "--device") {
            const std::string text = value(i, arg);
            int device = 0;
            if (parseWholeNumber(text, 0, kMaxDevice, device) != NumberError::None)
                usageError("--device: expected a whole number from 0 to " + std::to_string(kMaxDevice) + ", got \"" +
                           text + "\"");
            options.device = device;
        } else if (arg == "--ui") {
            options.ui = true;
        } else if (arg == "--ui-tab") {
            options.uiTab = parseName(arg, value(i, arg), kSideTabNames);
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
            options.antiAliasing = parseName(arg, value(i, arg), kAntiAliasingNames);
        } else if (arg == "--theme") {
            options.theme = parseName(arg, value(i, arg), kThemeNames);
        } else if (arg == "--palette") {
            options.palette = parseName(arg, value(i, arg), kPaletteNames);
        } else if (!arg.empty() && arg[0] == '-') {
            usageError("unknown option " + arg);
        } else if (options.scenePath.empty()) {
            options.scenePath = arg;
        } else {
            usageError("more than one scene given: " + options.scenePath + " and " + arg);
        }
    }
    if (options.device && options.backend == Backend::OsMesa)
        usageError("--device " + std::to_string(*options.device) + ": devices are EGL's; drop --backend osmesa");
    if (options.info) return options;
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
    for (const std::string& warning : loaded.value().warnings) warn(warning);
    return loaded.value().scene;
}

// The body to show: --model (a file anywhere, the user's own choice, or a
// built-in model's name), else the scene's model (a built-in one, or a file
// inside the scene's folder only), else the sword.
ModelSource bodySource(const Options& options, const Scene& scene) {
    auto source = modelToShow(options.modelPath, options.scenePath, scene);
    if (!source) fail(1, source.error());
    return source.take();
}

// `fit` is true for a file: the built-in models are placed by their known axes.
Model loadBody(const ModelSource& source, bool& fit) {
    fit = source.isFile();
    auto model = source.isFile() ? loadModel(source.path) : loadBuiltinModel(builtinModelFile(source.builtin));
    if (!model) fail(1, model.error());
    return model.value();
}

// The files the run reads, which no output may replace.
std::vector<FileIdentity> inputsOf(const Options& options, const std::string& modelPath) {
    std::vector<FileIdentity> inputs;
    for (const std::string& path : {options.scenePath, modelPath}) {
        if (auto identity = identityOf(path)) inputs.push_back(*identity);
    }
    return inputs;
}

// Fails unless `path` may be written (io/files.h), before anything is drawn.
void checkOutput(const std::string& path, const std::vector<FileIdentity>& inputs) {
    auto usable = checkOutputPath(path, inputs);
    if (!usable) fail(1, path + ": cannot write: " + usable.error());
}

// The name of frame `index`, in full: a name that does not fit the file
// system's limits is an error, never a shortened one.
std::string framePath(const std::string& pattern, int index) {
    const int length = std::snprintf(nullptr, 0, pattern.c_str(), index);
    if (length < 0) usageError("-o: the pattern " + pattern + " cannot be formatted");
    std::vector<char> buffer(static_cast<std::size_t>(length) + 1);
    std::snprintf(buffer.data(), buffer.size(), pattern.c_str(), index);
    std::string path(buffer.data(), static_cast<std::size_t>(length));
    const std::string name = std::filesystem::path(path).filename().string();
    if (name.size() > NAME_MAX)
        usageError("-o: the pattern gives frame " + std::to_string(index) + " a name of " +
                   std::to_string(name.size()) + " bytes; a file name may have at most " + std::to_string(NAME_MAX));
    if (path.size() >= PATH_MAX)
        usageError("-o: frame " + std::to_string(index) + " would have a path of " + std::to_string(path.size()) +
                   " bytes; at most " + std::to_string(PATH_MAX - 1) + " are possible");
    return path;
}

// Every frame's name, each distinct and each writable, before the first
// frame is drawn.
std::vector<std::string> framePaths(const std::string& pattern, int frames, const std::vector<FileIdentity>& inputs) {
    std::vector<std::string> paths;
    std::set<std::string> seen;
    for (int i = 0; i < frames; ++i) {
        paths.push_back(framePath(pattern, i));
        if (!seen.insert(paths.back()).second)
            usageError("-o: frames " + std::to_string(i) + " and an earlier one would both be " + paths.back());
        checkOutput(paths.back(), inputs);
    }
    return paths;
}

// The address space a render of this size needs, in bytes: our frame buffer,
// the read-back image and the encoded PNG (4 bytes a pixel each), Mesa's own
// colour and depth buffers (8), the font atlas, and 640 MiB for the libraries
// (LLVM) and llvmpipe's threads. Measured as VmPeak: 588 MiB at 64x64,
// 918 MiB at 4096x4096, 1910 MiB at 8192x8192 (docs/robustness.md).
std::uint64_t memoryNeeded(const Options& options) {
    const std::uint64_t pixels = static_cast<std::uint64_t>(options.width) * static_cast<std::uint64_t>(options.height);
    return 21 * pixels + (640u << 20);
}

std::string mebibytes(std::uint64_t bytes) { return std::to_string((bytes + (1u << 19)) >> 20) + " MiB"; }

std::string outOfMemory(const Options& options) {
    return "out of memory: a " + std::to_string(options.width) + "x" + std::to_string(options.height) +
           " render needs about " + mebibytes(memoryNeeded(options)) + "; choose a smaller --size or allow more memory";
}

// Refuses at once a size that cannot fit under the address-space limit
// (ulimit -v), rather than failing somewhere inside Mesa.
void checkMemoryLimit(const Options& options) {
    struct rlimit limit {};
    if (::getrlimit(RLIMIT_AS, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) return;
    const std::uint64_t needed = memoryNeeded(options);
    if (needed > limit.rlim_cur)
        fail(1, "--size " + std::to_string(options.width) + "x" + std::to_string(options.height) + ": needs about " +
                    mebibytes(needed) + " of memory, and the limit (ulimit -v) is " + mebibytes(limit.rlim_cur));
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

void runBench(const Options& options, const HeadlessContext& context, Renderer& renderer, UiContext& ui,
              const Scene& scene, const PictureOptions& picture, const PanelDrawer& panel) {
    using Clock = std::chrono::steady_clock;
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
        glBindFramebuffer(GL_FRAMEBUFFER, context.framebuffer());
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
        if (scene.path.enabled)
            animated.path.t = options.bench == 1 ? 0.0 : static_cast<double>(i) / (options.bench - 1);
        const auto start = Clock::now();
        auto drawn = drawPicture(renderer, ui, animated, picture, panel, context.framebuffer());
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
    nlohmann::ordered_json report;
    report["frames"] = options.bench;
    report["width"] = options.width;
    report["height"] = options.height;
    report["ui"] = options.ui;
    report["ms_median"] = rounded(median);
    report["ms_p95"] = rounded(percentile(frameMs, 0.95));
    report["fps"] = rounded(1000.0 / median, 1);
    report["baseline_clear_readback_ms_median"] = rounded(baseline);
    report["ratio_to_baseline"] = rounded(median / baseline, 2);
    report["rss_kib_after_first_frame"] = rssStartKib;
    report["rss_kib_after_last_frame"] = rssEndKib;
    report["antialiasing"] = antiAliasingName(renderer.antiAliasing());
    report["backend"] = kBackendNames.nameOf(context.backend());
    report["gl_renderer"] = cutText(renderer.info().renderer, 200);
    writeStandardOutput(benchLine(report));
}

// The path from t = 0 to 1 as a clip (--video).
constexpr int kVideoFrames = 60;
constexpr int kVideoFps = 30;

void writeVideo(const Options& options, const std::string& ffmpeg, Renderer& renderer, UiContext& ui,
                const HeadlessContext& context, Scene scene, const PictureOptions& picture, const PanelDrawer& panel,
                const std::vector<FileIdentity>& inputs) {
    const int frames = options.frames > 0 ? options.frames : kVideoFrames;
    auto opened = VideoWriter::open(ffmpeg, options.videoPath, videoFormatOf(options.videoPath).value(), options.width,
                                    options.height, kVideoFps, inputs);
    if (!opened) fail(1, opened.error());
    // A failure unwinds through the writer, which stops ffmpeg and removes
    // its half-written temporary.
    std::unique_ptr<VideoWriter> video = opened.take();
    for (int i = 0; i < frames; ++i) {
        scene.path.t = frames == 1 ? 0.0 : static_cast<double>(i) / (frames - 1);
        auto drawn = drawPicture(renderer, ui, scene, picture, panel, context.framebuffer());
        if (!drawn) fail(1, drawn.error());
        auto added = video->add(context.readBack());
        if (!added) fail(1, added.error());
    }
    auto finished = video->finish();
    if (!finished) fail(1, finished.error());
}

// The context of the request, current, or the run's end with its one line.
std::unique_ptr<HeadlessContext> openContext(const Options& options, int width, int height) {
    ContextRequest request;
    request.backend = options.backend;
    request.device = options.device;
    request.width = width;
    request.height = height;
    auto context = createHeadlessContext(request);
    if (!context) fail(1, context.error());
    return context.take();
}

// --info: what a render with the same --backend and --device would draw on.
void printInfo(const Options& options) {
    const std::unique_ptr<HeadlessContext> context = openContext(options, kMinSize, kMinSize);
    auto info = loadGl(context->loader());
    if (!info) fail(1, info.error());
    std::string text = std::string("backend: ") + kBackendNames.nameOf(context->backend()) +
                       "\nGL_VENDOR: " + info.value().vendor + "\nGL_RENDERER: " + info.value().renderer +
                       "\nGL_VERSION: " + info.value().version + "\n";
    const std::string devices = eglDeviceList();
    text += devices.empty() ? "EGL devices: none\n" : "EGL devices:\n" + devices;
    writeStandardOutput(text);
}

// The command line's work; a status to return from main.
int render(const Options& options) {
    if (options.help) {
        writeStandardOutput(kUsage);
        return 0;
    }
    if (options.info) {
        printInfo(options);
        return 0;
    }
    Scene scene = loadScene(options);
    if (options.t || options.frames > 0 || !options.videoPath.empty()) {
        if (!scene.path.enabled)
            usageError(std::string(options.t                    ? "--t"
                                   : !options.videoPath.empty() ? "--video"
                                                                : "--frames") +
                       ": the scene has no path (path.enabled is false)");
    }
    const ModelSource body = bodySource(options, scene);
    scene.model = sceneModelName(body);  // what the frame's words call the body
    // Every output is checked before anything is drawn: a run that cannot
    // write its last frame writes none.
    const std::vector<FileIdentity> inputs = inputsOf(options, body.path);
    std::vector<std::string> outputs;
    if (!options.videoPath.empty()) {
        checkOutput(options.videoPath, inputs);
    } else if (options.frames > 0) {
        outputs = framePaths(options.outPath, options.frames, inputs);
    } else if (options.bench == 0) {
        checkOutput(options.outPath, inputs);
        outputs.push_back(options.outPath);
    }
    // Before anything is rendered: without ffmpeg there is no clip.
    const std::string ffmpeg = options.videoPath.empty() ? "" : findFfmpeg();
    if (!options.videoPath.empty() && ffmpeg.empty())
        fail(1,
             "--video needs ffmpeg, which is not on PATH; install it, or write a PNG sequence with --frames N -o "
             "'frame_%03d.png'");
    if (options.t) scene.path.t = *options.t;
    if (options.palette) scene.view.palette = *options.palette;
    refreshDerived(scene);  // once: the frames differ in t only
    bool fit = false;
    const Model model = loadBody(body, fit);
    checkMemoryLimit(options);

    const std::unique_ptr<HeadlessContext> context = openContext(options, options.width, options.height);
    RendererOptions rendererOptions;
    rendererOptions.antiAliasing = options.antiAliasing;
    auto created = Renderer::create(context->loader(), rendererOptions);
    if (!created) fail(1, created.error());
    std::unique_ptr<Renderer> renderer = created.take();
    renderer->setBody(model, fit);
    // Text scales with the image, as in the window (picture/picture.h).
    UiContext ui(uiScaleFor(options.width, options.height), options.theme);
    uploadFonts(*renderer, ui);
    PictureOptions picture;
    picture.width = options.width;
    picture.height = options.height;
    picture.showPanel = options.ui;
    // --ui: the lecturer's control panel, as the window first shows it.
    const PanelDrawer panel = options.ui ? stillControlPanel(ui, options.uiTab) : PanelDrawer{};

    if (options.bench > 0) {
        runBench(options, *context, *renderer, ui, scene, picture, panel);
        return 0;
    }
    if (!options.videoPath.empty()) {
        writeVideo(options, ffmpeg, *renderer, ui, *context, scene, picture, panel, inputs);
        return 0;
    }
    const int frames = std::max(options.frames, 1);
    for (int i = 0; i < frames; ++i) {
        if (options.frames > 0) scene.path.t = frames == 1 ? 0.0 : static_cast<double>(i) / (frames - 1);
        auto drawn = drawPicture(*renderer, ui, scene, picture, panel, context->framebuffer());
        if (!drawn) fail(1, drawn.error());
        // Out of memory in GL ends like any other (io/signals.h): without
        // unwinding, since tearing down a context that failed to allocate
        // crashes inside Mesa.
        if (glGetError() == GL_OUT_OF_MEMORY) {
            if (const std::new_handler handler = std::get_new_handler()) handler();
            fail(1, outOfMemory(options));
        }
        auto written = writePngAtomic(context->readBack(), outputs[static_cast<std::size_t>(i)], inputs);
        if (!written) fail(1, written.error());
    }
    return 0;
}

int run(int argc, char** argv) {
    // First: no file may take the number of a closed standard stream, and a
    // signal from now on removes what is half written.
    guardStandardStreams();
    installCleanupOnSignals();
    try {
        const Options options = parseArguments(argc, argv);
        exitWhenMemoryRunsOut(("gimbal-render: " + outOfMemory(options)).c_str());
        const int status = render(options);
        if (const std::string problem = finishStandardOutput(); !problem.empty()) fail(1, problem);
        return status;
    } catch (const Failure& failure) {
        // Every message: one line of bounded length (io/messages.h).
        std::fprintf(stderr, "gimbal-render: %s\n", oneLine(failure.message).c_str());
        return failure.status;
    }
}

}  // namespace
}  // namespace gimbal

int main(int argc, char** argv) { return gimbal::run(argc, argv); }
