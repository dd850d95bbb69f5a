#include "app/glfw_window.h"

#include <algorithm>
#include <cstdio>

namespace gimbal {

namespace {

// GLFW's error callback carries no user pointer, so its state lives here:
// the one global the C library forces on us.
struct GlfwErrors {
    std::string last;
    bool print = false;  // off during glfwInit: the caller reports a missing display once
};

GlfwErrors& glfwErrors() {
    static GlfwErrors errors;
    return errors;
}

std::string& lastErrorStorage() { return glfwErrors().last; }

void onGlfwError(int code, const char* description) {
    lastErrorStorage() = description != nullptr ? description : "unknown error";
    if (glfwErrors().print) std::fprintf(stderr, "gimbal-lab: GLFW error 0x%x: %s\n", code, lastErrorStorage().c_str());
}

// The monitor holding most of the window, for fullscreen.
GLFWmonitor* monitorOf(GLFWwindow* window) {
    int count = 0;
    GLFWmonitor** monitors = glfwGetMonitors(&count);
    int wx = 0, wy = 0, ww = 0, wh = 0;
    glfwGetWindowPos(window, &wx, &wy);
    glfwGetWindowSize(window, &ww, &wh);
    GLFWmonitor* best = glfwGetPrimaryMonitor();
    long bestArea = -1;
    for (int i = 0; i < count; ++i) {
        const GLFWvidmode* mode = glfwGetVideoMode(monitors[i]);
        if (mode == nullptr) continue;
        int mx = 0, my = 0;
        glfwGetMonitorPos(monitors[i], &mx, &my);
        const long w = std::max(0, std::min(wx + ww, mx + mode->width) - std::max(wx, mx));
        const long h = std::max(0, std::min(wy + wh, my + mode->height) - std::max(wy, my));
        if (w * h > bestArea) {
            bestArea = w * h;
            best = monitors[i];
        }
    }
    return best;
}

}  // namespace

const std::string& lastGlfwError() { return lastErrorStorage(); }

Result<std::unique_ptr<GlfwLibrary>> GlfwLibrary::init() {
    glfwSetErrorCallback(onGlfwError);
    glfwErrors().print = false;
    if (glfwInit() != GLFW_TRUE)
        return Result<std::unique_ptr<GlfwLibrary>>::failure(lastErrorStorage().empty() ? "glfwInit failed"
                                                                                        : lastErrorStorage());
    glfwErrors().print = true;
    return Result<std::unique_ptr<GlfwLibrary>>::success(std::unique_ptr<GlfwLibrary>(new GlfwLibrary));
}

GlfwLibrary::~GlfwLibrary() { glfwTerminate(); }

Result<std::unique_ptr<Window>> Window::create(int width, int height, const std::string& title) {
    using Made = Result<std::unique_ptr<Window>>;
    if (width <= 0 || height <= 0) {
        // 85% of the work area, so the title bar and a task bar stay visible.
        int x = 0, y = 0, w = 1600, h = 900;
        if (GLFWmonitor* monitor = glfwGetPrimaryMonitor()) glfwGetMonitorWorkarea(monitor, &x, &y, &w, &h);
        width = std::max(640, w * 85 / 100);
        height = std::max(400, h * 85 / 100);
    }
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    // The renderer anti-aliases itself (MSAA into its own target, or edge strips);
    // a multisampled window would only cost time.
    glfwWindowHint(GLFW_SAMPLES, 0);
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    glfwWindowHint(GLFW_STENCIL_BITS, 0);  // nothing uses one (renderer.cpp clears it anyway)
    glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_TRUE);
    std::unique_ptr<Window> window(new Window);
    window->window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (window->window_ == nullptr)
        return Made::failure("cannot create a window with an OpenGL 3.3 core context: " +
                             (lastErrorStorage().empty() ? std::string("unknown reason") : lastErrorStorage()));
    glfwMakeContextCurrent(window->window_);
    if (glfwGetCurrentContext() != window->window_)
        return Made::failure("cannot make the window's OpenGL context current: " + lastErrorStorage());
    window->windowedSize_ = {width, height};
    return Made::success(std::move(window));
}

Window::~Window() {
    if (window_ != nullptr) glfwDestroyWindow(window_);
}

glm::ivec2 Window::framebufferSize() const {
    glm::ivec2 size(0);
    glfwGetFramebufferSize(window_, &size.x, &size.y);
    return size;
}

glm::ivec2 Window::windowSize() const {
    glm::ivec2 size(0);
    glfwGetWindowSize(window_, &size.x, &size.y);
    return size;
}

float Window::contentScale() const {
    float x = 1.0f, y = 1.0f;
    glfwGetWindowContentScale(window_, &x, &y);
    return std::max(x, y) > 0.0f ? std::max(x, y) : 1.0f;
}

void Window::setFullscreen(bool on) {
    if (on == fullscreen_) return;
    if (on) {
        GLFWmonitor* monitor = monitorOf(window_);
        const GLFWvidmode* mode = monitor != nullptr ? glfwGetVideoMode(monitor) : nullptr;
        if (mode == nullptr) {
            std::fprintf(stderr, "gimbal-lab: fullscreen: no monitor found\n");
            return;
        }
        glfwGetWindowPos(window_, &windowedPos_.x, &windowedPos_.y);
        glfwGetWindowSize(window_, &windowedSize_.x, &windowedSize_.y);
        glfwSetWindowMonitor(window_, monitor, 0, 0, mode->width, mode->height, mode->refreshRate);
    } else {
        glfwSetWindowMonitor(window_, nullptr, windowedPos_.x, windowedPos_.y, windowedSize_.x, windowedSize_.y,
                             GLFW_DONT_CARE);
    }
    fullscreen_ = on;
}

}  // namespace gimbal
