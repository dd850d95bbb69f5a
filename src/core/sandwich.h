// sandwich.h — the lecture's rotation by q·p·q⁻¹, one Hamilton product at a
// time, for a q that need not be a unit quaternion.
//
// Conventions (DESIGN.md): quaternions (w, x, y, z), Hamilton product, a
// vector v as the pure quaternion p = (0, v), q⁻¹ = (w, −v)/‖q‖², q* = (w, −v).
// - q = s·(cos θ/2, sin θ/2·u) for a unit axis u, an angle θ and a scale s > 0,
//   so ‖q‖ = s.
// - q·p = (−v_q·p, w_q·p + v_q × p) is not pure when p has a part along u: its
//   w part is −s·sin θ/2·(u·p). Its vector part is the part of p ⟂ u turned by
//   θ/2 about u, plus the part along u times cos θ/2, both times s.
// - q·p·q⁻¹ is pure again: p turned by θ about u, whatever s (the scales cancel).
// - q·p·q* = ‖q‖²·q·p·q⁻¹: with the conjugate instead of the inverse a
//   non-unit q also scales the vector by s².
// Depends on GLM only (through core/quaternion.h).
#pragma once

#include "core/quaternion.h"

#include <glm/vec3.hpp>

namespace gimbal {

// (0, v): a vector as a pure quaternion.
Quat pureQuat(const glm::dvec3& v);
glm::dvec3 vectorPart(const Quat& q);

// Every step of the sandwich of p by q, each a Hamilton product of the steps before.
struct SandwichSteps {
    Quat q{1, 0, 0, 0};
    double norm = 1.0;  // ‖q‖
    Quat inverse{1, 0, 0, 0};  // (w, −v) / ‖q‖²
    Quat conjugate{1, 0, 0, 0};  // (w, −v)
    Quat p{0, 1, 0, 0};  // (0, p)
    Quat left{0, 1, 0, 0};  // q·p: w part −v_q·p, not pure
    Quat rotated{0, 1, 0, 0};  // q·p·q⁻¹: pure, p turned by θ
    Quat conjugated{0, 1, 0, 0};  // q·p·q*: pure, ‖q‖² times q·p·q⁻¹
};

// The steps for q = scale·(cos θ/2, sin θ/2·u). Preconditions: unitAxis has
// length 1, scale is finite and > 0.
SandwichSteps sandwichSteps(const glm::dvec3& unitAxis, double angleRad, double scale, const glm::dvec3& p);

}  // namespace gimbal
