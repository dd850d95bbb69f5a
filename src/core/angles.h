// angles.h — angle units and wrapping for the rotation core.
//
// Conventions (DESIGN.md): radians inside the core, degrees at the edges (UI,
// files, CLI). Wrapped angles lie in (−π, π], matching the Euler ranges.
// Depends on nothing but the standard library.
#pragma once

#include <cmath>

namespace gimbal {

inline constexpr double kPi = 3.14159265358979323846;

constexpr double degToRad(double angleDeg) { return angleDeg * (kPi / 180.0); }
constexpr double radToDeg(double angleRad) { return angleRad * (180.0 / kPi); }

// Wraps an angle into (−π, π].
inline double wrapAngleRad(double angleRad) {
    double wrapped = std::remainder(angleRad, 2.0 * kPi);
    if (wrapped <= -kPi) wrapped += 2.0 * kPi;
    return wrapped;
}

}  // namespace gimbal
