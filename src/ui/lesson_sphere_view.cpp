// The picture and controls of the quaternion-on-S³ lesson
// (scene/lesson_sphere.cpp): the ball S³ is projected into, seen with the
// views' camera (the ball's x, y, z along the world's, so a drag that
// orbits the views turns it too), with the unit sphere, the three axes,
// the turn's circle, the paths in four line styles, the trail, q and −q;
// a legend beside it; and θ's slider for a turn. See lesson_view.h.
#include "ui/lesson_view.h"

#include "ui/im_color.h"
#include "ui/lesson_draw.h"
#include "ui/line_style.h"

#include <imgui.h>

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <string>
#include <vector>

#include "core/angles.h"

namespace gimbal {

namespace {
// Its own namespace: the unity build puts this file beside the overlay's,
// whose anonymous namespace has a Box and a project() too.
namespace ball {

using draw::Canvas;
using draw::gap;
using draw::margin;
using draw::text;
using draw::textSize;

// Ball units from the centre to the square's edge: the unit sphere, the
// axes a little beyond it, room for their letters; a turn's circle, on the
// unit sphere, leaves room for the angles written outside it. What lies
// further out is cut off at kClipRadius.
constexpr double kExtent = 1.22;
constexpr double kTurnExtent = 1.5;
constexpr double kAxisLength = 1.1;
constexpr double kClipRadius = 1.17;
// Dashes of the curves and of the legend's samples, pixels at UI scale 1.
constexpr float kDash = 7.0f;
constexpr float kSphereLegendLineWidth = 3.0f * kDash;

struct Box {
    ImVec2 min;
    ImVec2 max;
    float width() const { return max.x - min.x; }
    float height() const { return max.y - min.y; }
};

bool overlap(const Box& a, const Box& b) {
    return a.min.x < b.max.x && b.min.x < a.max.x && a.min.y < b.max.y && b.min.y < a.max.y;
}

// A mark's colour as a line or text on the picture's ground: darker on the
// light theme's pale one (as the overlay's labels).
ImU32 lineInk(const glm::vec4& color, float alpha = 1.0f) {
    const bool light = UiContext::current() != nullptr && UiContext::current()->theme() == Theme::Light;
    return imColor(light ? glm::vec4(glm::vec3(color) * 0.62f, color.a) : color, alpha);
}

struct CurveStyle {
    glm::vec4 color{1.0f};
    LineStyle style = LineStyle::Solid;
    float thickness = 2.5f;  // at UI scale 1
    const char* name = "";  // in the legend
};

CurveStyle styleOf(SphereCurveKind kind, const SphereLesson& sphere, Palette palette) {
    const PaletteColors& colors = paletteColors(palette);
    const glm::vec4 trail(0.93f, 0.94f, 0.96f, 1.0f);
    switch (kind) {
        case SphereCurveKind::EulerLerp: return {colors.eulerTrail, kEulerTrailStyle, 2.5f, "Euler-LERP"};
        case SphereCurveKind::QuatLerp: return {colors.lerpPath, LineStyle::DashDot, 2.5f, "LERP"};
        case SphereCurveKind::Nlerp: return {colors.nlerpPath, LineStyle::Dotted, 3.5f, "NLERP"};
        case SphereCurveKind::Slerp: return {colors.rightTrail, kRightTrailStyle, 2.5f, "SLERP"};
        case SphereCurveKind::Trail:
            return {trail, LineStyle::Solid, 3.0f, sphere.source == SphereSource::Turn ? "θ so far" : "q's trail"};
        case SphereCurveKind::Circle:
            return {trail * glm::vec4(1, 1, 1, 0.45f), LineStyle::Dashed, 1.5f, "θ 0° to 720°"};
    }
    return {};
}

// The ball's square and the scale inside it; the camera's turn.
struct Ball {
    Box square;
    ImVec2 centre;
    float unit = 1.0f;  // pixels per ball unit
    glm::mat3 toCamera{1.0f};
};

struct Projected {
    ImVec2 at;
    float depth = 0.0f;  // towards the viewer: positive
};

Projected project(const Ball& ball, const glm::dvec3& p) {
    const glm::vec3 c = ball.toCamera * glm::vec3(p);
    return {ImVec2(ball.centre.x + c.x * ball.unit, ball.centre.y - c.y * ball.unit), c.z};
}

// The legend's entries: a line sample (or a mark) and a name.
struct Entry {
    enum class Sample { Line, None } sample = Sample::Line;
    CurveStyle style;
    std::string name;
};

// The pole as the picture writes it, with a minus sign.
const char* poleText(SpherePole pole) {
    switch (pole) {
        case SpherePole::MinusOne: return "from −1";
        case SpherePole::MinusI: return "from −i";
        case SpherePole::MinusJ: return "from −j";
        case SpherePole::MinusK: return "from −k";
    }
    return "";
}

// What the unit sphere is, seen from that pole: the turns by 180° (w = 0)
// from −1, the quaternions without an i part from −i, ...
const char* sphereMeaning(SpherePole pole) {
    switch (pole) {
        case SpherePole::MinusOne: return "180°";
        case SpherePole::MinusI: return "x = 0";
        case SpherePole::MinusJ: return "y = 0";
        case SpherePole::MinusK: return "z = 0";
    }
    return "";
}

std::vector<Entry> legendEntries(const SphereLesson& sphere, Palette palette) {
    std::vector<Entry> entries;
    const auto has = [&](SphereCurveKind kind) {
        return std::any_of(sphere.curves.begin(), sphere.curves.end(),
                           [&](const SphereCurve& c) { return c.kind == kind && !c.runs.empty(); });
    };
    for (SphereCurveKind kind : {SphereCurveKind::EulerLerp, SphereCurveKind::Slerp, SphereCurveKind::Nlerp,
                                 SphereCurveKind::QuatLerp, SphereCurveKind::Trail, SphereCurveKind::Circle}) {
        if (has(kind)) {
            const CurveStyle style = styleOf(kind, sphere, palette);
            entries.push_back({Entry::Sample::Line, style, style.name});
        }
    }
    // The pole the ball is projected from (what the unit sphere is, from
    // there, is written at its rim).
    entries.push_back({Entry::Sample::None, {}, poleText(sphere.pole)});
    return entries;
}

float sampleWidth(const Entry& entry, float s, float size) {
    switch (entry.sample) {
        case Entry::Sample::Line: return kSphereLegendLineWidth * s + 0.3f * size;
        case Entry::Sample::None: break;
    }
    return 0.0f;
}

// Where each entry goes in a legend `width` wide, flowing onto new lines;
// the legend's height, or a negative one when an entry is wider than that.
float layLegend(const std::vector<Entry>& entries, const UiFonts& fonts, float s, float width,
                std::vector<ImVec2>* at) {
    const float size = kBodyFontPixels * s;
    const float pad = 6.0f * s;
    const float line = size + gap(s);
    float x = pad;
    float y = pad;
    for (const Entry& entry : entries) {
        const float w = sampleWidth(entry, s, size) + textSize(fonts.body, size, entry.name).x;
        if (w > width - 2.0f * pad) return -1.0f;
        if (x > pad && x + w > width - pad) {
            x = pad;
            y += line;
        }
        if (at != nullptr) at->emplace_back(x, y);
        x += w + 0.8f * size;
    }
    return y + size + pad;
}

struct Layout {
    Box ball;  // the sphere's square
    Box box;  // the ball's plate, its labels inside: the square, or without a legend all the room it has
    Box legend;
    bool hasLegend = false;
    bool fits = false;
};

// The ball in the largest square at the bottom right of the view that
// keeps off the heading's row (the step badge is at its right) and the
// readout: beside the readout's narrow column, or below it; the legend in
// what is left at the left, between the readout and the ball or below the
// readout. The ball gives up to `mostGivenUp` of its side for the legend;
// where even that is not enough, the paths are named on the ball instead.
Layout layOut(const FrameDescription& frame, const UiFonts& fonts, float s, float textBottom,
              const std::vector<Entry>& entries, float mostGivenUp) {
    const glm::ivec4 area = frame.lesson.area;
    const float m = margin(s);
    const float g = gap(s);
    const float left = static_cast<float>(area.x) + m;
    const float right = static_cast<float>(area.x + area.z) - m;
    const float bottom = static_cast<float>(area.y + area.w) - m;
    const float headingBottom = static_cast<float>(area.y) + m + kHeadingFontPixels * s + 3.0f * s + g;
    float textRight = left;
    for (const std::string& line : frame.quat.readout)
        textRight = std::max(textRight, left + textSize(fonts.mono, kBodyFontPixels * s, line).x);
    const float below = textBottom + 2.0f * g;
    const float beside = std::min(right - (textRight + 2.0f * g), bottom - headingBottom);
    const float underneath = std::min(right - left, bottom - below);
    const float most = std::max(beside, underneath);
    Layout layout;
    if (most < 4.0f * kBodyFontPixels * s) return layout;
    layout.fits = true;
    const auto ballOf = [&](float side) { return Box{ImVec2(right - side, bottom - side), ImVec2(right, bottom)}; };
    layout.ball = ballOf(most);
    // Without a legend the ball stands in the middle of its room, and its
    // labels may use all of it.
    layout.box = beside >= underneath ? Box{ImVec2(textRight + 2.0f * g, headingBottom), ImVec2(right, bottom)}
                                      : Box{ImVec2(left, below), ImVec2(right, bottom)};
    const float middle = 0.5f * (layout.box.min.x + layout.box.max.x);
    layout.ball = Box{ImVec2(middle - 0.5f * most, bottom - most), ImVec2(middle + 0.5f * most, bottom)};
    for (float side = most; side >= (1.0f - mostGivenUp) * most; side *= 0.97f) {
        const Box ball = ballOf(side);
        // Where the legend may go: beside the readout (when the ball is
        // too), or below it; each left of the ball.
        std::vector<Box> spaces;
        if (ball.min.x >= textRight + 2.0f * g)
            spaces.push_back({ImVec2(textRight + 2.0f * g, headingBottom), ImVec2(ball.min.x - 2.0f * g, bottom)});
        spaces.push_back({ImVec2(left, below), ImVec2(ball.min.x - 2.0f * g, bottom)});
        for (const Box& space : spaces) {
            if (space.width() <= 0.0f) continue;
            const float height = layLegend(entries, fonts, s, space.width(), nullptr);
            if (height <= 0.0f || height > space.height()) continue;
            layout.ball = ball;
            layout.box = ball;
            layout.legend = {ImVec2(space.min.x, bottom - height), ImVec2(space.max.x, bottom)};
            layout.hasLegend = true;
            return layout;
        }
    }
    return layout;
}

// The pieces of a run inside the clip radius, as screen polylines.
std::vector<std::vector<ImVec2>> visibleRuns(const Ball& ball, const std::vector<glm::dvec3>& run) {
    std::vector<std::vector<ImVec2>> out;
    std::vector<ImVec2> piece;
    for (const glm::dvec3& p : run) {
        if (glm::length(p) > kClipRadius) {
            if (piece.size() >= 2) out.push_back(piece);
            piece.clear();
            continue;
        }
        piece.push_back(project(ball, p).at);
    }
    if (piece.size() >= 2) out.push_back(piece);
    return out;
}

// The unit sphere's outline and its three coordinate circles, the far
// halves fainter: the ball's shape and how it is turned.
void drawFrameOfBall(ImDrawList* list, const Ball& ball, float s) {
    list->AddCircleFilled(ball.centre, ball.unit, IM_COL32(255, 255, 255, 12), 96);
    const auto stroke = [&](const std::vector<ImVec2>& run, bool front) {
        addStyledPolyline(list, run, ink().grid, (front ? 1.3f : 1.0f) * s,
                          front ? LineStyle::Solid : LineStyle::Dotted, kDash * s);
    };
    for (int plane = 0; plane < 3; ++plane) {
        constexpr int kSteps = 96;
        std::vector<ImVec2> run;
        bool runFront = true;
        for (int k = 0; k <= kSteps; ++k) {
            const double a = 2.0 * kPi * k / kSteps;
            glm::dvec3 p(0.0);
            p[(plane + 1) % 3] = std::cos(a);
            p[(plane + 2) % 3] = std::sin(a);
            const Projected at = project(ball, p);
            const bool front = at.depth >= 0.0f;
            if (k > 0 && front != runFront) {
                run.push_back(at.at);
                stroke(run, runFront);
                run.clear();
            }
            if (run.empty()) runFront = front;
            run.push_back(at.at);
        }
        stroke(run, runFront);
    }
    list->AddCircle(ball.centre, ball.unit, lineInk(glm::vec4(0.75f, 0.78f, 0.85f, 1.0f), 0.8f), 96, 1.5f * s);
}

// Labels at the first free spot around their points, inside the square.
class Labels {
public:
    Labels(Canvas& canvas, const UiFonts& fonts, float s, const Box& square, ImVec2 centre, float unit)
        : canvas_(canvas), fonts_(fonts), s_(s), square_(square), centre_(centre), unit_(unit) {}

