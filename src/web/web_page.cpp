#include "web/web_page.h"

#include <emscripten.h>
#include <emscripten/html5.h>

#include <backends/imgui_impl_glfw.h>
#include <imgui.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cfloat>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <type_traits>

#include <sys/stat.h>

#include "app/tour.h"
#include "io/messages.h"

namespace gimbal {

namespace {

namespace fs = std::filesystem;

// A stall (a hidden tab, a slow file) must not make playback leap.
constexpr double kMaxFrameSeconds = 0.25;

// The page's side of each effect (page.js: window.gimbalPage).
// clang-format off
EM_JS(void, pageDownloadCanvas, (const char* name), {
    window.gimbalPage.downloadCanvas(UTF8ToString(name));
});
EM_JS(void, pageDownloadFile, (const char* path, const char* name), {
    window.gimbalPage.downloadFile(UTF8ToString(path), UTF8ToString(name));
});
EM_JS(void, pagePickFiles, (), { window.gimbalPage.pickFiles(); });
EM_JS(void, pageFullscreen, (int mode), { window.gimbalPage.fullscreen(mode); });
EM_JS(void, pageFatal, (const char* text), { window.gimbalPage.fatal(UTF8ToString(text)); });
EM_JS(void, pageSetTitle, (const char* title), { document.title = UTF8ToString(title); });
// The renderer behind WebGL's "WebKit WebGL", for the choice of anti-aliasing.
EM_JS(int, pageSoftwareGl, (), {
    var gl = GLctx;
    var info = gl ? gl.getExtension("WEBGL_debug_renderer_info") : null;
    var name = info ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : "";
    Module.gimbalRenderer = name;
    return /SwiftShader|llvmpipe|softpipe|Software/i.test(name) ? 1 : 0;
});
// clang-format on

void printLine(const std::string& line) { std::printf("gimbal-lab: %s\n", oneLine(line).c_str()); }

// gimbal-lab-20250101-123456.png, as the window names its screenshots.
std::string screenshotName() {
    const std::time_t now = std::time(nullptr);
    std::tm local{};
    localtime_r(&now, &local);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
    return std::string("gimbal-lab-") + stamp + ".png";
}

// The download's name for what the File field holds: its last component,
// with .json added when it has another ending.
std::string downloadName(const std::string& field) {
    std::string name = fs::path(field).filename().string();
    if (name.empty()) name = "scene.json";
    if (fs::path(name).extension() != ".json") name += ".json";
    return name;
}

// What the window has and a page cannot do with a command line.
std::string notForThePage(const AppOptions& options) {
    if (options.automated() || !options.screenshotPath.empty()) return "frames, screenshots and benchmarks";
    if (!options.scriptPath.empty() || !options.dumpPath.empty()) return "scripts and dumps";
    if (!options.modelPath.empty()) return "a model given by name (open one with Open… or drop it)";
    if (options.fullscreen) return "fullscreen at the start (the browser allows it only on a click or a key)";
    if (options.windowWidth > 0) return "a window size (?size=WxH fixes the canvas)";
    return "";
}

nlohmann::json rectJson(const glm::vec4& r) { return {r.x, r.y, r.z, r.w}; }

}  // namespace

bool WebPage::start(const std::vector<std::string>& args) {
    // Emscripten's file system starts with a umask of 0777, which makes
    // every new file (the atomic writer gives a new file 0666 & ~umask)
    // unreadable, even to the page: the download of a saved scene failed
    // with EACCES. 022, as a desktop has it.
    ::umask(022);
    std::error_code ec;
    fs::create_directories(kUploadFolder, ec);
    fs::create_directories(kDownloadFolder, ec);
    fs::current_path(kUploadFolder, ec);
    args_ = args;
    if (!openCanvas()) return false;
    if (!startLab(args)) return false;
    lastFrameMs_ = emscripten_get_now();
    return true;
}

void WebPage::restart() {
    pending_.clear();
    input_.clear();
    pointer_ = ShownPointer{};
    captureName_.clear();
    if (!startLab(args_)) return;
    rebuildUi(ui_->uiScale());
}

bool WebPage::startLab(const std::vector<std::string>& args) {
    std::string problem;
    AppOptions options;
    // A link holds a scene and the tour step it was taken at; the window's
    // command line starts the tour or opens a scene, so the step is read
    // on its own here (with the same checks) and resumed after the start.
    std::vector<std::string> rest = args;
    int resumeStep = 0;
    if (!rest.empty() && rest.front() == kLinkSceneFile) {
        const auto tour = std::find(rest.begin(), rest.end(), "--tour");
        if (tour != rest.end() && tour + 1 != rest.end()) {
            if (auto step = parseCommandLine({"--tour", *(tour + 1)}))
                resumeStep = step.value().tourStep;
            else
                problem = "the page's address: " + step.error();
            rest.erase(tour, tour + 2);
        }
    }
    if (auto parsed = parseCommandLine(rest)) {
        options = parsed.take();
        if (const std::string no = notForThePage(options); !no.empty()) {
            problem = "the page's address asks for " + no + ", which only the window does";
            options = AppOptions{};
        }
    } else {
        problem = "the page's address: " + parsed.error();
    }
    const auto startFresh = [&](const std::string& scenePath) {
        lab_ = Lab();
        lab_.panel().browserFiles = true;
        lab_.setUserScale(options.uiScale);
        return lab_.start(scenePath, "");
    };
    auto started = startFresh(options.scenePath);
    if (!started) {
        // A broken link: the default start, with the link's error shown.
        problem = started.error();
        started = startFresh("");
        options.tourStep = 0;
        options.scenePath.clear();
    }
    if (!started) {
        return fail(started.error());
    }
    if (options.palette) lab_.scene().view.palette = *options.palette;
    if (options.tourStep > 0) execute(cmd::TourStep{options.tourStep - 1});
    if (resumeStep > 0 && !options.scenePath.empty() && !lab_.resumeTourAt(resumeStep - 1))
        problem = "the link names tour step " + std::to_string(resumeStep) + ", which the tour does not have";
    if (!problem.empty()) lab_.error(problem);
    carryOutEffects();
    return true;
}

bool WebPage::openCanvas() {
    if (glfwInit() != GLFW_TRUE) {
        return fail("the page cannot start GLFW");
    }
    const glm::ivec2 size = glm::max(canvasSize(), glm::ivec2(1));
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_ES_API);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    window_ = glfwCreateWindow(size.x, size.y, kLabTitle, nullptr, nullptr);
    if (window_ == nullptr) {
        return fail("this browser gives the page no WebGL2 context, which the lab needs");
    }
    glfwMakeContextCurrent(window_);
    // The canvas's own renderer decides: on software GL (SwiftShader,
    // llvmpipe) multisampling costs several times the edge strips
    // (docs/performance.md), as for gimbal-render's --aa auto.
    RendererOptions rendererOptions;
    rendererOptions.antiAliasing = pageSoftwareGl() != 0 ? AntiAliasing::Edges : AntiAliasing::Msaa4;
    // A GL error is still reported, within 2 s at 60 frames per second.
    rendererOptions.errorCheckFrames = 120;
    // While something moves, SwiftShader draws a fifth more frames without
    // the edge strips (30 against 36 a second at 1280x720, docs/web.md).
    rendererOptions.edgesOnlyWhenStill = true;
    auto renderer = Renderer::create(nullptr, rendererOptions);
    if (!renderer) {
        return fail(renderer.error());
    }
    renderer_ = renderer.take();
    glfwSetWindowUserPointer(window_, this);
    glfwSetKeyCallback(window_, onKey);
    glfwSetCharCallback(window_, onChar);
    glfwSetMouseButtonCallback(window_, onMouseButton);
    glfwSetCursorPosCallback(window_, onCursorPos);
    glfwSetScrollCallback(window_, onScroll);
    glfwSetCursorEnterCallback(window_, onCursorEnter);
    lastCanvas_ = canvasSize();
    rebuildUi(uiScaleFor(lastCanvas_.x, lastCanvas_.y, emscripten_get_device_pixel_ratio(), lab_.userScale()));
    return true;
}

