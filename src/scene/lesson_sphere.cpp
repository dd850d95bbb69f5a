// The tour's quaternion-on-S³ lesson (LessonKind::QuaternionSphere): the
// ball's q and −q, where q has been, the turn's great circle, and the four
// paths between the keyframes, each projected from the lesson's pole
// (core/stereographic.h). See lesson_frame.h.
#include "scene/lesson_frame.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"
#include "core/stereographic.h"
#include "io/messages.h"
#include "scene/frame.h"

namespace gimbal {

namespace {
// Its own namespace: the unity build puts this file beside frame.cpp, whose
// anonymous namespace has its own clean().
namespace sphere {

// The trail's and the turn's arcs, sampled this finely on S³: far below a
// pixel's bend at the ball's size, and a step across the pole lands beyond
// kSphereFarRadius on both sides (a point 1° from the pole lies at
// tan(89.5°) ≈ 115), so the cut there is never joined across the ball.
constexpr double kArcStepRad = degToRad(1.0);
// Samples of each path; Euler-LERP gets more when its angles travel far.
constexpr int kPathSamples = 97;
constexpr int kMaxPathSamples = 2049;
// A turn's swept arc is at most this long: beyond it, it covers its circle.
constexpr double kMaxSweepDeg = 720.0;

bool turning(const LessonState& lesson) { return lesson.sphereSource == SphereSource::Turn; }

// (cos θ/2, sin θ/2·u), with its sign: θ and θ + 360° give −q.
Quat turnQuat(const LessonState& lesson) {
    return quatFromAxisAngle(unitVector(lesson.sphereAxis), degToRad(lesson.angleDeg));
}

std::optional<SpherePath> spherePathOf(PathInterpolation interpolation) {
    switch (interpolation) {
        case PathInterpolation::Slerp: return SpherePath::Slerp;
        case PathInterpolation::Nlerp: return SpherePath::Nlerp;
        case PathInterpolation::QuatLerp: return SpherePath::QuatLerp;
        case PathInterpolation::MatrixLerp: break;
    }
    return std::nullopt;
}

SphereCurveKind curveOf(SpherePath path) {
    switch (path) {
        case SpherePath::EulerLerp: return SphereCurveKind::EulerLerp;
        case SpherePath::QuatLerp: return SphereCurveKind::QuatLerp;
        case SpherePath::Nlerp: return SphereCurveKind::Nlerp;
        case SpherePath::Slerp: return SphereCurveKind::Slerp;
    }
    return SphereCurveKind::Trail;
}

std::optional<glm::dvec3> near(const Quat& q, SpherePole pole) {
    const std::optional<glm::dvec3> p = stereographic(q, pole);
    if (!p || glm::length(*p) > kSphereFarRadius) return std::nullopt;
    return p;
}

// The 4-vectors' images, cut into runs where they run out of reach.
SphereCurve curveThrough(SphereCurveKind kind, const std::vector<Quat>& points, SpherePole pole) {
    SphereCurve curve{kind, {}};
    std::vector<glm::dvec3> run;
    const auto finish = [&] {
        if (run.size() >= 2) curve.runs.push_back(run);
        run.clear();
    };
    for (const Quat& q : points) {
        if (const auto p = near(q, pole))
            run.push_back(*p);
        else
            finish();
    }
    finish();
    return curve;
}

void addMark(SphereLesson& out, const Quat& q, SphereMarkKind kind, const std::string& label,
             SphereCurveKind curve = SphereCurveKind::Trail) {
    if (const auto p = near(q, out.pole)) out.marks.push_back({*p, kind, label, curve});
}

// The turns from θ0 to θ1 about the lesson's axis, every kArcStepRad of S³.
std::vector<Quat> turnArc(const LessonState& lesson, double fromDeg, double toDeg) {
    const glm::dvec3 axis = unitVector(lesson.sphereAxis);
    const int steps = std::max(1, static_cast<int>(std::ceil(degToRad(std::abs(toDeg - fromDeg)) / 2.0 / kArcStepRad)));
    std::vector<Quat> points;
    for (int k = 0; k <= steps; ++k)
        points.push_back(quatFromAxisAngle(axis, degToRad(fromDeg + (toDeg - fromDeg) * k / steps)));
    return points;
}

void describeTurn(const LessonState& lesson, SphereLesson& out) {
    out.curves.push_back(curveThrough(SphereCurveKind::Circle, turnArc(lesson, 0.0, kMaxSweepDeg), out.pole));
    const double to = lesson.angleDeg;
    const double from = to - std::clamp(to, -kMaxSweepDeg, kMaxSweepDeg);
    out.curves.push_back(curveThrough(SphereCurveKind::Trail, turnArc(lesson, from, to), out.pole));
    const glm::dvec3 axis = unitVector(lesson.sphereAxis);
    // The circle by θ: the sword is home at 0° and 360°, q only at 0° and 720°.
    for (const auto& [deg, label] :
         {std::pair{0.0, "0°, 720°"}, std::pair{180.0, "180°"}, std::pair{360.0, "360°"}, std::pair{540.0, "540°"}})
        addMark(out, quatFromAxisAngle(axis, degToRad(deg)), SphereMarkKind::Unit, label);
}

// Where the left view's Euler-LERP crosses a lock of its middle angle: β at
// ±90° (+ 180°·k) for Tait–Bryan sequences, 0° (+ 180°·k) for proper ones.
std::vector<std::pair<double, double>> lockCrossings(const Scene& scene) {
    const double a = scene.path.keyADeg.y;
    const double b = scene.path.keyBDeg.y;
    std::vector<std::pair<double, double>> crossings;  // (t, β)
    if (a == b) return crossings;
    const double offset = scene.sequence.isProper() ? 0.0 : 90.0;
    const double first = std::ceil((std::min(a, b) - offset) / 180.0);
    for (double k = first; offset + 180.0 * k <= std::max(a, b) && crossings.size() < 4; ++k) {
        const double beta = offset + 180.0 * k;
        crossings.emplace_back((beta - a) / (b - a), beta);
    }
    return crossings;
}

void describePaths(const Scene& scene, SphereLesson& out) {
    const glm::dvec3 a = degToRad(scene.path.keyADeg);
    const glm::dvec3 b = degToRad(scene.path.keyBDeg);
    // Each angle's change moves q by half of it at most: about 1° of S³ a sample.
    const glm::dvec3 change = glm::abs(scene.path.keyBDeg - scene.path.keyADeg);
    const int eulerSamples = std::clamp(static_cast<int>(std::ceil(0.5 * (change.x + change.y + change.z))) + 1,
                                        kPathSamples, kMaxPathSamples);
    for (SpherePath path : kSpherePaths) {
        const int count = path == SpherePath::EulerLerp ? eulerSamples : kPathSamples;
        out.curves.push_back(
            curveThrough(curveOf(path), sampleSpherePath(path, scene.sequence, a, b, count), out.pole));
        // Each path's point at t, a dot in its colour.
        addMark(out, spherePathAt(path, scene.sequence, a, b, scene.path.t), SphereMarkKind::AtT, "", curveOf(path));
    }
    const Quat qa = eulerToQuat(scene.sequence, a);
    const Quat qb = eulerToQuat(scene.sequence, b);
    addMark(out, qa, SphereMarkKind::Keyframe, "A");
    addMark(out, qb, SphereMarkKind::Keyframe, "B");
    // The shorter arc ends at −qB when qB lies more than a quarter turn of S³ away.
    if (glm::dot(qa, qb) < 0.0) addMark(out, -qb, SphereMarkKind::Keyframe, "−B");
    for (const auto& [t, beta] : lockCrossings(scene)) {
        const Quat at = spherePathAt(SpherePath::EulerLerp, scene.sequence, a, b, t);
        addMark(out, at, SphereMarkKind::Lock, formatted("β = %.0f°", beta));
    }
}

// Where the right view's q has been (the kept trail, then q now), each step
// along its great arc as the 4-vectors lie: a slider's turn by δ moves q
// along exactly that arc (q_axis(φ)·q for φ from 0 to δ).
void describeTrail(const Scene& scene, SphereLesson& out) {
    std::vector<Quat> steps = scene.lesson.sphereTrail;
    if (steps.empty()) return;
    if (steps.back() != scene.quatState) steps.push_back(scene.quatState);
    std::vector<Quat> points{steps.front()};
    for (std::size_t k = 1; k < steps.size(); ++k) {
        const std::vector<Quat> arc = greatArc(steps[k - 1], steps[k], kArcStepRad);
        points.insert(points.end(), arc.begin() + 1, arc.end());
    }
    out.curves.push_back(curveThrough(SphereCurveKind::Trail, points, out.pole));
}

// The q the ball shows: the turn's, the path's at t, or the composed one.
std::optional<Quat> ballQuat(const Scene& scene) {
    if (turning(scene.lesson)) return turnQuat(scene.lesson);
    if (!scene.path.enabled) return scene.quatState;
    const std::optional<SpherePath> path = spherePathOf(scene.path.interpolation);
    if (!path) return std::nullopt;
    return spherePathAt(*path, scene.sequence, degToRad(scene.path.keyADeg), degToRad(scene.path.keyBDeg),
                        scene.path.t);
}

SphereLesson sphereLesson(const Scene& scene) {
    const LessonState& lesson = scene.lesson;
    SphereLesson out;
    out.pole = lesson.spherePole;
    out.source = lesson.sphereSource;
    constexpr const char* kUnitNames[4] = {"1", "i", "j", "k"};
    const std::array<int, 3> kept = projectedComponents(out.pole);
    for (std::size_t n = 0; n < 3; ++n) out.axisNames[n] = kUnitNames[kept[n]];
    if (const std::optional<Quat> q = ballQuat(scene)) {
        out.hasQ = true;
        out.q = *q;
        out.at = stereographic(*q, out.pole);
        out.antipodeAt = stereographic(-*q, out.pole);
        const double v = std::sqrt(q->x * q->x + q->y * q->y + q->z * q->z);
        out.thetaDeg = turning(lesson) ? lesson.angleDeg : radToDeg(2.0 * std::atan2(v, q->w));
    }
    if (turning(lesson)) {
        describeTurn(lesson, out);
        return out;
    }
    if (scene.path.enabled)
        describePaths(scene, out);
    else
        describeTrail(scene, out);
    addMark(out, Quat(1, 0, 0, 0), SphereMarkKind::Unit, "1");
    return out;
}

// Rounds −0 and print noise to 0, so readouts never show "-0.000".
double clean(double value) { return std::abs(value) < 5e-4 ? 0.0 : value; }

// The right view's lines: q with its sign, its angle θ and how far its
// point lies from the centre (−q's at 1 / r, from every pole). One column
// nine characters wide, so that the ball fits beside it.
std::vector<std::string> sphereReadout(const SphereLesson& sphere) {
    if (!sphere.hasQ) return {"matrix", "LERP:", "no q"};
    const Quat& q = sphere.q;
    std::vector<std::string> lines;
    for (const auto& [name, value] :
         {std::pair{"w", q.w}, std::pair{"x", q.x}, std::pair{"y", q.y}, std::pair{"z", q.z}})
        lines.push_back(formatted("%s %7.3f", name, clean(value)));
    lines.push_back(formatted("θ %.1f°", sphere.thetaDeg));
    lines.push_back(sphere.at ? formatted("r %.3f", glm::length(*sphere.at)) : std::string("r ∞"));
    const double length = std::sqrt(glm::dot(q, q));
    if (std::abs(length - 1.0) > 5e-4) lines.push_back(formatted("‖q‖ %.3f", length));
    return lines;
}

// The right view of the step: its sword gives way to the ball.
void adaptSphere(const Scene&, FrameDescription& frame) {
    ViewDescription& view = frame.quat;
    view.items.clear();
    view.labels.clear();
    view.showAxesGizmo = false;
    view.heading = "q on S³";
    view.readout = sphereReadout(frame.lesson.sphere);
    frame.lesson.area = view.area;
}

// A turn about an axis of the sequence is that angle alone; a proper
// sequence without the axis gives the pose in XYZ.
LessonPose turnPose(const Scene& scene) {
    const LessonState& lesson = scene.lesson;
    for (int i = 0; i < 3; ++i) {
        if (scene.sequence.axis(i) != lesson.sphereAxis) continue;
        glm::dvec3 deg(0.0);
        deg[i] = lesson.angleDeg;
        return {scene.sequence, deg};
    }
    glm::dvec3 deg(0.0);
    deg[axisIndex(lesson.sphereAxis)] = lesson.angleDeg;
    return {EulerSeq(), deg};
}

}  // namespace sphere
}  // namespace

const LessonModule& sphereLessonModule() {
    static constexpr LessonModule module{
        LessonKind::QuaternionSphere,
        [](const Scene& scene, LessonDescription& out) { out.sphere = sphere::sphereLesson(scene); },
        [](const Scene& scene) { return sphere::turning(scene.lesson); },
        [](const Scene& scene) { return quatToMatrix(sphere::turnQuat(scene.lesson)); },
        sphere::turnPose,
        sphere::adaptSphere,
    };
    return module;
}

}  // namespace gimbal
