// matrix.h — how far a 3×3 matrix is from a rotation, and how to bring it back.
//
// The lecture's complaints about rotation matrices: composed matrices drift
// (round-off shears them) and must be re-orthonormalised (Gram–Schmidt).
// Distance from a rotation is ‖RᵀR − I‖ (Frobenius) together with det R.
// Depends on GLM only.
#pragma once

#include "core/result.h"

#include <glm/mat3x3.hpp>

namespace gimbal {

// Largest |(MᵀM − I)ᵢⱼ| accepted by asRotation(): matrices typed with four
// decimals (0.7071) pass, a matrix off by one part in a thousand does not.
inline constexpr double kRotationMatrixTolerance = 1e-4;

double orthogonalityError(const glm::dmat3& m);  // ‖MᵀM − I‖_F
double maxOrthogonalityError(const glm::dmat3& m);  // max |(MᵀM − I)ᵢⱼ|
bool isFinite(const glm::dmat3& m);

// Checks that m is a proper rotation within kRotationMatrixTolerance (finite,
// orthonormal columns, det > 0; a reflection is not a rotation) and returns an
// exact rotation within O(tolerance) of it (the rotation of its normalised
// Shepperd quaternion; not the polar-decomposition nearest one, which differs
// by the same order). The error names what failed.
Result<glm::dmat3> asRotation(const glm::dmat3& m, double tolerance = kRotationMatrixTolerance);

// What a drifted matrix has become, as its columns show it: each one's
// length (1 for a rotation) and the pair of columns whose angle is farthest
// from 90° (their cosine, not their dot product: columns that are not unit
// have a dot product that is no angle's cosine).
struct ColumnShape {
    glm::dvec3 lengths{1.0};  // ‖m[0]‖, ‖m[1]‖, ‖m[2]‖
    int first = 0;  // the pair farthest from perpendicular: columns first < second
    int second = 1;
    double cosine = 0.0;  // m[first]·m[second] / (‖m[first]‖ ‖m[second]‖)
    double angleDeg = 90.0;  // between them
};
ColumnShape columnShape(const glm::dmat3& m);

// Classical Gram–Schmidt on the columns: x, then y against x, z = x × y.
glm::dmat3 gramSchmidt(const glm::dmat3& m);
glm::mat3 gramSchmidt(const glm::mat3& m);

// Entry-wise (1 − t)·m0 + t·m1: the lecture's counter-example, not a rotation.
glm::dmat3 matrixLerp(const glm::dmat3& m0, const glm::dmat3& m1, double t);

}  // namespace gimbal