void WebPage::rebuildUi(float scale) {
    // As in the window: UiContext owns the ImGui context, and the backend
    // keeps its data there, so both are made again for a new scale.
    if (imguiBackend_) ImGui_ImplGlfw_Shutdown();
    imguiBackend_ = false;
    ui_.reset();
    ui_ = std::make_unique<UiContext>(scale);
    ImGuiIO& io = ImGui::GetIO();
    io.ConfigInputTextCursorBlink = false;
    io.ConfigFlags |= ImGuiConfigFlags_NoMouseCursorChange;  // the page keeps its own pointer
    imguiBackend_ = ImGui_ImplGlfw_InitForOpenGL(window_, false);
    if (!imguiBackend_) printLine("the ImGui GLFW backend did not start; the panel takes no input");
    uploadFonts(*renderer_, *ui_);
    wakeUp();
}

glm::ivec2 WebPage::canvasSize() const {
    int w = 0, h = 0;
    emscripten_get_canvas_element_size("#canvas", &w, &h);
    return {w, h};
}

// ------------------------------------------------------------- commands

void WebPage::execute(const Command& command) {
    wakeUp();
    // Files in a browser: Open without a name asks for files, Save downloads.
    if (const auto* open = std::get_if<cmd::Open>(&command); open != nullptr && open->path.empty()) {
        pagePickFiles();
        return;
    }
    if (const auto* save = std::get_if<cmd::Save>(&command)) {
        saveDownload(save->path.empty() ? lab_.panel().filePath : save->path);
        return;
    }
    lab_.execute(command);
    carryOutEffects();
}

