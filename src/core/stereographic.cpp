#include "core/stereographic.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "core/interpolation.h"

namespace gimbal {

namespace {

// (w, x, y, z) by index: GLM stores x, y, z, w, so q[0] is x.
double component(const Quat& q, int index) { return index == 0 ? q.w : q[index - 1]; }

void setComponent(Quat& q, int index, double value) {
    if (index == 0)
        q.w = value;
    else
        q[index - 1] = value;
}

}  // namespace

int poleComponent(SpherePole pole) {
    switch (pole) {
        case SpherePole::MinusOne: return 0;
        case SpherePole::MinusI: return 1;
        case SpherePole::MinusJ: return 2;
        case SpherePole::MinusK: return 3;
    }
    return 0;
}

Quat poleQuat(SpherePole pole) {
    Quat q(0.0, 0.0, 0.0, 0.0);
    setComponent(q, poleComponent(pole), -1.0);
    return q;
}

std::array<int, 3> projectedComponents(SpherePole pole) {
    const int skipped = poleComponent(pole);
    std::array<int, 3> out{};
    std::size_t n = 0;
    for (int c = 0; c < 4; ++c)
        if (c != skipped) out[n++] = c;
    return out;
}

std::optional<glm::dvec3> stereographic(const Quat& q, SpherePole pole) {
    const double denominator = 1.0 + component(q, poleComponent(pole));
    if (!(denominator > 0.0)) return std::nullopt;
    const std::array<int, 3> kept = projectedComponents(pole);
    return glm::dvec3(component(q, kept[0]), component(q, kept[1]), component(q, kept[2])) / denominator;
}

Quat inverseStereographic(const glm::dvec3& p, SpherePole pole) {
    const double squared = glm::dot(p, p);
    const double scale = 1.0 / (1.0 + squared);
    Quat q(0.0, 0.0, 0.0, 0.0);
    setComponent(q, poleComponent(pole), (1.0 - squared) * scale);
    const std::array<int, 3> kept = projectedComponents(pole);
    for (int k = 0; k < 3; ++k) setComponent(q, kept[static_cast<std::size_t>(k)], 2.0 * p[k] * scale);
    return q;
}

std::vector<Quat> greatArc(const Quat& q0, const Quat& q1, double maxStepRad) {
    assert(maxStepRad > 0.0);
    // ‖q1 − q0‖ = 2 sin(Ω/2) for unit 4-vectors at angle Ω: well conditioned
    // for nearly equal ends, where acos(q0·q1) is not.
    const Quat chord = q1 - q0;
    const double angle = 2.0 * std::asin(std::clamp(0.5 * std::sqrt(glm::dot(chord, chord)), 0.0, 1.0));
    const int pieces = std::max(1, static_cast<int>(std::ceil(angle / maxStepRad)));
    std::vector<Quat> points;
    points.reserve(static_cast<std::size_t>(pieces) + 1);
    if (glm::dot(q0, q1) >= 0.0) {
        // Within a quarter turn of S³ the shorter arc is the arc itself.
        for (int k = 0; k <= pieces; ++k) points.push_back(slerp(q0, q1, static_cast<double>(k) / pieces));
        return points;
    }
    // Beyond it, SLERP would turn back towards −q1: the arc is taken in two
    // halves through its middle, each within a quarter turn.
    const Quat sum = q0 + q1;
    const double sumLength = std::sqrt(glm::dot(sum, sum));
    if (sumLength < 1e-12) return {q0, q1};
    const Quat middle = sum / sumLength;
    const int half = (pieces + 1) / 2;
    for (int k = 0; k <= half; ++k) points.push_back(slerp(q0, middle, static_cast<double>(k) / half));
    for (int k = 1; k <= half; ++k) points.push_back(slerp(middle, q1, static_cast<double>(k) / half));
    return points;
}

Quat spherePathAt(SpherePath path, const EulerSeq& sequence, const glm::dvec3& aRad, const glm::dvec3& bRad, double t) {
    const Quat a = eulerToQuat(sequence, aRad);
    const Quat b = eulerToQuat(sequence, bRad);
    switch (path) {
        case SpherePath::EulerLerp: return eulerToQuat(sequence, eulerLerp(aRad, bRad, t));
        case SpherePath::QuatLerp: return quatLerp(a, b, t);
        case SpherePath::Nlerp: return nlerp(a, b, t);
        case SpherePath::Slerp: return slerp(a, b, t);
    }
    return a;
}

std::vector<Quat> sampleSpherePath(SpherePath path, const EulerSeq& sequence, const glm::dvec3& aRad,
                                   const glm::dvec3& bRad, int count) {
    count = std::max(count, 2);
    std::vector<Quat> samples;
    samples.reserve(static_cast<std::size_t>(count));
    for (int k = 0; k < count; ++k)
        samples.push_back(spherePathAt(path, sequence, aRad, bRad, static_cast<double>(k) / (count - 1)));
    return samples;
}

}  // namespace gimbal
