// web_page.h — the shell of the web page (docs/web.md): emscripten's GLFW
// on the page's canvas (WebGL2), the shared renderer and the picture
// (picture/picture.h), ImGui's GLFW backend for input only, around the lab
// core (app/lab.h), which holds the state and carries out every command,
// exactly as in the window (src/app).
//
// What a browser does differently is here and in page.js, nowhere else:
// files come from a picker or a drop into the in-memory folder /uploads and
// are opened by name from there (so a message names "broken.json", as the
// window's does); Save and the screenshot become downloads; fullscreen is
// the browser's; the title is the tab's; the page's address can hold the
// state (link.json, written by page.js before the lab starts).
#pragma once

#include "app/command_line.h"
#include "app/input_queue.h"
#include "app/lab_frame.h"
#include "app/lab.h"
#include "picture/picture.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace gimbal {

// The in-memory folder that page.js writes picked and dropped files into,
// and the current folder of the lab.
inline constexpr const char* kUploadFolder = "/uploads";
// Where Save writes the scene before the download.
inline constexpr const char* kDownloadFolder = "/downloads";
// What page.js writes the address's #scene= into.
inline constexpr const char* kLinkSceneFile = "link.json";

class WebPage {
public:
    // Opens the canvas's context and the lab. `args` are the page address's
    // parameters as page.js turned them into the window's command line
    // (?tour=5 → --tour 5); a bad one, or a broken linked scene, shows its
    // message over the default start, as a broken file does in the window.
    // False when the page cannot run at all (no WebGL2): said on the page.
    bool start(const std::vector<std::string>& args);
    // One animation frame: input, commands, time, and a picture when
    // something changed.
    void frame();

    // The page as a new visit finds it, without loading it again: a new lab
    // started as the address says, a new ImGui context (no tab or widget
    // state carries over), the sword. The tests shoot each golden after it.
    void restart();

    // From page.js.
    void execute(const Command& command);
    void openUploads(const std::vector<std::string>& names);
    std::string stateJson() const;
    std::string linkSceneJson() const;
    bool busy() const;
    int framesDrawn() const { return framesDrawn_; }

private:
    bool openCanvas();
    // Starts lab_ as `args` say; a problem with them is shown, not fatal.
    bool startLab(const std::vector<std::string>& args);
    // The page cannot go on (no WebGL2, a GL error): the message replaces
    // the canvas, and no frame is drawn after it. Returns false.
    bool fail(const std::string& problem);
    void rebuildUi(float scale);
    glm::ivec2 canvasSize() const;
    void carryOutEffects();
    void saveDownload(const std::string& fieldName);
    bool drawFrame(double seconds);
    void deliverInput();
    void placePress();
    void wakeUp(int frames = 3) { framesToDraw_ = std::max(framesToDraw_, frames); }

    static WebPage& self(GLFWwindow* window) { return *static_cast<WebPage*>(glfwGetWindowUserPointer(window)); }
    static void onKey(GLFWwindow* window, int key, int scancode, int action, int mods);
    static void onChar(GLFWwindow* window, unsigned int codepoint);
    static void onMouseButton(GLFWwindow* window, int button, int action, int mods);
    static void onCursorPos(GLFWwindow* window, double x, double y);
    static void onScroll(GLFWwindow* window, double dx, double dy);
    static void onCursorEnter(GLFWwindow* window, int entered);

    GLFWwindow* window_ = nullptr;
    std::unique_ptr<Renderer> renderer_;
    std::unique_ptr<UiContext> ui_;
    bool imguiBackend_ = false;
    std::vector<std::string> args_;  // the address's, for restart()
    Lab lab_;
    PanelDrawn lastDrawn_;
    InputQueue input_;
    std::vector<Command> pending_;
    glm::ivec2 lastCanvas_{0};
    double lastFrameMs_ = 0.0;  // when the last animation frame began
    double lastDrawMs_ = 0.0;  // how long its picture took to draw
    int framesToDraw_ = 3;
    int framesDrawn_ = 0;
    bool failed_ = false;
    bool started_ = false;  // the first frame is drawn: input is shown to ImGui from then on
    std::string captureName_;  // the screenshot's download name, for the next frame
    ShownPointer pointer_;  // the buttons and the click the queue has shown ImGui, the press to place
    glm::dvec2 dragFrom_{0.0};
    glm::dvec2 lastCursor_{0.0};  // canvas pixels
    bool cursorInside_ = false;  // over the canvas (a moved pointer, no leave since)
};

}  // namespace gimbal