    void keepClear(ImVec2 point, float radius) {
        taken_.push_back({ImVec2(point.x - radius, point.y - radius), ImVec2(point.x + radius, point.y + radius)});
    }

    // Beside the point, on the side away from the ball's centre first (so a
    // circle's labels stand outside it), further out where that is taken.
    // With its bottom-left corner at `at`, if that is free and inside.
    void placeFrom(ImVec2 at, const std::string& what, ImU32 color) {
        const ImVec2 extent = textSize(fonts_.body, kBodyFontPixels * s_, what);
        const Box box{ImVec2(at.x, at.y - extent.y), ImVec2(at.x + extent.x, at.y)};
        if (!insideSquare(box) || !free(box)) return;
        taken_.push_back(box);
        text(canvas_, fonts_.body, kBodyFontPixels * s_, box.min, color, what);
    }

    void place(ImVec2 point, const std::string& what, ImU32 color, float clearance) {
        const float size = kBodyFontPixels * s_;
        const ImVec2 extent = textSize(fonts_.body, size, what);
        std::array<std::array<int, 2>, 8> directions{};
        for (std::size_t k = 0; k < directions.size(); ++k)
            directions[k] = {draw::kLabelDirections[k][0], draw::kLabelDirections[k][1]};
        const float ox = point.x - centre_.x;
        const float oy = point.y - centre_.y;
        if (std::hypot(ox, oy) > 0.25f * unit_) {
            std::stable_sort(directions.begin(), directions.end(), [&](const auto& a, const auto& b) {
                const auto along = [&](const std::array<int, 2>& d) {
                    return (static_cast<float>(d[0]) * ox + static_cast<float>(d[1]) * oy) /
                           std::hypot(static_cast<float>(d[0]), static_cast<float>(d[1]));
                };
                return along(a) > along(b);
            });
        }
        for (float reach : {1.0f, 2.2f, 3.6f}) {
            for (const auto& d : directions) {
                const ImVec2 at = draw::besidePoint(point, extent, d[0], d[1], clearance + reach * gap(s_));
                const Box box{at, ImVec2(at.x + extent.x, at.y + extent.y)};
                if (!insideSquare(box) || !free(box)) continue;
                taken_.push_back(box);
                text(canvas_, fonts_.body, size, box.min, color, what);
                return;
            }
        }
    }

private:
    bool insideSquare(const Box& box) const {
        return box.min.x >= square_.min.x + gap(s_) && box.min.y >= square_.min.y + gap(s_) &&
               box.max.x <= square_.max.x - gap(s_) && box.max.y <= square_.max.y - gap(s_);
    }
    bool free(const Box& box) const {
        return std::none_of(taken_.begin(), taken_.end(), [&](const Box& b) { return overlap(b, box); });
    }

