// lecture_window.h — the shell of gimbal-lab: the GLFW window, the renderer,
// ImGui, the loop and the callbacks, around the lab core (lab.h), which
// holds the state and carries out every command. Private to src/app:
// app.cpp (setup, the loop, a frame), window_input.cpp (the callbacks) and
// window_bench.cpp (--bench-frames) share it.
#pragma once

// glad before GLFW: the GL declarations come from glad, GLFW adds none.
#include <glad/gl.h>

#include "app/app.h"
#include "app/glfw_window.h"
#include "app/input_queue.h"
#include "app/lab_frame.h"
#include "app/lab.h"
#include "app/orientation_dump.h"
#include "app/script.h"
#include "picture/picture.h"

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <chrono>
#include <array>
#include <memory>
#include <string>
#include <vector>

namespace gimbal {

using Clock = std::chrono::steady_clock;

// Automated runs step time by one 60 Hz frame, so timers (the jump
// highlight, notes) and path playback give the same pixels on every run.
inline constexpr double kAutomatedFrameSeconds = 1.0 / 60.0;
// ImGui answers an input one frame late (hover, click, release), so each
// event is followed by a few frames before the window goes idle again.
inline constexpr int kFramesAfterEvent = 3;

double millisecondsSince(Clock::time_point start);
// One line on stderr, of bounded length whatever a file held (io/messages.h).
void printLine(const std::string& message);

class LectureWindow {
public:
    explicit LectureWindow(const AppOptions& options) : options_(options) {}
    ~LectureWindow();
    LectureWindow(const LectureWindow&) = delete;
    LectureWindow& operator=(const LectureWindow&) = delete;

    int run();

private:
    // Setup, in order; each prints its own one-line error.
    bool loadScript();
    bool openWindow();
    void installCallbacks();
    void rebuildUi(float scale);

    // The loop.
    int loop();
    int bench();
    void waitForWork();
    void stepScript();
    float wantedUiScale() const;
    bool drawFrame(double seconds);
    void recordDumpStep(const std::string& command);
    bool scriptFinished() const { return nextScript_ >= script_.size() && waitFrames_ == 0; }

    // A command from anywhere (a key, the panel, the script), carried out
    // now by the lab; then what it asks of the window.
    void execute(const Command& command);
    void carryOutEffects();
    Result<bool> writeScreenshot(const std::string& path);
    std::vector<FileIdentity> inputFiles() const;
    void wakeUp(int frames = kFramesAfterEvent) { framesToDraw_ = std::max(framesToDraw_, frames); }

    // GLFW callbacks (window_input.cpp), forwarded to ImGui's GLFW backend first.
    static LectureWindow& self(GLFWwindow* window) {
        return *static_cast<LectureWindow*>(glfwGetWindowUserPointer(window));
    }
    static void onKey(GLFWwindow* window, int key, int scancode, int action, int mods);
    static void onChar(GLFWwindow* window, unsigned int codepoint);
    static void onMouseButton(GLFWwindow* window, int button, int action, int mods);
    // Hands the queued events one frame can show to ImGui's backend, and
    // their commands to pending_ (window_input.cpp). Before the frame.
    void deliverInput();
    // After the frame that saw a press: a drag on a view, unless ImGui took it.
    void placePress();
    static void onCursorPos(GLFWwindow* window, double x, double y);
    bool pointerMayChangeUi(double x, double y) const;
    static void onScroll(GLFWwindow* window, double dx, double dy);
    static void onDrop(GLFWwindow* window, int count, const char** paths);
    static void onFocus(GLFWwindow* window, int focused);
    static void onCursorEnter(GLFWwindow* window, int entered);
    static void onRefresh(GLFWwindow* window);
    static void onFramebufferSize(GLFWwindow* window, int width, int height);
    static void onContentScale(GLFWwindow* window, float x, float y);

    const AppOptions options_;

    // Owned in creation order; the destructor tears them down in reverse.
    std::unique_ptr<GlfwLibrary> glfw_;
    std::unique_ptr<Window> window_;
    std::unique_ptr<Renderer> renderer_;
    std::unique_ptr<UiContext> ui_;
    bool imguiBackend_ = false;

    Lab lab_;
    InputQueue input_;  // keys, characters, buttons, the wheel: not yet shown to ImGui
    std::vector<Command> pending_;  // from callbacks, carried out before the next frame
    std::vector<ScriptLine> script_;
    std::size_t nextScript_ = 0;
    int waitFrames_ = 0;
    OrientationDump dump_;
    std::string screenshotRequest_;  // the path for the next frame's screenshot
    bool screenshotRequested_ = false;

    int framesToDraw_ = kFramesAfterEvent;
    bool quit_ = false;
    glm::dvec2 dragFrom_{0.0};
    // The pointer as the events in order saw it (window coordinates), and
    // the buttons as the queue has shown them: while queued events are
    // still being shown, ImGui takes the pointer from the last click shown
    // and the buttons from the queue, not the live ones (input_queue.h).
    glm::dvec2 lastCursor_{0.0};
    bool cursorSeen_ = false;
    ShownPointer pointer_;  // the buttons and the click the queue has shown ImGui, the press to place
    int exitStatus_ = 0;
    bool benchmarking_ = false;  // --bench-frames sets the renderer's interactive mode itself
    LabPanelReport
        lastPanel_;  // the panel's rectangle, the lesson's pointer area and the panel's time in the last frame
};

}  // namespace gimbal