void WebPage::openUploads(const std::vector<std::string>& names) {
    if (names.empty()) return;
    execute(cmd::Drop{names});
}

void WebPage::saveDownload(const std::string& fieldName) {
    const std::string name = downloadName(fieldName);
    const std::string path = std::string(kDownloadFolder) + "/" + name;
    std::error_code ec;
    fs::remove(path, ec);
    lab_.execute(cmd::Save{path});
    carryOutEffects();
    if (!fs::exists(path, ec)) return;  // the lab showed why
    pageDownloadFile(path.c_str(), name.c_str());
    fs::remove(path, ec);
    lab_.note("Downloaded " + name);
}

void WebPage::carryOutEffects() {
    for (Effect& effect : lab_.takeEffects()) {
        std::visit(
            [&](auto& e) {
                using E = std::decay_t<decltype(e)>;
                if constexpr (std::is_same_v<E, effect::ShowModel>) {
                    if (renderer_) renderer_->setBody(e.model, e.fit);
                } else if constexpr (std::is_same_v<E, effect::SaveScreenshot>) {
                    captureName_ = e.path.empty() ? screenshotName() : fs::path(e.path).filename().string();
                } else if constexpr (std::is_same_v<E, effect::ToggleFullscreen>) {
                    pageFullscreen(0);
                } else if constexpr (std::is_same_v<E, effect::LeaveFullscreen>) {
                    pageFullscreen(-1);
                } else if constexpr (std::is_same_v<E, effect::SetTitle>) {
                    pageSetTitle(e.title.c_str());
                } else if constexpr (std::is_same_v<E, effect::Quit>) {
                    lab_.note("A page cannot close itself: close the tab");
                } else {
                    static_assert(std::is_same_v<E, effect::PrintLine>);
                    printLine(e.line);
                }
            },
            effect);
    }
}

// ---------------------------------------------------------------- input

void WebPage::onKey(GLFWwindow* window, int key, int scancode, int action, int mods) {
    WebPage& page = self(window);
    const bool modifier = key >= GLFW_KEY_LEFT_SHIFT && key <= GLFW_KEY_RIGHT_SUPER;
    page.input_.push(InputEvent::key(key, scancode, inputActionOf(action), mods, modifier));
    page.wakeUp();
}