    Canvas& canvas_;
    const UiFonts& fonts_;
    float s_;
    Box square_;
    ImVec2 centre_;
    float unit_;
    std::vector<Box> taken_;
};

void drawLegend(Canvas canvas, const std::vector<Entry>& entries, const UiFonts& fonts, float s, const Box& box) {
    ImDrawList* list = canvas.list;
    list->AddRectFilled(box.min, box.max, ink().box, 5.0f * s);
    draw::mark(canvas, box.min, box.max, "ball legend", true);
    std::vector<ImVec2> at;
    layLegend(entries, fonts, s, box.width(), &at);
    const float size = kBodyFontPixels * s;
    for (std::size_t k = 0; k < entries.size(); ++k) {
        const Entry& entry = entries[k];
        const ImVec2 origin(box.min.x + at[k].x, box.min.y + at[k].y);
        const float middle = origin.y + 0.55f * size;
        switch (entry.sample) {
            case Entry::Sample::Line:
                addLegendLine(list, ImVec2(origin.x, middle), kSphereLegendLineWidth * s, lineInk(entry.style.color),
                              entry.style.thickness * s, entry.style.style, kDash * s);
                break;
            case Entry::Sample::None: break;
        }
        text(canvas, fonts.body, size, ImVec2(origin.x + sampleWidth(entry, s, size), origin.y), ink().dimText,
             entry.name);
    }
}

// q or −q: a disc or a ring where it lies; nothing beyond the edge, where
// the dotted line through the centre points to it (the readout says how far).
void drawQ(ImDrawList* list, Labels& labels, const Ball& ball, const std::optional<glm::dvec3>& at, bool filled,
           const char* name, float s) {
    if (!at) return;
    const float radius = 6.5f * s;
    if (glm::length(*at) <= kClipRadius) {
        const ImVec2 point = project(ball, *at).at;
        if (filled) {
            list->AddCircleFilled(point, radius, ink().text, 24);
            list->AddCircle(point, radius, ink().shadow, 24, 1.0f * s);
        } else {
            list->AddCircle(point, radius, ink().shadow, 24, 4.0f * s);
            list->AddCircle(point, radius, ink().text, 24, 2.2f * s);
        }
        labels.keepClear(point, radius);
        labels.place(point, name, ink().text, radius);
        return;
    }
}

void drawSphere(const FrameDescription& frame, const UiFonts& fonts, float s, const LessonSpace& space) {
    const SphereLesson& sphere = frame.lesson.sphere;
    const std::vector<Entry> entries = legendEntries(sphere, frame.palette);
    // The paths' line styles are worth a fifth of the ball; a turn's two
    // curves explain themselves.
    const bool paths = sphere.source == SphereSource::RightView;
    const Layout layout = layOut(frame, fonts, s, space.quatTop, entries, paths ? 0.2f : 0.0f);
    if (!layout.fits) return;
    Canvas canvas = space.canvas(OverlayArea::QuatView, space.firstGroup);
    ImDrawList* list = canvas.list;
    Ball ball;
    ball.square = layout.ball;
    ball.centre =
        ImVec2(0.5f * (layout.ball.min.x + layout.ball.max.x), 0.5f * (layout.ball.min.y + layout.ball.max.y));
    ball.unit =
        0.5f * layout.ball.width() / static_cast<float>(sphere.source == SphereSource::Turn ? kTurnExtent : kExtent);
    ball.toCamera = glm::mat3(frame.quat.view);
    list->AddRectFilled(layout.box.min, layout.box.max, ink().box, 5.0f * s);
    draw::mark(canvas, layout.box.min, layout.box.max, "q ball", true);
    if (layout.hasLegend) {
        Canvas legend = canvas;
        legend.group = space.firstGroup + 1;
        drawLegend(legend, entries, fonts, s, layout.legend);
    }
    drawFrameOfBall(list, ball, s);

    Labels labels(canvas, fonts, s, layout.box, ball.centre, ball.unit);
    // The axes through the centre, in the world axes' colours (they are
    // drawn along them), named by the components they are.
    for (int axis = 0; axis < 3; ++axis) {
        glm::dvec3 end(0.0);
        end[axis] = kAxisLength;
        const ImU32 color = lineInk(axisColor(static_cast<Axis>(axis)));
        list->AddLine(project(ball, -end).at, project(ball, end).at, lineInk(axisColor(static_cast<Axis>(axis)), 0.6f),
                      1.5f * s);
        draw::arrow(list, project(ball, end * 0.9).at, project(ball, end).at, color, 1.5f * s, 7.0f * s);
    }

    // q and −q on one line through the centre: −q is q inverted in the unit
    // sphere and mirrored.
    if (sphere.hasQ && sphere.at && sphere.antipodeAt) {
        const auto clipped = [](const glm::dvec3& p) {
            const double r = glm::length(p);
            return r > kClipRadius ? p * (kClipRadius / r) : p;
        };
        addStyledPolyline(list, {project(ball, clipped(*sphere.at)).at, project(ball, clipped(*sphere.antipodeAt)).at},
                          ink().grid, 1.5f * s, LineStyle::Dotted, kDash * s);
    }
    // The turn's circle first, the paths over it, the trail on top.
    for (SphereCurveKind kind : {SphereCurveKind::Circle, SphereCurveKind::QuatLerp, SphereCurveKind::EulerLerp,
                                 SphereCurveKind::Slerp, SphereCurveKind::Nlerp, SphereCurveKind::Trail}) {
        const CurveStyle style = styleOf(kind, sphere, frame.palette);
        for (const SphereCurve& curve : sphere.curves) {
            if (curve.kind != kind) continue;
            for (const std::vector<glm::dvec3>& run : curve.runs)
                for (const std::vector<ImVec2>& piece : visibleRuns(ball, run))
                    addStyledPolyline(list, piece, lineInk(style.color), style.thickness * s, style.style, kDash * s);
        }
    }
    // The marks: keyframes as squares, the lock as a ring, the paths' points
    // at t as discs in their colours, 1 and the turn's angles as small dots.
    const ImU32 lockColor = lineInk(paletteColors(frame.palette).lostDirection);
    for (const SphereMark& mark : sphere.marks) {
        if (glm::length(mark.at) > kClipRadius) continue;
        const ImVec2 p = project(ball, mark.at).at;
        float radius = 3.5f * s;
        switch (mark.kind) {
            case SphereMarkKind::Keyframe:
                radius = 4.5f * s;
                list->AddRectFilled(ImVec2(p.x - radius - s, p.y - radius - s),
                                    ImVec2(p.x + radius + s, p.y + radius + s), ink().shadow);
                list->AddRectFilled(ImVec2(p.x - radius, p.y - radius), ImVec2(p.x + radius, p.y + radius), ink().text);
                break;
            case SphereMarkKind::AtT:
                radius = 5.0f * s;
                list->AddCircleFilled(p, radius + 1.0f * s, ink().shadow, 16);
                list->AddCircleFilled(p, radius, lineInk(styleOf(mark.curve, sphere, frame.palette).color), 16);
                break;
            case SphereMarkKind::Lock:
                radius = 7.0f * s;
                list->AddCircle(p, radius, ink().shadow, 20, 4.0f * s);
                list->AddCircle(p, radius, lockColor, 20, 2.5f * s);
                break;
            case SphereMarkKind::Unit:
                list->AddCircleFilled(p, radius + 1.0f * s, ink().shadow, 16);
                list->AddCircleFilled(p, radius, ink().dimText, 16);
                break;
        }
        labels.keepClear(p, radius);
    }
    drawQ(list, labels, ball, sphere.antipodeAt, false, "−q", s);
    drawQ(list, labels, ball, sphere.at, true, "q", s);
    for (const SphereMark& mark : sphere.marks) {
        if (mark.label.empty() || glm::length(mark.at) > kClipRadius) continue;
        labels.place(project(ball, mark.at).at, mark.label,
                     mark.kind == SphereMarkKind::Lock ? lockColor : ink().dimText,
                     (mark.kind == SphereMarkKind::Lock ? 7.0f : 4.5f) * s);
    }
    for (int axis = 0; axis < 3; ++axis) {
        glm::dvec3 end(0.0);
        end[axis] = kAxisLength;
        labels.place(project(ball, end).at, sphere.axisNames[static_cast<std::size_t>(axis)],
                     lineInk(axisColor(static_cast<Axis>(axis))), 0.0f);
    }
    // Without the legend each path is named on itself, in its colour, a
    // third of the way along (NLERP two thirds: it shares SLERP's arc).
    if (!layout.hasLegend) {
        for (const SphereCurve& curve : sphere.curves) {
            if (curve.kind == SphereCurveKind::Trail || curve.kind == SphereCurveKind::Circle) continue;
            for (const std::vector<glm::dvec3>& run : curve.runs) {
                const double along = curve.kind == SphereCurveKind::Nlerp ? 0.67 : 0.33;
                const glm::dvec3& p = run[static_cast<std::size_t>(along * static_cast<double>(run.size() - 1))];
                if (glm::length(p) > kClipRadius) continue;
                const CurveStyle style = styleOf(curve.kind, sphere, frame.palette);
                labels.place(project(ball, p).at, style.name, lineInk(style.color), 2.0f * s);
                break;
            }
        }
    }
    // Without the legend the pole goes in the square's corner, if free.
    if (!layout.hasLegend)
        labels.placeFrom(ImVec2(layout.box.min.x + 2.0f * gap(s), layout.box.max.y - 2.0f * gap(s)),
                         poleText(sphere.pole), ink().dimText);
    // What the unit sphere is, at its rim, last: where there is room.
    labels.place(ImVec2(ball.centre.x - 0.71f * ball.unit, ball.centre.y - 0.71f * ball.unit),
                 sphereMeaning(sphere.pole), ink().dimText, 2.0f * s);
}

void sphereControls(const Scene& scene, float, float labelWidth, const CommandSink& act) {
    if (scene.lesson.sphereSource != SphereSource::Turn || !draw::roomForRow()) return;
    LessonState lesson = scene.lesson;
    if (draw::angleSlider("θ", "##turn", lesson.angleDeg, 0.0, 720.0, labelWidth)) act(cmd::SetLesson{lesson});
}

}  // namespace ball
}  // namespace

const LessonView& sphereLessonView() {
    static constexpr LessonView view{LessonKind::QuaternionSphere, ball::drawSphere, ball::sphereControls, nullptr};
    return view;
}

}  // namespace gimbal
