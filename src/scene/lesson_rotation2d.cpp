// The tour's "rotation in R²" lesson (LessonKind::Rotation2D): the vector v,
// its image R(θ)·v, the 2×2 matrix and the same turn as e^{iθ}·(x + iy); the
// right view turns by Rz(θ), whose upper-left block is R(θ). See
// lesson_frame.h.
#include "scene/lesson_frame.h"

#include <glm/gtc/matrix_transform.hpp>

#include <complex>
#include <string>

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
    const std::complex<double> unit = std::polar(1.0, degToRad(lesson.angleDeg));
    const std::complex<double> product = unit * std::complex<double>(lesson.vector.x, lesson.vector.y);
    out.unitComplex = {unit.real(), unit.imag()};
    out.complexProduct = {product.real(), product.imag()};
    return out;
}

// A complex number (real, imaginary) as "a + bi", each part with `digits`
// decimals.
std::string complexText(const glm::dvec2& z, int digits) {
    const std::string real = formatted("%.*f", digits, std::abs(z.x) < 5e-4 ? 0.0 : z.x);
    const std::string imaginary = formatted("%.*f", digits, std::abs(z.y));
    return real + (z.y < 0.0 && std::abs(z.y) >= 5e-4 ? " − " : " + ") + imaginary + "i";
}

// The left view of the R² step: a flat picture, no gimbal.
void adaptRotation2D(const Rotation2DLesson& lesson, FrameDescription& frame) {
    ViewDescription& view = frame.euler;
    clearGimbalView(view);
    view.showAxesGizmo = false;
    view.bodyRotation = rotZ(degToRad(lesson.angleDeg));
    view.heading = "Rotation in R²";
    // In ℂ: e^iθ with the matrix's digits (its first column), then v = x + iy
    // turned by it into R·v, with the plane's two decimals. Two lines, as the
    // plane's layout expects (ui/lesson_rotation2d_view.cpp), of at most 35
    // characters each.
    view.readout = {formatted("θ = %.1f°", lesson.angleDeg) + "   e^iθ = " + complexText(lesson.unitComplex, 3),
                    "e^iθ·(" + complexText(lesson.vector, 2) + ") = " + complexText(lesson.complexProduct, 2)};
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
