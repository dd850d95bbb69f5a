// lab_frame.h — what both shells of the lab (the window, src/app/app.cpp,
// and the web page, src/web/web_page.cpp) do around each frame, written
// once: the queued input handed to ImGui's GLFW backend a frame's worth at
// a time, with the commands it means; the picture's options; and the
// panel drawer (the control panel and a lesson's pointer).
//
// Library gimbal_lab_frame: above gimbal_app_lib (the lab core) and
// gimbal_picture, and it needs ImGui's GLFW backend, so the lab core's
// tests do without it.
#pragma once

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <array>
#include <vector>

#include "app/input_queue.h"
#include "app/lab.h"
#include "picture/picture.h"

namespace gimbal {

InputAction inputActionOf(int glfwAction);

// The pointer as the queued events shown to ImGui so far left it
// (app/input_queue.h): while events are still being shown, ImGui must take
// the buttons from them and the pointer from the last click shown, not the
// live ones. And the press the next frame places: on a view (a drag of the
// camera) or on an ImGui window.
struct ShownPointer {
    std::array<bool, 5> buttons{};
    glm::dvec2 clickAt{0.0};
    bool replayingClick = false;
    bool pressToPlace = false;  // a press on the views or on ImGui: the next frame tells
    bool dragging = false;  // the camera follows the pointer

    void forgetButtons() {
        buttons.fill(false);
        pressToPlace = false;
        dragging = false;
    }
};

// Hands `events` (one frame's worth, InputQueue::takeFrame) to ImGui's GLFW
// backend and appends the commands they mean for the lab to `commands`.
// `viewsTakePointer`: presses may become camera drags and the wheel zooms
// (not in automated runs, where the pointer is ignored).
void deliverFrameInput(GLFWwindow* window, const std::vector<InputEvent>& events, bool touring, bool viewsTakePointer,
                       ShownPointer& pointer, std::vector<Command>& commands);

// After the frame that saw a press: true when it is a drag on a view
// (ImGui did not take it); the caller notes where the drag starts.
bool pressStartsDrag(ShownPointer& pointer);

// The picture of the lab at `width` × `height` pixels after `seconds`: the
// panel and caption as the lab shows them, the tour's badge.
PictureOptions labPicture(const Lab& lab, int width, int height, double seconds);

// What the panel drawer saw, once the frame is built.
struct LabPanelReport {
    PanelDrawn drawn;
    glm::ivec4 panel{0};  // the panel's rectangle, framebuffer pixels
    glm::ivec4 lessonArea{0};  // where the lesson took the pointer
    double panelMs = 0.0;  // building the panel's ImGui windows
};

// The control panel and the lesson's pointer (the R² plane takes the
// pointer before the panel), every change through `act`; `report` is
// filled while the frame is built and must outlive the drawer.
PanelDrawer labPanel(Lab& lab, const UiContext& ui, const CommandSink& act, LabPanelReport& report);

}  // namespace gimbal
