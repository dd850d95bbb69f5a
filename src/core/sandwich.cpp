#include "core/sandwich.h"

#include <cassert>
#include <cmath>

namespace gimbal {

Quat pureQuat(const glm::dvec3& v) { return Quat(0.0, v.x, v.y, v.z); }

glm::dvec3 vectorPart(const Quat& q) { return {q.x, q.y, q.z}; }

SandwichSteps sandwichSteps(const glm::dvec3& unitAxis, double angleRad, double scale, const glm::dvec3& p) {
    assert(std::isfinite(scale) && scale > 0.0);
    SandwichSteps out;
    out.q = scale * quatFromAxisAngle(unitAxis, angleRad);
    out.norm = norm(out.q);
    out.inverse = inverse(out.q);
    out.conjugate = conjugate(out.q);
    out.p = pureQuat(p);
    out.left = hamilton(out.q, out.p);
    out.rotated = hamilton(out.left, out.inverse);
    out.conjugated = hamilton(out.left, out.conjugate);
    return out;
}

}  // namespace gimbal
