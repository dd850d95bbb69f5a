// The picture and controls of the "rotation in R²" lesson
// (scene/lesson_rotation2d.cpp): the plane with its grid and axes, v and
// R(θ)·v, the arc of θ and the 2×2 matrix with its numbers; θ's slider, and a
// drag on the plane that turns θ. See lesson_view.h.
#include "ui/lesson_view.h"

#include "ui/im_color.h"
#include "ui/lesson_draw.h"

#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "core/angles.h"

namespace gimbal {

namespace {

using draw::arrow;
using draw::Canvas;
using draw::niceStep;
using draw::text;
using draw::textSize;

const ImU32 kVector = IM_COL32(215, 222, 235, 255);
const ImU32 kRotated = IM_COL32(250, 209, 64, 255);  // the right view's axis colour
const ImU32 kArc = IM_COL32(255, 150, 90, 255);

// The left view's heading and its two readout lines (adaptRotation2D: θ and
// e^iθ; v and R·v as e^iθ·(x + iy)); the plane and the matrix go below them.
constexpr int kReadoutLines = 2;

// Where the plane goes in the left view: a square below the heading and
// readout, with the matrix beside it when the view is wide enough, else
// above it. The same in the overlay and for the pointer.
struct Plane {
    ImVec2 centre;
    float radius = 0.0f;  // pixels from the centre to the edge of the drawn square
    double pixelsPerUnit = 1.0;
    double extent = 1.0;  // plane units from the centre to the edge
    ImVec2 matrixAt;  // the matrix's top-left corner
    bool showMatrix = false;
    bool fits = false;  // false: the view is too small for the plane, nothing is drawn
};

// The matrix's two rows, as the overlay prints them.
constexpr const char* kMatrixLabel = "R(θ) =";
constexpr const char* kMatrixRowSample = "-0.000 -0.000";

struct MatrixSize {
    ImVec2 box;  // the numbers, their brackets and the label
    float lineHeight = 0.0f;
};

MatrixSize matrixSize(const UiFonts& fonts, float s) {
    const float size = kBodyFontPixels * s;
    const ImVec2 label = textSize(fonts.body, size, kMatrixLabel);
    const ImVec2 row = textSize(fonts.mono, size, kMatrixRowSample);
    MatrixSize m;
    m.lineHeight = row.y + 2.0f * s;
    m.box = ImVec2(label.x + 8.0f * s + row.x + 24.0f * s, 2.0f * m.lineHeight);
    return m;
}

// The R² plane in `area` (the left view), for the vector v.
Plane planeOf(const glm::ivec4& area, const glm::dvec2& vector, const UiFonts& fonts, float s) {
    const float m = draw::margin(s);
    const float pad = 8.0f * s;
    const float top = draw::textBlockBottom(area, kReadoutLines, s) + draw::gap(s);
    const float bottom = static_cast<float>(area.y + area.w) - m;
    const float left = static_cast<float>(area.x) + m;
    const float right = static_cast<float>(area.x + area.z) - m;
    const MatrixSize matrix = matrixSize(fonts, s);
    const ImVec2 matrixOuter(matrix.box.x + 2.0f * pad, matrix.box.y + 2.0f * pad);
    Plane plane;
    const float width = right - left;
    const float height = bottom - top;
    float side = std::min(width, height);
    ImVec2 squareMin(left + 0.5f * (width - side), top);
    if (width - matrixOuter.x - m >= 0.5f * height) {
        // Wide: the plane at the left, the matrix at the right, level with its top.
        side = std::min(height, width - matrixOuter.x - m);
        squareMin = ImVec2(left, top);
        plane.matrixAt = ImVec2(right - matrixOuter.x + pad, top + pad);
        plane.showMatrix = true;
    } else if (height - matrixOuter.y - m >= 0.5f * width && matrixOuter.x <= width) {
        // Tall: the matrix above the plane.
        plane.matrixAt = ImVec2(right - matrixOuter.x + pad, top + pad);
        plane.showMatrix = true;
        side = std::min(width, height - matrixOuter.y - m);
        squareMin = ImVec2(left + 0.5f * (width - side), top + matrixOuter.y + m);
    }
    plane.fits = side >= 4.0f * kBodyFontPixels * s && top + side <= bottom + 0.5f;
    plane.showMatrix = plane.showMatrix && plane.fits;
    plane.radius = 0.5f * std::max(side, 1.0f);
    plane.centre = ImVec2(squareMin.x + plane.radius, squareMin.y + plane.radius);
    plane.extent = 1.3 * std::max(1.0, glm::length(vector));
    plane.pixelsPerUnit = plane.radius / plane.extent;
    return plane;
}

ImVec2 onPlane(const Plane& plane, const glm::dvec2& p) {
    return ImVec2(plane.centre.x + static_cast<float>(p.x * plane.pixelsPerUnit),
                  plane.centre.y - static_cast<float>(p.y * plane.pixelsPerUnit));
}

void drawMatrix(Canvas& canvas, const UiFonts& fonts, float s, ImVec2 at, const glm::dmat2& m) {
    const float size = kBodyFontPixels * s;
    char rows[2][64];
    for (int r = 0; r < 2; ++r) {
        const double a = std::abs(m[0][r]) < 5e-4 ? 0.0 : m[0][r];
        const double b = std::abs(m[1][r]) < 5e-4 ? 0.0 : m[1][r];
        std::snprintf(rows[r], sizeof rows[r], "%6.3f %6.3f", a, b);
    }
    const MatrixSize extent = matrixSize(fonts, s);
    const ImVec2 labelSize = textSize(fonts.body, size, kMatrixLabel);
    const float lineHeight = extent.lineHeight;
    const float pad = 8.0f * s;
    const ImVec2 boxMin(at.x - pad, at.y - pad);
    const ImVec2 boxMax(at.x + extent.box.x + pad, at.y + extent.box.y + pad);
    ImDrawList* list = canvas.list;
    list->AddRectFilled(boxMin, boxMax, ink().box, 5.0f * s);
    draw::mark(canvas, boxMin, boxMax, "matrix", true);
    text(canvas, fonts.body, size, ImVec2(at.x, at.y + 0.5f * lineHeight), ink().text, kMatrixLabel);
    const float x0 = at.x + labelSize.x + 8.0f * s;
    const float x1 = at.x + extent.box.x - 2.0f * s;
    // Brackets as lines, so they span both rows.
    for (float x : {x0, x1}) {
        const float hook = x == x0 ? 4.0f * s : -4.0f * s;
        list->AddLine(ImVec2(x, at.y), ImVec2(x, at.y + 2.0f * lineHeight), ink().text, 1.5f * s);
        list->AddLine(ImVec2(x, at.y), ImVec2(x + hook, at.y), ink().text, 1.5f * s);
        list->AddLine(ImVec2(x, at.y + 2.0f * lineHeight), ImVec2(x + hook, at.y + 2.0f * lineHeight), ink().text,
                      1.5f * s);
    }
    for (int r = 0; r < 2; ++r)
        text(canvas, fonts.mono, size, ImVec2(x0 + 8.0f * s, at.y + static_cast<float>(r) * lineHeight + 1.0f * s),
             ink().text, rows[r]);
}

void drawRotation2D(const FrameDescription& frame, const UiFonts& fonts, float s, const LessonSpace& space) {
    const Rotation2DLesson& lesson = frame.lesson.rotation2d;
    const Plane plane = planeOf(frame.lesson.area, frame.lesson.rotation2d.vector, fonts, s);
    if (!plane.fits) return;
    Canvas canvas = space.canvas(OverlayArea::EulerView, space.firstGroup);
    ImDrawList* list = canvas.list;
    const ImVec2 c = plane.centre;
    const float r = plane.radius;
    list->AddRectFilled(ImVec2(c.x - r, c.y - r), ImVec2(c.x + r, c.y + r), IM_COL32(255, 255, 255, 10), 4.0f * s);
    draw::mark(canvas, ImVec2(c.x - r, c.y - r), ImVec2(c.x + r, c.y + r), "plane", true);
    const double step = niceStep(plane.extent, 4);
    for (double g = step; g < plane.extent; g += step) {
        const float d = static_cast<float>(g * plane.pixelsPerUnit);
        list->AddLine(ImVec2(c.x - r, c.y - d), ImVec2(c.x + r, c.y - d), ink().grid, 1.0f);
        list->AddLine(ImVec2(c.x - r, c.y + d), ImVec2(c.x + r, c.y + d), ink().grid, 1.0f);
        list->AddLine(ImVec2(c.x - d, c.y - r), ImVec2(c.x - d, c.y + r), ink().grid, 1.0f);
        list->AddLine(ImVec2(c.x + d, c.y - r), ImVec2(c.x + d, c.y + r), ink().grid, 1.0f);
    }
    const ImU32 xColor = imColor(axisColor(Axis::X));
    const ImU32 yColor = imColor(axisColor(Axis::Y));
    arrow(list, ImVec2(c.x - r, c.y), ImVec2(c.x + r, c.y), xColor, 2.0f * s, 10.0f * s);
    arrow(list, ImVec2(c.x, c.y + r), ImVec2(c.x, c.y - r), yColor, 2.0f * s, 10.0f * s);
    // The plane's letters, each at the first of its spots that is inside
    // the square and clear of the letters placed before it.
    const float size = kBodyFontPixels * s;
    std::vector<std::pair<ImVec2, ImVec2>> placed;
    const auto place = [&](const char* what, ImU32 color, std::initializer_list<ImVec2> spots) {
        const ImVec2 extent = textSize(fonts.body, size, what);
        for (const ImVec2& at : spots) {
            const ImVec2 end(at.x + extent.x, at.y + extent.y);
            if (at.x < c.x - r || at.y < c.y - r || end.x > c.x + r || end.y > c.y + r) continue;
            const bool clear = std::none_of(placed.begin(), placed.end(), [&](const auto& box) {
                return at.x < box.second.x && box.first.x < end.x && at.y < box.second.y && box.first.y < end.y;
            });
            if (!clear) continue;
            placed.emplace_back(at, end);
            text(canvas, fonts.body, size, at, color, what);
            return;
        }
    };
    place("x", xColor,
          {ImVec2(c.x + r - 1.2f * size, c.y + 4.0f * s), ImVec2(c.x + r - 1.2f * size, c.y - 4.0f * s - size)});
    place("y", yColor,
          {ImVec2(c.x + 8.0f * s, c.y - r + 2.0f * s), ImVec2(c.x - 8.0f * s - 0.7f * size, c.y - r + 2.0f * s)});

    // The circle the tip stays on: a rotation keeps the length.
    const float length = static_cast<float>(glm::length(lesson.vector) * plane.pixelsPerUnit);
    list->AddCircle(c, length, IM_COL32(255, 255, 255, 50), 96, 1.0f * s);

    // θ as an arc from v to R·v.
    const double from = std::atan2(lesson.vector.y, lesson.vector.x);
    const double theta = degToRad(lesson.angleDeg);
    const float arcRadius = std::max(18.0f * s, 0.32f * length);
    const int segments = std::max(8, static_cast<int>(std::abs(theta) / kPi * 48.0));
    // Screen y points down: angle a on the plane is −a on the screen.
    list->PathArcTo(c, arcRadius, static_cast<float>(-from), static_cast<float>(-(from + theta)), segments);
    list->PathStroke(kArc, 0, 2.5f * s);

    const ImVec2 tipV = onPlane(plane, lesson.vector);
    const ImVec2 tipR = onPlane(plane, lesson.rotated);
    arrow(list, c, tipV, kVector, 3.0f * s, 13.0f * s);
    arrow(list, c, tipR, kRotated, 3.5f * s, 14.0f * s);
    list->AddCircle(tipR, 7.0f * s, kRotated, 24, 1.5f * s);  // the handle a drag turns
    // A tip's label beyond the tip, else to either side of it.
    const auto tipLabel = [&](ImVec2 tip, const glm::dvec2& direction, ImU32 color, const char* what) {
        const ImVec2 extent = textSize(fonts.body, size, what);
        const glm::dvec2 d = glm::length(direction) > 0.0 ? glm::normalize(direction) : glm::dvec2(1.0, 0.0);
        const auto spot = [&](double ux, double uy, float reach) {
            ImVec2 at(tip.x + static_cast<float>(ux) * reach, tip.y - static_cast<float>(uy) * reach);
            if (ux < 0.0) at.x -= extent.x;
            if (std::abs(ux) < 0.3) at.x -= 0.5f * extent.x;
            at.y -= 0.5f * extent.y + static_cast<float>(uy) * 0.5f * extent.y;
            return at;
        };
        const float reach = 14.0f * s;
        place(what, color,
              {spot(d.x, d.y, reach), spot(-d.y, d.x, reach), spot(d.y, -d.x, reach), spot(d.x, d.y, 3.0f * reach),
               spot(-d.x, -d.y, reach)});
    };
    tipLabel(tipV, lesson.vector, kVector, "v");
    tipLabel(tipR, lesson.rotated, kRotated, "R·v");
    // Only the letter fits between the two arrows; the value is in the readout.
    const double middle = from + 0.5 * theta;
    const ImVec2 thetaSize = textSize(fonts.body, size, "θ");
    const auto onArc = [&](float radius) {
        ImVec2 at(c.x + radius * static_cast<float>(std::cos(middle)),
                  c.y - radius * static_cast<float>(std::sin(middle)));
        if (std::cos(middle) < 0.0) at.x -= thetaSize.x;
        at.y += std::sin(middle) < 0.0 ? 2.0f * s : -thetaSize.y;
        return at;
    };
    place("θ", kArc, {onArc(arcRadius + 6.0f * s), onArc(arcRadius + 6.0f * s + size), onArc(0.5f * arcRadius)});

    if (plane.showMatrix) drawMatrix(canvas, fonts, s, plane.matrixAt, lesson.matrix);
}

void thetaControls(const Scene& scene, float, float labelWidth, const CommandSink& act) {
    LessonState lesson = scene.lesson;
    if (draw::angleSlider("θ", "##theta", lesson.angleDeg, -180.0, 180.0, labelWidth)) act(cmd::SetLesson{lesson});
}

glm::ivec4 planePointer(const Scene& scene, const FrameLayout& layout, const UiFonts& fonts, float uiScale,
                        const CommandSink& act) {
    // The plane fills the left view (lesson_frame.cpp's adaptRotation2D).
    const Plane plane = planeOf(layout.euler, scene.lesson.vector, fonts, uiScale);
    if (!plane.fits) return glm::ivec4(0);
    const float r = plane.radius;
    ImGui::SetNextWindowPos(ImVec2(plane.centre.x - r, plane.centre.y - r));
    ImGui::SetNextWindowSize(ImVec2(2.0f * r, 2.0f * r));
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus |
                                   ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoMove;
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0.0f, 0.0f));
    ImGui::Begin("##lesson plane", nullptr, flags);
    ImGui::InvisibleButton("##plane", ImVec2(2.0f * r, 2.0f * r));
    if (ImGui::IsItemActive()) {
        const ImVec2 mouse = ImGui::GetIO().MousePos;
        const double px = (mouse.x - plane.centre.x) / plane.pixelsPerUnit;
        const double py = (plane.centre.y - mouse.y) / plane.pixelsPerUnit;
        if (px * px + py * py > 1e-12) {
            const glm::dvec2& v = scene.lesson.vector;
            const double theta = radToDeg(wrapAngleRad(std::atan2(py, px) - std::atan2(v.y, v.x)));
            // Whole tenths of a degree, as the readout shows them.
            const double rounded = std::round(theta * 10.0) / 10.0;
            if (rounded != scene.lesson.angleDeg) {
                LessonState turned = scene.lesson;
                turned.angleDeg = rounded;
                act(cmd::SetLesson{turned});
            }
        }
    }
    ImGui::End();
    ImGui::PopStyleVar();
    return {static_cast<int>(std::lround(plane.centre.x - r)), static_cast<int>(std::lround(plane.centre.y - r)),
            static_cast<int>(std::lround(2.0f * r)), static_cast<int>(std::lround(2.0f * r))};
}

}  // namespace

const LessonView& rotation2dLessonView() {
    static constexpr LessonView view{
        LessonKind::Rotation2D,
        drawRotation2D,
        thetaControls,
        planePointer,
    };
    return view;
}

}  // namespace gimbal
