// The window's GLFW callbacks (lecture_window.h). Keys, characters, mouse
// buttons and the wheel are queued (app/input_queue.h) and handed to ImGui's
// GLFW backend a frame's worth at a time; what is meant for the lab becomes
// a command, carried out before the frame. The other callbacks forward to
// the backend at once.
#include "app/lecture_window.h"

#include <backends/imgui_impl_glfw.h>
#include <imgui.h>

#include "app/keys.h"
#include "scene/scene_edit.h"

namespace gimbal {

void LectureWindow::installCallbacks() {
    GLFWwindow* w = window_->handle();
    glfwSetWindowUserPointer(w, this);
    glfwSetKeyCallback(w, onKey);
    glfwSetCharCallback(w, onChar);
    glfwSetMouseButtonCallback(w, onMouseButton);
    glfwSetCursorPosCallback(w, onCursorPos);
    glfwSetScrollCallback(w, onScroll);
    glfwSetDropCallback(w, onDrop);
    glfwSetWindowFocusCallback(w, onFocus);
    glfwSetCursorEnterCallback(w, onCursorEnter);
    glfwSetWindowRefreshCallback(w, onRefresh);
    glfwSetFramebufferSizeCallback(w, onFramebufferSize);
    glfwSetWindowContentScaleCallback(w, onContentScale);
}

// The callbacks only queue (input_queue.h); deliverInput hands the queue to
// ImGui's backend and to the lab, one frame's worth at a time.
void LectureWindow::onKey(GLFWwindow* window, int key, int scancode, int action, int mods) {
    LectureWindow& app = self(window);
    const bool modifier = key >= GLFW_KEY_LEFT_SHIFT && key <= GLFW_KEY_RIGHT_SUPER;  // GLFW numbers the eight in a row
    app.input_.push(InputEvent::key(key, scancode, inputActionOf(action), mods, modifier));
    app.wakeUp();
}

void LectureWindow::onChar(GLFWwindow* window, unsigned int codepoint) {
    LectureWindow& app = self(window);
    app.input_.push(InputEvent::character(codepoint));
    app.wakeUp();
}

void LectureWindow::onMouseButton(GLFWwindow* window, int button, int action, int mods) {
    LectureWindow& app = self(window);
    // GLFW reports moves and buttons in the order they happened; before the
    // first move the pointer is asked for.
    glm::dvec2 at = app.lastCursor_;
    if (!app.cursorSeen_) glfwGetCursorPos(window, &at.x, &at.y);
    app.input_.push(InputEvent::mouseButton(button, inputActionOf(action), mods, at.x, at.y));
    app.wakeUp();
}

void LectureWindow::onScroll(GLFWwindow* window, double dx, double dy) {
    LectureWindow& app = self(window);
    app.input_.push(InputEvent::scroll(dx, dy));
    app.wakeUp();
}

void LectureWindow::deliverInput() {
    if (input_.empty()) return;
    deliverFrameInput(window_->handle(), input_.takeFrame(), lab_.touring(), !options_.automated(), pointer_, pending_);
    wakeUp();  // the events left wait for the next frames
}

void LectureWindow::placePress() {
    if (pressStartsDrag(pointer_)) glfwGetCursorPos(window_->handle(), &dragFrom_.x, &dragFrom_.y);
}

void LectureWindow::onCursorPos(GLFWwindow* window, double x, double y) {
    LectureWindow& app = self(window);
    app.lastCursor_ = {x, y};
    app.cursorSeen_ = true;
    if (app.pointer_.dragging) {
        app.pending_.push_back(cmd::Orbit{x - app.dragFrom_.x, y - app.dragFrom_.y});
        app.dragFrom_ = {x, y};
        app.wakeUp();
        return;
    }
    // A pointer moving over the views changes nothing on screen: a lecturer
    // pointing at the sword should not keep the window drawing. Over the
    // panel, or while ImGui has the pointer or floats a window over the
    // views, hover highlights follow it.
    if (app.pointerMayChangeUi(x, y)) app.wakeUp();
}

bool LectureWindow::pointerMayChangeUi(double x, double y) const {
    if (ImGui::GetIO().WantCaptureMouse || lab_.panel().showHelp || !lab_.panel().message.empty()) return true;
    const glm::ivec2 size = window_->windowSize();
    const glm::ivec2 fb = window_->framebufferSize();
    if (size.x <= 0 || size.y <= 0) return false;
    const double px = x * fb.x / size.x;
    const double py = y * fb.y / size.y;
    const glm::ivec4& p = lastPanel_.panel;
    return px >= p.x && py >= p.y && px < p.x + p.z && py < p.y + p.w;
}

void LectureWindow::onDrop(GLFWwindow* window, int count, const char** paths) {
    LectureWindow& app = self(window);
    cmd::Drop drop;
    for (int i = 0; i < count; ++i) drop.paths.emplace_back(paths[i]);
    app.pending_.push_back(std::move(drop));
    app.wakeUp();
}

void LectureWindow::onFocus(GLFWwindow* window, int focused) {
    ImGui_ImplGlfw_WindowFocusCallback(window, focused);
    LectureWindow& app = self(window);
    if (!focused) {
        // A release outside the window never arrives.
        app.pointer_.forgetButtons();
    }
    app.wakeUp();
}

void LectureWindow::onCursorEnter(GLFWwindow* window, int entered) {
    ImGui_ImplGlfw_CursorEnterCallback(window, entered);
    self(window).wakeUp();
}

void LectureWindow::onRefresh(GLFWwindow* window) { self(window).wakeUp(1); }

void LectureWindow::onFramebufferSize(GLFWwindow* window, int, int) { self(window).wakeUp(); }

void LectureWindow::onContentScale(GLFWwindow* window, float, float) { self(window).wakeUp(); }

}  // namespace gimbal
