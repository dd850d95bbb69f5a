// quaternion.h — rotation quaternions as the lecture defines them.
//
// Conventions (DESIGN.md):
// - A quaternion is (w, x, y, z) with scalar w. The type is glm::dquat, whose
//   constructor takes (w, x, y, z) while its storage is x, y, z, w; so q[i]
//   for i in 0..2 is the vector component along axis i.
// - The Hamilton product is GLM's operator*, checked in the tests against the
//   lecture's expansion. "q0 then q1" is q1·q0.
// - v' = q·(0, v)·q⁻¹, equal to R_q·v for a unit q.
// - q and −q are the same rotation; canonical() picks w ≥ 0 and, when w = 0,
//   the first non-zero of x, y, z positive.
// Depends on GLM only.
#pragma once

#include "core/basic_rotations.h"
#include "core/result.h"

#include <glm/gtc/quaternion.hpp>

namespace gimbal {

using Quat = glm::dquat;

// (cos θ/2, sin θ/2 · u) for a unit axis u.
Quat quatFromAxisAngle(const glm::dvec3& unitAxis, double angleRad);
Quat quatAbout(Axis axis, double angleRad);

Quat hamilton(const Quat& q0, const Quat& q1);  // q0·q1
Quat conjugate(const Quat& q);  // (w, −v)
double norm(const Quat& q);  // sqrt(w² + x² + y² + z²)
// (w, −v) / ‖q‖². Precondition: q has a finite, non-zero norm.
Quat inverse(const Quat& q);
// q / ‖q‖; an error for a zero or non-finite norm (GLM would return the identity).
Result<Quat> normalized(const Quat& q);

// The whole sandwich q·(0, v)·q⁻¹, computed with Hamilton products: its w is
// 0 up to round-off and its vector part is v rotated by q.
Quat sandwichProduct(const Quat& q, const glm::dvec3& v);
// Rotation of v by the sandwich: the vector part of sandwichProduct(q, v).
glm::dvec3 rotateSandwich(const Quat& q, const glm::dvec3& v);
// The sandwich with the conjugate, q·(0, v)·q*, by Hamilton products: the
// same as with q⁻¹ for a unit q, but for any other q it is ‖q‖² times
// that, so a non-unit q (quaternion LERP's) scales what it turns by ‖q‖².
glm::dvec3 rotateSandwichConjugate(const Quat& q, const glm::dvec3& v);
// The matrix of v ↦ q·(0, v)·q*: ‖q‖²·R_(q/‖q‖). Precondition: q ≠ 0.
glm::dmat3 conjugateSandwichMatrix(const Quat& q);
// Rotation of v by the lecture's matrix R_q.
glm::dvec3 rotateByMatrix(const Quat& q, const glm::dvec3& v);

// The lecture's R_q for a unit quaternion.
glm::dmat3 quatToMatrix(const Quat& unitQ);
// The unit quaternion of a rotation matrix, by the largest of w², x², y², z²
// (Shepperd's method), so it is well conditioned for every trace. The sign is
// canonical. For a matrix that is only nearly a rotation, the result is
// normalised; use asRotation() in matrix.h to check a matrix first.
Quat matrixToQuat(const glm::dmat3& rotation);

Quat canonical(const Quat& q);

// The angle in [0, π] of the rotation that takes q0 to q1 (unit quaternions),
// well conditioned for nearly equal inputs.
double angleBetween(const Quat& q0, const Quat& q1);

}  // namespace gimbal
