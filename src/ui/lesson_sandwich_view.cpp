// The controls of the sandwich lesson (scene/lesson_sandwich.cpp): q's θ
// about u and the scale s of q. Its picture is drawn in the views
// themselves (arrows, arcs and their labels), so the overlay adds nothing.
// See lesson_view.h.
#include "ui/lesson_view.h"

#include <imgui.h>

#include <algorithm>

namespace gimbal {

namespace {

void drawNothing(const FrameDescription&, const UiFonts&, float, const LessonSpace&) {}

// The scale's slider: enough either side of 1 to see s² on the sword.
constexpr double kScaleLo = 0.5;
constexpr double kScaleHi = 1.5;

void sandwichControls(const Scene& scene, float, float labelWidth, const CommandSink& act) {
    LessonState lesson = scene.lesson;
    if (draw::roomForRow() && draw::angleSlider("θ", "##sandwich theta", lesson.angleDeg, 0.0, 360.0, labelWidth))
        act(cmd::SetLesson{lesson});
    if (draw::roomForRow()) {
        draw::controlLabel("s", labelWidth);
        if (ImGui::SliderScalar("##sandwich scale", ImGuiDataType_Double, &lesson.sandwichScale, &kScaleLo, &kScaleHi,
                                "q ← %.2f·q")) {
            lesson.sandwichScale = std::clamp(lesson.sandwichScale, 0.1, 4.0);
            act(cmd::SetLesson{lesson});
        }
    }
}

}  // namespace

const LessonView& sandwichLessonView() {
    static constexpr LessonView view{LessonKind::Sandwich, drawNothing, sandwichControls, nullptr};
    return view;
}

}  // namespace gimbal
