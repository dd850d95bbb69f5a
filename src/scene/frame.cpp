#include "scene/frame.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>

#include "core/angles.h"
#include "core/axis_angle.h"
#include "core/matrix.h"
#include "io/messages.h"
#include "scene/scene_json.h"
#include "scene/optimiser_frame.h"
#include "scene/path.h"

namespace gimbal {

namespace {

constexpr const char* kAngleNames[3] = {"α", "β", "γ"};

// Rounds −0.0 and tiny values to 0 so readouts never show "-0.0".
double clean(double value, double unit) { return std::abs(value) < 0.5 * unit ? 0.0 : value; }

std::string degrees(double angleDeg) { return formatted("%.1f°", clean(angleDeg, 0.1)); }

// A rotation whose third column is the unit vector n: it turns a mesh built
// around +z (a torus, a pin, an arrow) to lie around n.
glm::mat3 frameAlong(const glm::vec3& n) {
    const glm::vec3 helper = std::abs(n.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
    const glm::vec3 x = glm::normalize(glm::cross(helper, n));
    return glm::mat3(x, glm::cross(n, x), n);
}

glm::mat4 placed(const glm::mat3& rotation, const glm::vec3& offset, const glm::vec3& scale) {
    glm::mat4 m(rotation);
    m[3] = glm::vec4(offset, 1.0f);
    return glm::scale(m, scale);
}

glm::vec4 mix(const glm::vec4& a, const glm::vec4& b, float w) { return a + (b - a) * w; }

constexpr float kTrailRadius = 0.012f;

std::string axisName(Axis axis) { return std::string(1, axisLetter(axis)); }

}  // namespace

// Splits the image into the two views and, optionally, the panel strip.
// The views sit side by side unless the area above the panel is taller than
// wide; then they are stacked, so each stays near the shape of a screen.
FrameLayout layoutFrame(const FrameOptions& options) {
    assert(options.panelHeight >= 0);
    FrameLayout layout;
    layout.width = options.width;
    layout.height = options.height;
    int panelHeight = 0;
    if (options.showPanel && options.panelHeight > 0) {
        panelHeight = std::min(options.panelHeight, options.height);
    } else if (options.showPanel) {
        panelHeight =
            std::clamp(static_cast<int>(0.36f * static_cast<float>(options.height)),
                       std::min(options.height / 2, static_cast<int>(150 * options.uiScale)), options.height / 2);
    }
    const int viewHeight = options.height - panelHeight;
    if (viewHeight > options.width) {
        const int topHeight = viewHeight / 2;
        layout.euler = {0, 0, options.width, topHeight};
        layout.quat = {0, topHeight, options.width, viewHeight - topHeight};
    } else {
        const int leftWidth = options.width / 2;
        layout.euler = {0, 0, leftWidth, viewHeight};
        layout.quat = {leftWidth, 0, options.width - leftWidth, viewHeight};
    }
    layout.panel = {0, viewHeight, options.width, panelHeight};
    return layout;
}

namespace {

void setCamera(const Camera& camera, ViewDescription& view) {
    const double yaw = degToRad(camera.yawDeg);
    const double pitch = degToRad(camera.pitchDeg);
    const glm::vec3 eye(static_cast<float>(camera.distance * std::cos(pitch) * std::cos(yaw)),
                        static_cast<float>(camera.distance * std::cos(pitch) * std::sin(yaw)),
                        static_cast<float>(camera.distance * std::sin(pitch)));
    view.view = glm::lookAt(eye, glm::vec3(0.0f), glm::vec3(0.0f, 0.0f, 1.0f));
    const float width = static_cast<float>(std::max(1, view.viewport.z));
    const float height = static_cast<float>(std::max(1, view.viewport.w));
    const float aspect = width / height;
    // The field of view spans the shorter side, so the rings fit in a tall view too.
    const float tanHalf = std::tan(static_cast<float>(degToRad(camera.fovDeg)) * 0.5f);
    const float fovY = aspect >= 1.0f ? 2.0f * std::atan(tanHalf) : 2.0f * std::atan(tanHalf / aspect);
    view.projection = glm::perspective(fovY, aspect, 0.1f, 100.0f);
}

// Ring k's plane in its own frame: it contains its own axis (where its pins
// sit) and the axis of the ring it carries, as in a real gimbal. So the outer
// ring spans (A, B), the middle (B, C) and the inner (C, B × C); for a
// Tait–Bryan sequence the three are perpendicular at zero angles.
glm::vec3 ringNormal(int k, const LockAnalysis& lock) {
    const glm::vec3 a = glm::vec3(unitVector(lock.rings[0].axis));
    const glm::vec3 b = glm::vec3(unitVector(lock.rings[1].axis));
    const glm::vec3 c = glm::vec3(unitVector(lock.rings[2].axis));
    switch (k) {
        case 0: return glm::normalize(glm::cross(a, b));
        case 1: return glm::normalize(glm::cross(b, c));
        default: return b;
    }
}

void addRings(const LockAnalysis& lock, float warning, ViewDescription& view) {
    constexpr MeshKind kRings[3] = {MeshKind::RingOuter, MeshKind::RingMiddle, MeshKind::RingInner};
    constexpr float kStandLength = 0.16f;
    for (int k = 0; k < 3; ++k) {
        const GimbalRing& ring = lock.rings[static_cast<std::size_t>(k)];
        const glm::mat3 frame(ring.frame);
        glm::vec4 color = axisColor(ring.axis);
        // The outer and middle rings are the two that fall into one plane.
        if (k != 2) color = mix(color, warningColor(), warning);
        view.items.push_back(
            {kRings[k], placed(frame * frameAlong(ringNormal(k, lock)), glm::vec3(0.0f), glm::vec3(1.0f)), color});
        // Pins on the ring's own axis, from its rim out to its parent (or, for
        // the outer ring, to the fixed stand).
        const glm::vec3 axis = glm::normalize(glm::vec3(ring.axisWorld));
        const float inner = kRingRadius[k];
        const float outer = k == 0 ? kRingRadius[0] + kStandLength : kRingRadius[k - 1];
        // The outer ring's stand and the inner ring's pins are the two axes
        // that line up at the lock.
        const glm::vec4 pinColor = k != 1 ? mix(axisColor(ring.axis), warningColor(), warning) : axisColor(ring.axis);
        for (float side : {1.0f, -1.0f}) {
            view.items.push_back({MeshKind::Pin,
                                  placed(frameAlong(side * axis), side * axis * (inner - kRingTubeRadius),
                                         glm::vec3(1.0f, 1.0f, outer - inner + 2.0f * kRingTubeRadius)),
                                  pinColor});
            if (k == 0) {
                view.items.push_back({MeshKind::Sphere, placed(glm::mat3(1.0f), side * axis * outer, glm::vec3(0.06f)),
                                      glm::vec4(0.55f, 0.57f, 0.62f, 1.0f)});
            }
        }
        const glm::vec3 labelAt = axis * (kRingRadius[0] + kStandLength + 0.12f);
        if (k == 0) view.labels.push_back({labelAt, axisName(ring.axis), axisColor(ring.axis)});
    }
}

std::string lockSentence(const EulerSeq& seq, const LockAnalysis& lock, double distanceDeg, double a2Deg) {
    const std::string outer = axisName(lock.rings[0].axis);
    const std::string inner = axisName(lock.rings[2].axis);
    // The slider that drives the outer and the inner ring (reversed for extrinsic).
    const char* outerName = seq.isIntrinsic() ? kAngleNames[0] : kAngleNames[2];
    const char* innerName = seq.isIntrinsic() ? kAngleNames[2] : kAngleNames[0];
    if (lock.atLock) {
        return std::string(kAngleNames[1]) + " = " + degrees(a2Deg) + ": the inner ring's axis (" + inner +
               ") lies along the outer ring's (" + outer + ") and two rings share one plane; " + outerName + " and " +
               innerName + " now turn the sword about the same axis.";
    }
    if (distanceDeg < 15.0) {
        return std::string(kAngleNames[1]) + " is " + degrees(distanceDeg) + " from the lock: " + outerName + " and " +
               innerName + " turn the sword about nearly the same axis.";
    }
    return {};
}

void describeEulerView(const Scene& scene, const glm::dvec3& anglesDeg, ViewDescription& view) {
    const glm::dvec3 anglesRad(degToRad(anglesDeg.x), degToRad(anglesDeg.y), degToRad(anglesDeg.z));
    const LockAnalysis lock = analyseLock(scene.sequence, anglesRad);
    view.bodyRotation = lock.rings[2].frame;
    view.items.push_back({MeshKind::Body, glm::mat4(glm::mat3(view.bodyRotation)), glm::vec4(1.0f)});

    view.lockNearness = lock.nearness;
    view.lockDistanceDeg = radToDeg(std::acos(std::clamp(lock.nearness, 0.0, 1.0)));
    view.atLock = lock.atLock;
    view.showLockMeter = scene.view.showLockMeter;
    const float warning = scene.view.showLockMeter ? lockWarningWeight(view.lockDistanceDeg) : 0.0f;
    if (scene.view.showRings) addRings(lock, warning, view);

    // At (and very near) the lock: the direction no slider can turn about.
    if (scene.view.showLostDirection && view.lockDistanceDeg < 10.0) {
        const glm::vec3 lost = glm::vec3(lock.lostDirectionWorld);
        const float length = kRingRadius[0] + 0.3f;
        const glm::vec4 color(0.95f, 0.35f, 0.85f, 1.0f);
        for (float side : {1.0f, -1.0f}) {
            view.items.push_back({MeshKind::Arrow,
                                  placed(frameAlong(side * lost), glm::vec3(0.0f), glm::vec3(1.0f, 1.0f, length)),
                                  color});
        }
        view.labels.push_back({lost * (length + 0.15f), "cannot turn about this axis", color});
    }

    const std::string frameName = kEulerFrameNames.nameOf(scene.sequence.frame());
    view.heading = "Euler angles · " + scene.sequence.name() + " (" + frameName + ")";
    view.readout.push_back(std::string(kAngleNames[0]) + " " + degrees(anglesDeg.x) + "   " + kAngleNames[1] + " " +
                           degrees(anglesDeg.y) + "   " + kAngleNames[2] + " " + degrees(anglesDeg.z));
    view.lockSentence = lockSentence(scene.sequence, lock, view.lockDistanceDeg, anglesDeg.y);
}

// `composed`: the quaternion the view shows when it is the one the slider
// movements compose (not a path's or a lesson's), whose norm the view states.
void describeQuatView(const Scene& scene, const glm::dmat3& rotation, const Quat* composed, ViewDescription& view) {
    view.bodyRotation = rotation;
    view.items.push_back({MeshKind::Body, glm::mat4(glm::mat3(rotation)), glm::vec4(1.0f)});
    view.heading = "Quaternion";

    const auto exact = asRotation(rotation, 1e-6);
    if (!exact.ok()) {
        // Matrix LERP: the body is drawn as the (non-rotation) matrix says;
        // the lengths it gives the unit axes show the shrink, their angle the shear.
        const glm::dvec3 x = rotation * glm::dvec3(1.0, 0.0, 0.0);
        const glm::dvec3 y = rotation * glm::dvec3(0.0, 1.0, 0.0);
        const glm::dvec3 z = rotation * glm::dvec3(0.0, 0.0, 1.0);
        char line[160];
        std::snprintf(line, sizeof line, "not a rotation: unit x, y, z → lengths %.3f, %.3f, %.3f", glm::length(x),
                      glm::length(y), glm::length(z));
        view.readout.push_back(line);
        const double cosine = glm::dot(x, y) / std::max(glm::length(x) * glm::length(y), 1e-12);
        view.readout.push_back("x and y end " + degrees(radToDeg(std::acos(std::clamp(cosine, -1.0, 1.0)))) +
                               " apart (90° when not sheared)");
        return;
    }
    const Quat q = canonical(matrixToQuat(exact.value()));
    const AxisAngle axisAngle = toAxisAngle(q);
    char line[128];
    std::snprintf(line, sizeof line, "q = (%.3f, %.3f, %.3f, %.3f)", clean(q.w, 1e-3), clean(q.x, 1e-3),
                  clean(q.y, 1e-3), clean(q.z, 1e-3));
    std::string qLine = line;
    // A product of unit quaternions is a unit quaternion: the lecture's
    // "‖q‖ stays 1", to the digits the round-off could reach.
    if (composed != nullptr) qLine += formatted("   ‖q‖ = %.6f", norm(*composed));
    view.readout.push_back(qLine);
    const double angleDeg = radToDeg(axisAngle.angleRad);
    std::snprintf(line, sizeof line, "axis (%.2f, %.2f, %.2f)   θ %s", clean(axisAngle.axis.x, 1e-2),
                  clean(axisAngle.axis.y, 1e-2), clean(axisAngle.axis.z, 1e-2), degrees(angleDeg).c_str());
    view.readout.push_back(line);

    if (scene.view.showRotationAxis && angleDeg >= 0.5) {
        const glm::vec3 axis = glm::vec3(axisAngle.axis);
        const float length = kRingRadius[1];
        const glm::vec4 color(0.98f, 0.82f, 0.25f, 1.0f);
        view.items.push_back(
            {MeshKind::Arrow, placed(frameAlong(axis), glm::vec3(0.0f), glm::vec3(1.0f, 1.0f, length)), color});
        view.labels.push_back({axis * (length + 0.15f), "θ = " + degrees(angleDeg), color});
    }
}

void addTrails(const Scene& scene, FrameDescription& frame) {
    const std::vector<PathSample> samples = samplePath(scene, kTrailSegments + 1);
    std::vector<glm::vec3> euler;
    std::vector<glm::vec3> right;
    for (const PathSample& sample : samples) {
        euler.emplace_back(sample.eulerTip);
        right.emplace_back(sample.rightTip);
    }
    addTipTrail(euler, eulerTrailColor(), "A", "B", frame.euler);
    addTipTrail(right, rightTrailColor(), "A", "B", frame.quat);
}

}  // namespace

glm::vec4 axisColor(Axis axis) {
    switch (axis) {
        case Axis::X: return {0.93f, 0.30f, 0.27f, 1.0f};
        case Axis::Y: return {0.38f, 0.80f, 0.33f, 1.0f};
        case Axis::Z: return {0.30f, 0.52f, 0.96f, 1.0f};
    }
    return glm::vec4(1.0f);
}

glm::vec4 panelColor() { return {0.075f, 0.085f, 0.11f, 1.0f}; }

glm::vec4 warningColor() { return {1.0f, 0.62f, 0.10f, 1.0f}; }

float lockWarningWeight(double lockDistanceDeg) {
    const double w = 1.0 - std::clamp(lockDistanceDeg / 30.0, 0.0, 1.0);
    return static_cast<float>(w * w * (3.0 - 2.0 * w));  // smoothstep
}

void addTipTrail(const std::vector<glm::vec3>& points, const glm::vec4& color, const std::string& startLabel,
                 const std::string& endLabel, ViewDescription& view) {
    if (points.empty()) return;
    for (std::size_t k = 0; k + 1 < points.size(); ++k) {
        const glm::vec3 step = points[k + 1] - points[k];
        const float length = glm::length(step);
        if (length < 1e-6f) continue;
        view.items.push_back(
            {MeshKind::Trail,
             placed(frameAlong(step / length), points[k], glm::vec3(kTrailRadius, kTrailRadius, length)), color});
    }
    for (std::size_t k : {std::size_t{0}, points.size() - 1}) {
        view.items.push_back({MeshKind::Sphere, placed(glm::mat3(1.0f), points[k], glm::vec3(0.025f)), color});
        const std::string& label = k == 0 ? startLabel : endLabel;
        if (!label.empty()) view.labels.push_back({points[k] * 1.12f, label, color});
    }
    // The current point: the sword tip itself.
    const glm::vec3 tip = glm::mat3(view.bodyRotation) * glm::vec3(1.0f, 0.0f, 0.0f);
    view.items.push_back({MeshKind::Sphere, placed(glm::mat3(1.0f), tip, glm::vec3(0.04f)), glm::vec4(1.0f)});
    view.items.push_back({MeshKind::Globe, glm::mat4(1.0f), glm::vec4(0.70f, 0.76f, 0.88f, 0.10f)});
}

glm::vec4 eulerTrailColor() { return {0.36f, 0.84f, 1.0f, 1.0f}; }
glm::vec4 rightTrailColor() { return {1.0f, 0.72f, 0.30f, 1.0f}; }

glm::dmat3 eulerViewRotation(const Scene& scene) {
    if (!scene.path.enabled)
        return eulerToMatrix(scene.sequence, glm::dvec3(degToRad(scene.eulerDeg.x), degToRad(scene.eulerDeg.y),
                                                        degToRad(scene.eulerDeg.z)));
    return eulerPathRotation(scene, scene.path.t);
}

glm::dmat3 quatViewRotation(const Scene& scene) {
    if (const auto lesson = lessonQuatRotation(scene)) return *lesson;
    if (!scene.path.enabled) return quatToMatrix(scene.quatState);
    return rightPathMatrix(scene, scene.path.t);
}

FrameDescription describeFrame(const Scene& scene, const FrameOptions& options) {
    FrameDescription frame;
    frame.width = options.width;
    frame.height = options.height;
    // Bounded whatever the Scene holds (a file is checked on reading, a Scene
    // made in code is not): text costs the renderer in proportion to its length.
    if (options.showText) {
        frame.title = cutText(scene.title, kMaxSceneTitleBytes);
        frame.caption = cutText(scene.caption, kMaxSceneCaptionBytes);
    }
    frame.background = {0.105f, 0.122f, 0.160f, 1.0f};
    frame.panelBackground = panelColor();
    const FrameLayout layout = layoutFrame(options);
    frame.euler.viewport = layout.euler;
    frame.quat.viewport = layout.quat;
    frame.panel = layout.panel;
    setCamera(scene.camera, frame.euler);
    setCamera(scene.camera, frame.quat);

    if (const auto pose = lessonEulerPose(scene)) {
        // A lesson's own gimbal (the optimiser's iterate, in its problem's sequence).
        Scene posed = scene;
        posed.sequence = pose->sequence;
        describeEulerView(posed, pose->eulerDeg, frame.euler);
    } else {
        const glm::dvec3 eulerDeg = scene.path.enabled ? eulerPathDeg(scene.path, scene.path.t) : scene.eulerDeg;
        describeEulerView(scene, eulerDeg, frame.euler);
    }
    const bool composed = !scene.path.enabled && !lessonQuatRotation(scene);
    describeQuatView(scene, quatViewRotation(scene), composed ? &scene.quatState : nullptr, frame.quat);
    if (scene.path.enabled && scene.view.showTrail && scene.lesson.kind == LessonKind::None) addTrails(scene, frame);
    applyLesson(scene, frame);
    frame.euler.forms = rotationForms(scene.sequence, frame.euler.bodyRotation);
    frame.quat.forms = rotationForms(scene.sequence, frame.quat.bodyRotation);
    return frame;
}

RotationForms rotationForms(const EulerSeq& sequence, const glm::dmat3& rotation) {
    RotationForms forms;
    forms.matrix = rotation;
    const auto exact = asRotation(rotation, 1e-6);
    forms.isRotation = exact.ok();
    if (!exact.ok()) return forms;
    forms.q = canonical(matrixToQuat(exact.value()));
    forms.axisAngle = toAxisAngle(forms.q);
    forms.rotationVector = toRotationVector(forms.q);
    forms.euler = matrixToEuler(sequence, exact.value());
    return forms;
}

}  // namespace gimbal
