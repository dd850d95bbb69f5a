// basic_rotations.h — the lecture's first two chapters: rotation in R² and the
// basic rotations about the coordinate axes.
//
// Conventions (DESIGN.md): right-handed axes, column vectors, v' = R·v, angles
// in radians. Matrices are written here by rows; GLM stores them by columns.
//   Rx(a) = [[1,0,0],[0,c,−s],[0,s,c]]
//   Ry(b) = [[c,0,s],[0,1,0],[−s,0,c]]
//   Rz(g) = [[c,−s,0],[s,c,0],[0,0,1]]
// Depends on GLM only.
#pragma once

#include <glm/mat2x2.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace gimbal {

enum class Axis { X = 0, Y = 1, Z = 2 };

inline int axisIndex(Axis axis) { return static_cast<int>(axis); }
char axisLetter(Axis axis);  // 'X', 'Y' or 'Z'
glm::dvec3 unitVector(Axis axis);

// Builds a matrix from its rows (GLM's constructors take columns).
glm::dmat3 matrixFromRows(const glm::dvec3& row0, const glm::dvec3& row1, const glm::dvec3& row2);

// The 2×2 rotation of the plane by angleRad, counter-clockwise.
glm::dmat2 rotation2d(double angleRad);

glm::dmat3 rotX(double angleRad);
glm::dmat3 rotY(double angleRad);
glm::dmat3 rotZ(double angleRad);
glm::dmat3 rotAbout(Axis axis, double angleRad);

}  // namespace gimbal
