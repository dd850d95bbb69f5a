// operations.h — gimbal-convert's operations on rotations: compose two, apply
// one to a vector, interpolate between two.
//
//   compose A then B: "A then B" = qB·qA and "B then A" = qA·qB (DESIGN.md:
//       "q0 then q1" is q1·q0), each in every representation, and the angle
//       between the two, which is 0 only when A and B commute;
//   apply R to v: R·v by the matrix, and the whole sandwich q·(0, v)·q⁻¹,
//       whose vector part must agree with it;
//   interp A to B at t: LERP (not normalised, with its norm), NLERP and SLERP,
//       by default along the shorter arc (qB negated when dot(qA, qB) < 0), or
//       with shortest off along the arc the signs give, the long way round
//       when the dot is negative; both arcs' angles and the one taken.
//
// The command line and --batch fill the same requests. Each operand is any
// RotationInput, checked by convert.h's rules; its messages are prefixed with
// the operand's path in the batch JSON ("compose.a.quat: norm 2 ...",
// "apply.vector[2]", "interp.t"), so that a message reads the same in both
// modes. Quaternions are canonical everywhere except in interp, where the
// keyframes and the path keep their signs: the sign is what decides the arc
// (a quat operand keeps the sign it was given, the other forms are canonical).
// Depends on gimbal_core and convert.h.
#pragma once

#include "cli/convert.h"

#include <array>
#include <optional>
#include <string>
#include <variant>

namespace gimbal {

// Vector components beyond ±kMaxVectorComponent are refused: R·v and the
// sandwich add three products of at most the largest component each, and
// must stay finite.
inline constexpr double kMaxVectorComponent = 1e300;

struct ComposeRequest {
    RotationInput a;  // applied first
    RotationInput b;  // applied second, in "A then B"
    std::optional<std::string> toSeq;  // as in ConversionRequest; unset: the first Euler operand's, else XYZ
};

struct Composition {
    Quat a, b;  // unit, canonical
    Conversion aThenB;  // qB·qA
    Conversion bThenA;  // qA·qB
    double angleBetweenRad = 0.0;  // between the two products, in [0, π]
};

Result<Composition> composeRotations(const ComposeRequest& request);

struct ApplyRequest {
    RotationInput rotation;
    std::array<double, 3> vector{};
};

struct Application {
    Quat quat;  // unit, canonical
    glm::dmat3 matrix{1.0};  // R of quat
    glm::dvec3 vector{0.0};  // v
    glm::dvec3 byMatrix{0.0};  // R·v
    Quat sandwich;  // q·(0, v)·q⁻¹: w is round-off, (x, y, z) the rotated v
    double largestDifference = 0.0;  // max |R·v − sandwich (x, y, z)| over the components
};

Result<Application> applyRotation(const ApplyRequest& request);

struct InterpRequest {
    RotationInput a;
    RotationInput b;
    double t = 0.5;  // in [0, 1]
    bool shortest = true;  // false: interpolate to qB as its sign gives it
};

// A point of a normalised path (NLERP, SLERP).
struct InterpolationStep {
    Quat quat;  // unit, as the path gives it, not canonical
    double turnedRad = 0.0;  // the rotation from A to here along the path, in [0, 2π]
};

struct Interpolation {
    Quat a, b;  // the keyframes as used (see above)
    double t = 0.5;
    double dot = 1.0;  // dot(qA, qB) as 4-vectors
    bool shortest = true;
    bool negated = false;  // qB was negated to take the shorter arc
    Quat target;  // the end of the path: qB or −qB
    double shorterArcRad = 0.0;  // the rotation angle from A to B, in [0, π]
    double longerArcRad = 0.0;  // 2π − shorterArcRad
    double pathArcRad = 0.0;  // the one of the two that the path turns
    Quat lerp;  // (1 − t)·qA + t·target, not normalised
    double lerpNorm = 1.0;  // ‖lerp‖ ≤ 1: the shrink
    InterpolationStep nlerp;
    InterpolationStep slerp;
};

// With shortest off, qB within kOppositeKeyframeChord of −qA is an error: the
// long way round from q to −q is a full turn about any axis at all.
Result<Interpolation> interpolateRotations(const InterpRequest& request);

// What one --batch line or one command line asks for: a conversion or an operation.
using Request = std::variant<ConversionRequest, ComposeRequest, ApplyRequest, InterpRequest>;

}  // namespace gimbal
