// The tour's "rotation in R²" lesson (LessonKind::Rotation2D): the vector v,
// its image R(θ)·v and the 2×2 matrix; the right view turns by Rz(θ), whose
// upper-left block is R(θ). See lesson_frame.h.
#include "scene/lesson_frame.h"

#include <glm/gtc/matrix_transform.hpp>

#include "core/angles.h"
#include "core/basic_rotations.h"
#include "core/matrix.h"
#include "io/messages.h"
#include "scene/frame.h"

namespace gimbal {

namespace {

Rotation2DLesson rotation2dLesson(const LessonState& lesson) {
    Rotation2DLesson out;
    out.angleDeg = lesson.angleDeg;
    out.vector = lesson.vector;
    out.matrix = rotation2d(degToRad(lesson.angleDeg));
    out.rotated = out.matrix * lesson.vector;
    return out;
}

// The left view of the R² step: a flat picture, no gimbal.
void adaptRotation2D(const Rotation2DLesson& lesson, FrameDescription& frame) {
    ViewDescription& view = frame.euler;
    clearGimbalView(view);
    view.showAxesGizmo = false;
    view.bodyRotation = rotZ(degToRad(lesson.angleDeg));
    view.heading = "Rotation in R²";
    view.readout = {formatted("θ = %.1f°", lesson.angleDeg),
                    formatted("v = (%.2f, %.2f)", lesson.vector.x, lesson.vector.y) + "   " +
                        formatted("R·v = (%.2f, %.2f)", lesson.rotated.x, lesson.rotated.y)};
    frame.lesson.area = view.viewport;
}

}  // namespace

const LessonModule& rotation2dLessonModule() {
    static constexpr LessonModule module{
        LessonKind::Rotation2D,
        [](const Scene& scene, LessonDescription& out) { out.rotation2d = rotation2dLesson(scene.lesson); },
        nullptr,
        [](const Scene& scene) { return rotZ(degToRad(scene.lesson.angleDeg)); },
        nullptr,
        [](const Scene&, FrameDescription& frame) { adaptRotation2D(frame.lesson.rotation2d, frame); },
    };
    return module;
}

}  // namespace gimbal
