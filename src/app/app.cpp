#include "app/app.h"

#include "app/lecture_window.h"

#include <backends/imgui_impl_glfw.h>
#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <type_traits>

#include "app/tour.h"
#include "io/messages.h"
#include "render/image.h"

namespace gimbal {

namespace {

namespace fs = std::filesystem;

constexpr const char* kNoDisplay =
    "gimbal-lab: no display (DISPLAY is not set or cannot be opened); use gimbal-render for headless images";
// A stall (a dragged window, a slow disk) must not make playback leap.
constexpr double kMaxFrameSeconds = 0.25;

// gimbal-lab-20250101-123456.png in the current folder, never over an
// existing file.
std::string screenshotName() {
    const std::time_t now = std::time(nullptr);
    std::tm local{};
    localtime_r(&now, &local);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
    std::string name = std::string("gimbal-lab-") + stamp + ".png";
    std::error_code ec;
    for (int n = 2; fs::exists(name, ec) && n < 1000; ++n)
        name = std::string("gimbal-lab-") + stamp + "-" + std::to_string(n) + ".png";
    return name;
}

}  // namespace

double millisecondsSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

void printLine(const std::string& message) { std::fprintf(stderr, "gimbal-lab: %s\n", oneLine(message).c_str()); }

LectureWindow::~LectureWindow() {
    // Reverse order of creation; the GL objects need the context still current.
    if (imguiBackend_) ImGui_ImplGlfw_Shutdown();
    ui_.reset();
    renderer_.reset();
    window_.reset();
    glfw_.reset();
}

bool LectureWindow::loadScript() {
    if (options_.scriptPath.empty()) return true;
    auto parsed = readScriptFile(options_.scriptPath);
    if (!parsed) {
        printLine(parsed.error());
        exitStatus_ = 2;
        return false;
    }
    script_ = parsed.take();
    return true;
}

bool LectureWindow::openWindow() {
    auto window = Window::create(options_.windowWidth, options_.windowHeight, kLabTitle);
    if (!window) {
        printLine(window.error());
        exitStatus_ = 1;
        return false;
    }
    window_ = window.take();
    // A lecturer's window follows the display's refresh; automated runs and
    // the benchmark draw as fast as they can.
    glfwSwapInterval(options_.automated() ? 0 : 1);

    auto renderer = Renderer::create(reinterpret_cast<GLADloadfunc>(glfwGetProcAddress));
    if (!renderer) {
        printLine(renderer.error());
        exitStatus_ = 1;
        return false;
    }
    renderer_ = renderer.take();
    rebuildUi(wantedUiScale());
    installCallbacks();
    if (options_.fullscreen) window_->setFullscreen(true);
    return true;
}

void LectureWindow::rebuildUi(float scale) {
    // UiContext owns the ImGui context and the backend keeps its data in
    // that context, so both are made again (fonts are rasterised per scale).
    if (imguiBackend_) ImGui_ImplGlfw_Shutdown();
    imguiBackend_ = false;
    ui_.reset();
    ui_ = std::make_unique<UiContext>(scale, options_.theme);
    ImGui::GetIO().ConfigInputTextCursorBlink = false;  // a blinking caret would keep an idle window drawing
    // Our own callbacks forward to the backend (install_callbacks = false),
    // so the order of the two is ours.
    imguiBackend_ = ImGui_ImplGlfw_InitForOpenGL(window_->handle(), false);
    if (!imguiBackend_) printLine("the ImGui GLFW backend did not start; the panel takes no input");
    uploadFonts(*renderer_, *ui_);
    wakeUp();
}

float LectureWindow::wantedUiScale() const {
    // The window size sets the layout (a projector shows the same picture at
    // any resolution), as in gimbal-render; the content scale keeps text
    // legible in a small window on a high-DPI screen.
    const glm::ivec2 fb = window_->framebufferSize();
    return uiScaleFor(fb.x, fb.y, window_->contentScale(), lab_.userScale());
}

int LectureWindow::run() {
    if (!loadScript()) return exitStatus_;
    // The display first: without one nothing else matters, and the message
    // should say so rather than complain about a file.
    auto glfw = GlfwLibrary::init();
    if (!glfw) {
        std::fprintf(stderr, "%s\n", kNoDisplay);
        return 1;
    }
    glfw_ = glfw.take();
    lab_.setUserScale(options_.uiScale);
    // The start files are read before the window opens: a broken one ends
    // the program before anything is shown.
    auto started = lab_.start(options_.scenePath, options_.modelPath);
    if (!started) {
        printLine(started.error());
        return 1;
    }
    // Set, not executed as V would be: the start shows no note for it.
    if (options_.palette) lab_.scene().view.palette = *options_.palette;
    if (!openWindow()) return exitStatus_;
    if (options_.tourStep > 0) {
        execute(cmd::TourStep{options_.tourStep - 1});
        if (!lab_.touring()) return 1;  // a broken build: the error is on stderr
    }
    carryOutEffects();
    return options_.benchFrames > 0 ? bench() : loop();
}

// ------------------------------------------------------------- commands

void LectureWindow::execute(const Command& command) {
    wakeUp();
    if (const auto* wait = std::get_if<cmd::Wait>(&command)) waitFrames_ = std::max(0, wait->frames - 1);
    lab_.execute(command);
    carryOutEffects();
}

void LectureWindow::carryOutEffects() {
    for (Effect& effect : lab_.takeEffects()) {
        std::visit(
            [&](auto& e) {
                using E = std::decay_t<decltype(e)>;
                if constexpr (std::is_same_v<E, effect::ShowModel>) {
                    if (renderer_) renderer_->setBody(e.model, e.fit);
                } else if constexpr (std::is_same_v<E, effect::SaveScreenshot>) {
                    screenshotRequested_ = true;
                    screenshotRequest_ = e.path;
                } else if constexpr (std::is_same_v<E, effect::ToggleFullscreen>) {
                    if (window_) window_->setFullscreen(!window_->fullscreen());
                } else if constexpr (std::is_same_v<E, effect::LeaveFullscreen>) {
                    if (window_ && window_->fullscreen()) window_->setFullscreen(false);
                } else if constexpr (std::is_same_v<E, effect::SetTitle>) {
                    if (window_) glfwSetWindowTitle(window_->handle(), e.title.c_str());
                } else if constexpr (std::is_same_v<E, effect::Quit>) {
                    quit_ = true;
                } else {
                    static_assert(std::is_same_v<E, effect::PrintLine>);
                    printLine(e.line);
                }
            },
            effect);
    }
}

// ---------------------------------------------------------------- the loop

void LectureWindow::waitForWork() {
    const bool busy = options_.automated() || framesToDraw_ > 0 || !input_.empty() || isPlaying(lab_.scene()) ||
                      !scriptFinished() || screenshotRequested_;
    if (busy) {
        glfwPollEvents();
        return;
    }
    // Idle: sleep until an event, or until a timer (a note, the jump
    // highlight) runs out and the picture must change.
    const PanelState& panel = lab_.panel();
    double timeout = 0.0;
    if (panel.jumpHighlightSeconds > 0.0) timeout = panel.jumpHighlightSeconds;
    if (!panel.message.empty() && panel.messageKind == MessageKind::Note)
        timeout = timeout > 0.0 ? std::min(timeout, panel.messageSeconds) : panel.messageSeconds;
    if (timeout > 0.0)
        glfwWaitEventsTimeout(std::max(timeout, 0.001));
    else
        glfwWaitEvents();
    // No frame is forced here: the callbacks ask for the frames their events
    // need, and the loop draws one when a timer runs out.
}

void LectureWindow::stepScript() {
    if (waitFrames_ > 0) {
        --waitFrames_;
        return;
    }
    if (nextScript_ >= script_.size()) return;
    execute(script_[nextScript_++].command);
    // The step is recorded after its frame is drawn (see loop()).
}

int LectureWindow::loop() {
    Clock::time_point last = Clock::now();
    int framesAfterScript = 0;
    bool startRecorded = false;
    while (!quit_) {
        if (glfwWindowShouldClose(window_->handle())) break;
        waitForWork();
        const Clock::time_point now = Clock::now();
        // The time since the last frame, which an idle wait makes long: all
        // of it runs the timers down (a note fades 4 s after it appeared,
        // however long the window slept), a capped share moves the path.
        const double passed =
            options_.automated() ? kAutomatedFrameSeconds : std::chrono::duration<double>(now - last).count();
        const double seconds = std::min(passed, kMaxFrameSeconds);
        last = now;

        const std::size_t scriptBefore = nextScript_;
        // The first frame shows the start state; the script, and the input
        // of a person who was quicker than the window's first frame, begin
        // after it: before it ImGui has laid out no widget, and a click on
        // the File field would focus nothing (the keys after it would then be
        // shortcuts).
        if (startRecorded) {
            stepScript();
            deliverInput();
        }
        std::vector<Command> pending;
        pending.swap(pending_);
        for (const Command& command : pending) execute(command);
        if (quit_) break;
        const bool timerEnded = lab_.advance(seconds, passed);
        lab_.recordHistory();
        const float scale = wantedUiScale();
        if (scale != ui_->uiScale()) rebuildUi(scale);
        // Nothing to show (a pointer moving over the views, an event that
        // changes nothing): no frame, back to sleep.
        if (!options_.automated() && framesToDraw_ == 0 && !timerEnded && !isPlaying(lab_.scene()) &&
            !screenshotRequested_ && nextScript_ == scriptBefore && startRecorded)
            continue;

        const bool lastFrame = options_.frames > 0 && scriptFinished() && nextScript_ == scriptBefore &&
                               framesAfterScript + 1 >= options_.frames;
        std::string capture;
        if (screenshotRequested_) capture = screenshotRequest_.empty() ? screenshotName() : screenshotRequest_;
        if (lastFrame && !options_.screenshotPath.empty()) capture = options_.screenshotPath;
        const bool requested = screenshotRequested_;
        screenshotRequested_ = false;
        screenshotRequest_.clear();
        // A note ("Screenshot saved: ...") would end up in the next
        // screenshot; it is left out of captured frames. Errors stay visible.
        std::string hiddenNote;
        PanelState& panel = lab_.panel();
        if (!capture.empty() && panel.messageKind == MessageKind::Note) hiddenNote.swap(panel.message);
        const bool drawnOk = drawFrame(seconds);
        if (!hiddenNote.empty() && panel.message.empty()) panel.message.swap(hiddenNote);
        if (!drawnOk) return exitStatus_;
        placePress();
        // Read before the swap: the back buffer holds exactly this frame.
        if (!capture.empty()) {
            auto written = writeScreenshot(capture);
            if (!written) {
                if (lastFrame && !requested) {
                    printLine(written.error());
                    return 1;
                }
                lab_.error(written.error());
                carryOutEffects();
            } else if (requested) {
                lab_.note("Screenshot saved: " + capture);
                carryOutEffects();
            }
        }
        glfwSwapBuffers(window_->handle());
        if (!startRecorded) {
            recordDumpStep("(start)");
            startRecorded = true;
        } else if (nextScript_ != scriptBefore) {
            recordDumpStep(script_[nextScript_ - 1].source);
        }
        if (framesToDraw_ > 0) --framesToDraw_;
        if (options_.frames > 0 && scriptFinished() && nextScript_ == scriptBefore) {
            ++framesAfterScript;
            if (framesAfterScript >= options_.frames) break;
        }
    }
    // A window driven by hand (or by xdotool) ends with the state it was
    // left in; an automated run's last step is its script's.
    if (!options_.automated()) recordDumpStep("(quit)");
    if (!options_.dumpPath.empty()) {
        auto written = dump_.write(options_.dumpPath, inputFiles());
        if (!written) {
            printLine(written.error());
            return 1;
        }
    }
    return 0;
}

void LectureWindow::recordDumpStep(const std::string& command) {
    if (options_.dumpPath.empty()) return;
    const PanelState& panel = lab_.panel();
    DumpStep step;
    step.command = command;
    step.scene = lab_.scene();
    step.model = lab_.scene().model;  // a file's path, "" for the sword, or a built-in model's name
    step.message = panel.message;
    step.messageKind = panel.message.empty() ? "none" : panel.messageKind == MessageKind::Error ? "error" : "note";
    step.errorBannerDrawn = lastPanel_.drawn.errorBanner;
    step.jumpHighlightDrawn = lastPanel_.drawn.jumpHighlight;
    step.helpDrawn = lastPanel_.drawn.help;
    step.panelShown = lab_.panelShown();
    step.captionShown = lab_.captionShown();
    step.historyJump = !lab_.history().empty() && lab_.history().latest().jump;
    step.tourStep = lab_.tourIndex() + 1;
    step.tourSteps = static_cast<int>(tourSteps().size());
    step.angleSliderRects = lastPanel_.drawn.angleSliderRects;
    step.fileFieldRect = lastPanel_.drawn.fileFieldRect;
    step.lessonArea = lastPanel_.lessonArea;
    dump_.add(std::move(step));
}

bool LectureWindow::drawFrame(double seconds) {
    const glm::ivec2 fb = window_->framebufferSize();
    if (fb.x <= 0 || fb.y <= 0) return true;  // minimised: nothing to draw
    ImGui_ImplGlfw_NewFrame();
    ImGuiIO& io = ImGui::GetIO();
    if (options_.automated()) {
        // The X server puts the pointer wherever it likes; an automated
        // picture must not depend on it.
        io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
        for (bool& down : io.MouseDown) down = false;
    } else {
        // The backend read the live pointer and buttons; ImGui must see them
        // as the queued events shown so far left them (input_queue.h). The
        // pointer is live again once the queue has caught up.
        for (std::size_t i = 0; i < pointer_.buttons.size(); ++i) io.MouseDown[i] = pointer_.buttons[i];
        if (pointer_.replayingClick && io.MousePos.x > -FLT_MAX)
            io.MousePos = ImVec2(static_cast<float>(pointer_.clickAt.x), static_cast<float>(pointer_.clickAt.y));
        if (input_.empty()) pointer_.replayingClick = false;
    }
    if (!options_.automated() && io.MousePos.x > -FLT_MAX) {
        // The backend reports screen coordinates; the picture is drawn in
        // framebuffer pixels (they differ on high-DPI screens).
        const glm::ivec2 size = window_->windowSize();
        if (size.x > 0 && size.y > 0) {
            io.MousePos.x *= static_cast<float>(fb.x) / static_cast<float>(size.x);
            io.MousePos.y *= static_cast<float>(fb.y) / static_cast<float>(size.y);
        }
    }

    const PictureOptions picture = labPicture(lab_, fb.x, fb.y, seconds);
    const CommandSink act = [&](const Command& command) { execute(command); };
    LabPanelReport report;
    const PanelDrawer panel = labPanel(lab_, *ui_, act, report);
    // Frames while something moves skip the software anti-aliasing; the last
    // frame after an event (framesToDraw_ counts down to it) is a still one,
    // drawn in full. Automated runs always draw in full (their screenshots are
    // compared with goldens); --bench-frames decides for itself.
    if (!benchmarking_)
        renderer_->setInteractive(!options_.automated() && (framesToDraw_ > 1 || isPlaying(lab_.scene())));
    auto result = drawPicture(*renderer_, *ui_, lab_.scene(), picture, panel);
    if (!result) {
        printLine(result.error());
        exitStatus_ = 1;
        return false;
    }
    lastPanel_ = report;
    return true;
}

Result<bool> LectureWindow::writeScreenshot(const std::string& path) {
    const glm::ivec2 fb = window_->framebufferSize();
    if (fb.x <= 0 || fb.y <= 0) return Result<bool>::failure("screenshot: the window is minimised, nothing to save");
    std::vector<std::uint8_t> pixels(static_cast<std::size_t>(fb.x) * static_cast<std::size_t>(fb.y) * 4u);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadPixels(0, 0, fb.x, fb.y, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    const std::string glErrors = takeGlErrors();
    if (!glErrors.empty()) return Result<bool>::failure("screenshot: reading the window failed: " + glErrors);
    return writePngAtomic(imageFromReadBack(fb.x, fb.y, std::move(pixels)), path, inputFiles());
}

std::vector<FileIdentity> LectureWindow::inputFiles() const {
    std::vector<FileIdentity> inputs = lab_.inputFiles();
    if (auto identity = identityOf(options_.scriptPath)) inputs.push_back(*identity);
    return inputs;
}

int runLectureWindow(const AppOptions& options) {
    LectureWindow window(options);
    return window.run();
}

}  // namespace gimbal