void WebPage::onChar(GLFWwindow* window, unsigned int codepoint) {
    WebPage& page = self(window);
    page.input_.push(InputEvent::character(codepoint));
    page.wakeUp();
}

void WebPage::onMouseButton(GLFWwindow* window, int button, int action, int mods) {
    WebPage& page = self(window);
    page.input_.push(
        InputEvent::mouseButton(button, inputActionOf(action), mods, page.lastCursor_.x, page.lastCursor_.y));
    page.wakeUp();
}

void WebPage::onScroll(GLFWwindow* window, double dx, double dy) {
    WebPage& page = self(window);
    page.input_.push(InputEvent::scroll(dx, dy));
    page.wakeUp();
}

void WebPage::onCursorEnter(GLFWwindow* window, int entered) {
    // A pointer that left the canvas hovers over nothing, as in the window
    // (whose backend clears it): the widget it last touched is not lit.
    WebPage& page = self(window);
    page.cursorInside_ = entered == GLFW_TRUE;
    page.wakeUp();
}

void WebPage::onCursorPos(GLFWwindow* window, double x, double y) {
    // Emscripten's GLFW reports the pointer in canvas pixels, which are the
    // picture's.
    WebPage& page = self(window);
    page.lastCursor_ = {x, y};
    page.cursorInside_ = true;
    if (page.pointer_.dragging) {
        page.pending_.push_back(cmd::Orbit{x - page.dragFrom_.x, y - page.dragFrom_.y});
        page.dragFrom_ = {x, y};
    }
    page.wakeUp();
}

void WebPage::deliverInput() {
    if (input_.empty()) return;
    deliverFrameInput(window_, input_.takeFrame(), lab_.touring(), true, pointer_, pending_);
    wakeUp();
}

void WebPage::placePress() {
    if (pressStartsDrag(pointer_)) dragFrom_ = lastCursor_;
}

// ---------------------------------------------------------------- frames

bool WebPage::busy() const {
    return framesToDraw_ > 0 || !input_.empty() || !pending_.empty() || isPlaying(lab_.scene()) ||
           !captureName_.empty() || !started_;
}

bool WebPage::fail(const std::string& problem) {
    printLine(problem);
    pageFatal(oneLine(problem).c_str());
    failed_ = true;
    return false;
}

void WebPage::frame() {
    if (failed_) return;
    const double nowMs = emscripten_get_now();
    const double passed = std::max(0.0, (nowMs - lastFrameMs_) / 1000.0);
    const double seconds = std::min(passed, kMaxFrameSeconds);
    lastFrameMs_ = nowMs;

    const glm::ivec2 canvas = canvasSize();
    if (canvas != lastCanvas_) {
        lastCanvas_ = canvas;  // page.js sized it (CSS pixels × devicePixelRatio)
        wakeUp();
    }
    // As in the window: input waits for the first frame, before which ImGui
    // has laid out no widget.
    if (started_) deliverInput();
    std::vector<Command> pending;
    pending.swap(pending_);
    for (const Command& command : pending) execute(command);
    const bool timerEnded = lab_.advance(seconds, passed);
    lab_.recordHistory();
    const float scale = uiScaleFor(canvas.x, canvas.y, emscripten_get_device_pixel_ratio(), lab_.userScale());
    if (scale != ui_->uiScale()) rebuildUi(scale);
    if (framesToDraw_ == 0 && !timerEnded && !isPlaying(lab_.scene()) && captureName_.empty() && started_) return;

    // The note of the last screenshot stays out of the next one.
    std::string hiddenNote;
    PanelState& panel = lab_.panel();
    const std::string capture = captureName_;
    captureName_.clear();
    if (!capture.empty() && panel.messageKind == MessageKind::Note) hiddenNote.swap(panel.message);
    const double drawStart = emscripten_get_now();
    const bool drawn = drawFrame(seconds);
    lastDrawMs_ = emscripten_get_now() - drawStart;
    if (!hiddenNote.empty() && panel.message.empty()) panel.message.swap(hiddenNote);
    if (!drawn) return;
    placePress();
    // The drawing buffer still holds this frame until the page is composited.
    if (!capture.empty()) {
        pageDownloadCanvas(capture.c_str());
        lab_.note("Screenshot downloaded: " + capture);
        carryOutEffects();
    }
    started_ = true;
    ++framesDrawn_;
    if (framesToDraw_ > 0) --framesToDraw_;
}

