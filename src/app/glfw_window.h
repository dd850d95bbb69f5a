// glfw_window.h — the GLFW side of gimbal-lab: the library's lifetime, one
// window with a GL 3.3 core context, fullscreen switching, and the sizes
// the app needs (framebuffer pixels, screen coordinates, content scale).
//
// Every GLFW call that can fail is checked; GLFW's own messages arrive
// through the error callback and are printed on one line each.
#pragma once

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <glm/vec2.hpp>

#include "core/result.h"

#include <memory>
#include <string>

namespace gimbal {

// glfwInit and glfwTerminate, in that order.
class GlfwLibrary {
public:
    // Fails when no display can be opened; the message is GLFW's reason.
    static Result<std::unique_ptr<GlfwLibrary>> init();
    ~GlfwLibrary();
    GlfwLibrary(const GlfwLibrary&) = delete;
    GlfwLibrary& operator=(const GlfwLibrary&) = delete;

private:
    GlfwLibrary() = default;
};

class Window {
public:
    // A window of `width` × `height` screen coordinates (0: chosen from the
    // primary monitor's work area), its context current.
    static Result<std::unique_ptr<Window>> create(int width, int height, const std::string& title);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    GLFWwindow* handle() const { return window_; }
    glm::ivec2 framebufferSize() const;
    glm::ivec2 windowSize() const;
    float contentScale() const;

    bool fullscreen() const { return fullscreen_; }
    // Fullscreen on the monitor the window is mostly on; back to the last
    // windowed position and size.
    void setFullscreen(bool on);

private:
    Window() = default;
    GLFWwindow* window_ = nullptr;
    bool fullscreen_ = false;
    glm::ivec2 windowedPos_{0};
    glm::ivec2 windowedSize_{1280, 720};
};

// The most recent message from GLFW's error callback ("" when none).
const std::string& lastGlfwError();

}  // namespace gimbal
