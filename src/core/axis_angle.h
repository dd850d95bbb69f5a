// axis_angle.h — axis-angle and the rotation vector (Euler vector r = θ·ê).
//
// Conventions (DESIGN.md): unit axis, angle in [0, π]; at angle 0 the axis is
// (1, 0, 0). The rotation vector is angle·axis, in radians. Both directions are
// well conditioned near 0 and near π. Depends on GLM only.
#pragma once

#include "core/quaternion.h"

namespace gimbal {

struct AxisAngle {
    glm::dvec3 axis{1.0, 0.0, 0.0};
    double angleRad = 0.0;
};

AxisAngle toAxisAngle(const Quat& unitQ);
Quat quatFromAxisAngle(const AxisAngle& axisAngle);

glm::dvec3 toRotationVector(const Quat& unitQ);
Quat quatFromRotationVector(const glm::dvec3& rotationVectorRad);

}  // namespace gimbal
