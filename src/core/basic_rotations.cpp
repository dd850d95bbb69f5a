#include "core/basic_rotations.h"

#include <cassert>
#include <cmath>

namespace gimbal {

char axisLetter(Axis axis) { return static_cast<char>('X' + axisIndex(axis)); }

glm::dvec3 unitVector(Axis axis) {
    glm::dvec3 v(0.0);
    v[axisIndex(axis)] = 1.0;
    return v;
}

glm::dmat3 matrixFromRows(const glm::dvec3& row0, const glm::dvec3& row1, const glm::dvec3& row2) {
    return glm::transpose(glm::dmat3(row0, row1, row2));
}

glm::dmat2 rotation2d(double angleRad) {
    const double c = std::cos(angleRad);
    const double s = std::sin(angleRad);
    // Columns: the images of (1, 0) and (0, 1).
    return glm::dmat2(glm::dvec2(c, s), glm::dvec2(-s, c));
}

glm::dmat3 rotX(double angleRad) {
    const double c = std::cos(angleRad);
    const double s = std::sin(angleRad);
    return matrixFromRows({1, 0, 0}, {0, c, -s}, {0, s, c});
}

glm::dmat3 rotY(double angleRad) {
    const double c = std::cos(angleRad);
    const double s = std::sin(angleRad);
    return matrixFromRows({c, 0, s}, {0, 1, 0}, {-s, 0, c});
}

glm::dmat3 rotZ(double angleRad) {
    const double c = std::cos(angleRad);
    const double s = std::sin(angleRad);
    return matrixFromRows({c, -s, 0}, {s, c, 0}, {0, 0, 1});
}

glm::dmat3 rotAbout(Axis axis, double angleRad) {
    switch (axis) {
        case Axis::X: return rotX(angleRad);
        case Axis::Y: return rotY(angleRad);
        case Axis::Z: return rotZ(angleRad);
    }
    assert(false && "unknown axis");
    return glm::dmat3(1.0);
}

}  // namespace gimbal
