#include "app/lab_frame.h"

#include <backends/imgui_impl_glfw.h>
#include <imgui.h>

#include <chrono>

#include "app/keys.h"
#include "app/tour.h"
#include "io/messages.h"
#include "ui/lesson_view.h"

namespace gimbal {

namespace {

int glfwActionOf(InputAction action) {
    switch (action) {
        case InputAction::Press: return GLFW_PRESS;
        case InputAction::Release: return GLFW_RELEASE;
        case InputAction::Repeat: return GLFW_REPEAT;
    }
    return GLFW_RELEASE;
}

// Whether ImGui has the keyboard now, between frames. io.WantCaptureKeyboard
// is worked out at the start of a frame, so it still says "taken" for the
// keys after the Enter that closed a typed entry (and "free" for those
// after the click that opened one). The active item is what the next frame
// will report: the panel has no keyboard navigation and no modal windows.
bool keyboardTaken() { return ImGui::IsAnyItemActive(); }

}  // namespace

InputAction inputActionOf(int glfwAction) {
    return glfwAction == GLFW_PRESS     ? InputAction::Press
           : glfwAction == GLFW_RELEASE ? InputAction::Release
                                        : InputAction::Repeat;
}

void deliverFrameInput(GLFWwindow* window, const std::vector<InputEvent>& events, bool touring, bool viewsTakePointer,
                       ShownPointer& pointer, std::vector<Command>& commands) {
    for (const InputEvent& event : events) {
        const int action = glfwActionOf(event.action);
        switch (event.kind) {
            case InputEvent::Kind::Key: {
                ImGui_ImplGlfw_KeyCallback(window, event.code, event.scancode, action, event.mods);
                if (event.action == InputAction::Release) break;
                const int key = event.code;
                const bool nudgeKey = key == GLFW_KEY_Q || key == GLFW_KEY_A || key == GLFW_KEY_W ||
                                      key == GLFW_KEY_S || key == GLFW_KEY_E || key == GLFW_KEY_D;
                // Held keys repeat only where repeating makes sense: moving a slider.
                if (event.action == InputAction::Repeat && !(nudgeKey && (event.mods & GLFW_MOD_CONTROL) == 0)) break;
                if (auto command = commandForKey(key, event.mods, keyboardTaken(), touring))
                    commands.push_back(*command);
                break;
            }
            case InputEvent::Kind::Char:
                ImGui_ImplGlfw_CharCallback(window, event.codepoint);
                if (auto command = commandForChar(event.codepoint, keyboardTaken())) commands.push_back(*command);
                break;
            case InputEvent::Kind::MouseButton:
                ImGui_ImplGlfw_MouseButtonCallback(window, event.code, action, event.mods);
                pointer.clickAt = {event.x, event.y};
                pointer.replayingClick = true;
                if (event.code >= 0 && event.code < static_cast<int>(pointer.buttons.size()))
                    pointer.buttons[static_cast<std::size_t>(event.code)] = event.action == InputAction::Press;
                if (event.code != GLFW_MOUSE_BUTTON_LEFT && event.code != GLFW_MOUSE_BUTTON_RIGHT) break;
                if (event.action == InputAction::Press && viewsTakePointer) {
                    // Whether the press is on a view or on an ImGui window (the
                    // panel, the R² plane) is known only once a frame has seen
                    // the pointer where it was pressed: the window draws nothing
                    // while the pointer moves over the views, so the last
                    // frame's WantCaptureMouse may be about another place.
                    pointer.pressToPlace = true;
                } else if (event.action == InputAction::Release) {
                    pointer.pressToPlace = false;
                    pointer.dragging = false;
                }
                break;
            case InputEvent::Kind::Scroll:
                ImGui_ImplGlfw_ScrollCallback(window, event.dx, event.dy);
                if (!ImGui::GetIO().WantCaptureMouse && viewsTakePointer) commands.push_back(cmd::Zoom{event.dy});
                break;
        }
    }
}

bool pressStartsDrag(ShownPointer& pointer) {
    if (!pointer.pressToPlace) return false;
    pointer.pressToPlace = false;
    // The frame just drawn saw the press: ImGui claimed it, or it is a
    // drag on one of the two views.
    if (ImGui::GetIO().WantCaptureMouse) return false;
    pointer.dragging = true;
    return true;
}

PictureOptions labPicture(const Lab& lab, int width, int height, double seconds) {
    PictureOptions picture;
    picture.width = width;
    picture.height = height;
    picture.showPanel = lab.panelShown();
    picture.showText = lab.captionShown();
    picture.deltaSeconds = static_cast<float>(seconds);
    if (lab.touring())
        picture.badge = formatted("Step %d / %d", lab.tourIndex() + 1, static_cast<int>(tourSteps().size()));
    return picture;
}

PanelDrawer labPanel(Lab& lab, const UiContext& ui, const CommandSink& act, LabPanelReport& report) {
    // Before the scene is described: what the panel sets is what this frame draws.
    return [&lab, &ui, act, &report](Scene& scene, const FrameLayout& layout, const FrameSource& describe) {
        const auto start = std::chrono::steady_clock::now();
        report.panel = layout.panel;
        // The R² plane takes the pointer before the panel: a drag there turns θ.
        report.lessonArea = lessonPointerInput(scene, layout, ui.fonts(), ui.uiScale(), act);
        PanelInputs inputs;
        inputs.layout = &layout;
        inputs.describe = describe;
        inputs.fonts = &ui.fonts();
        inputs.uiScale = ui.uiScale();
        inputs.history = &lab.history();
        inputs.act = act;
        inputs.afterControls = [&lab] { lab.recordHistory(); };
        report.drawn = drawControlPanel(scene, lab.panel(), inputs);
        report.panelMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    };
}

}  // namespace gimbal