bool WebPage::drawFrame(double seconds) {
    const glm::ivec2 size = lastCanvas_;  // frame() read it just now
    if (size.x <= 0 || size.y <= 0) return true;  // a hidden canvas: nothing to draw
    ImGui_ImplGlfw_NewFrame();
    ImGuiIO& io = ImGui::GetIO();
    // ImGui sees the pointer and the buttons as the queued events shown so
    // far left them (app/input_queue.h).
    for (std::size_t i = 0; i < pointer_.buttons.size(); ++i) io.MouseDown[i] = pointer_.buttons[i];
    const glm::dvec2 at = pointer_.replayingClick ? pointer_.clickAt : lastCursor_;
    const bool held = pointer_.buttons[0] || pointer_.buttons[1] || pointer_.dragging;  // a drag may leave the canvas
    const bool seen = pointer_.replayingClick || cursorInside_ || held;
    io.MousePos = seen ? ImVec2(static_cast<float>(at.x), static_cast<float>(at.y)) : ImVec2(-FLT_MAX, -FLT_MAX);
    if (input_.empty()) pointer_.replayingClick = false;

    const PictureOptions picture = labPicture(lab_, size.x, size.y, seconds);
    const CommandSink act = [&](const Command& command) { execute(command); };
    LabPanelReport report;
    const PanelDrawer panel = labPanel(lab_, *ui_, act, report);
    renderer_->setInteractive(framesToDraw_ > 1 || isPlaying(lab_.scene()));
    auto result = drawPicture(*renderer_, *ui_, lab_.scene(), picture, panel);
    if (!result) return fail(result.error());
    lastDrawn_ = report.drawn;
    return true;
}

// ---------------------------------------------------------------- state

std::string WebPage::stateJson() const {
    const PanelState& panel = lab_.panel();
    nlohmann::json state;
    state["tourStep"] = lab_.tourIndex() + 1;
    state["tourSteps"] = tourSteps().size();
    state["message"] = panel.message;
    state["messageKind"] = panel.message.empty() ? "none" : panel.messageKind == MessageKind::Error ? "error" : "note";
    state["scene"] = nlohmann::json::parse(sceneToJson(lab_.scene()), nullptr, false);
    state["sliders"] = nlohmann::json::array();
    for (const glm::vec4& rect : lastDrawn_.angleSliderRects) state["sliders"].push_back(rectJson(rect));
    state["fileField"] = rectJson(lastDrawn_.fileFieldRect);
    state["canvas"] = {lastCanvas_.x, lastCanvas_.y};
    state["userScale"] = lab_.userScale();  // ?ui-scale, A− and A+, Ctrl+− and Ctrl+=
    state["uiScale"] = ui_ ? ui_->uiScale() : 0.0f;
    state["title"] = lab_.scene().title;
    state["model"] = lab_.scene().model;
    // The page's own time for the last picture (the panel, the frame's
    // description, the GL calls), without the browser's compositing.
    state["drawMs"] = lastDrawMs_;
    state["antiAliasing"] = renderer_ ? antiAliasingName(renderer_->antiAliasing()) : "";
    return state.dump();
}

std::string WebPage::linkSceneJson() const {
    // A model from a file is not in the link (the student has no copy of
    // it): the link shows the sword, or the built-in model shown.
    Scene scene = lab_.scene();
    scene.model = lab_.modelShown().isFile() ? "" : sceneModelName(lab_.modelShown());
    nlohmann::json link;
    link["tour"] = lab_.tourIndex() + 1;
    link["scene"] = sceneToJson(scene);
    link["withoutModel"] = lab_.modelShown().isFile();
    return link.dump();
}

}  // namespace gimbal
