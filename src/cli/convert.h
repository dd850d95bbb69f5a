// convert.h — one rotation as gimbal-convert reads it, checked and converted
// into every representation the lecture uses.
//
// Both front ends (command-line flags and --batch JSON lines) fill the same
// ConversionRequest; convert() does every semantic check and calls the core
// for the maths. Conventions are the core's (DESIGN.md, "Rotation
// conventions"): angles in degrees at this edge, quaternions (w, x, y, z) and
// printed canonical, matrices by rows.
//
// Error messages name the field as the batch JSON spells it ("quat",
// "euler.deg[1]", "matrix[2][0]", "axis_angle.axis", "from_tool.values[2]",
// "to_seq"), so a message reads the same in both modes.
// Depends on gimbal_core only.
#pragma once

#include "core/angles.h"
#include "core/axis_angle.h"
#include "core/conventions.h"
#include "core/euler.h"
#include "core/result.h"

#include <array>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace gimbal {

// A quaternion is accepted if |‖q‖ − 1| ≤ kQuatNormTolerance and is then
// normalised: values typed to four decimals, (0.7071, 0, 0.7071, 0), are off by
// about 1e-5, so they pass; a quaternion off by a tenth is a mistake, not
// round-off, and is refused rather than silently rescaled.
inline constexpr double kQuatNormTolerance = 1e-3;

// Angles beyond ±kMaxAngleDeg are refused. Up to it a double still holds the
// typed angle to 1.2e-7° (its spacing at 1e9), so wrapping it modulo 360° is
// meaningful; at 1e300 the spacing is ~1e284°, and the angle mod 360° is noise.
inline constexpr double kMaxAngleDeg = 1e9;
// The same bound for the rotation vector, whose components are radians.
inline constexpr double kMaxAngleRad = kMaxAngleDeg * (kPi / 180.0);

struct EulerInput {
    std::string seq;  // unparsed, so that a bad sequence is reported with its field
    std::array<double, 3> deg{};
};

struct QuatInput {
    std::array<double, 4> wxyz{};
};

struct MatrixInput {
    std::array<std::array<double, 3>, 3> rows{};
};

struct AxisAngleInput {
    std::array<double, 3> axis{};  // any non-zero length: it is normalised
    double deg = 0.0;
};

struct RotvecInput {
    std::array<double, 3> rad{};
};

// Numbers typed in another tool's form (core/conventions.h): the tool's name,
// its Euler order where it takes one ("" for its default), and three angles
// in the tool's unit or, for ROS, glTF and scipy, a quaternion x, y, z, w.
struct ToolInput {
    std::string tool;  // unparsed, so that a bad name is reported with its field
    std::string order;
    std::vector<double> values;
};

using RotationInput = std::variant<EulerInput, QuatInput, MatrixInput, AxisAngleInput, RotvecInput, ToolInput>;

struct ConversionRequest {
    RotationInput input = QuatInput{{1.0, 0.0, 0.0, 0.0}};
    // The Euler sequence of the output; unset means the input's sequence for
    // Euler input and intrinsic XYZ (the lecture's Rx·Ry·Rz) otherwise.
    std::optional<std::string> toSeq;
    // Also every tool's forms (core/conventions.h), each in its default
    // order, or in the order given for a ToolInput's own tool.
    bool tools = false;
};

// One rotation in every representation.
struct Conversion {
    Quat quat;  // unit, canonical
    glm::dmat3 matrix{1.0};
    AxisAngle axisAngle;
    glm::dvec3 rotationVectorRad{0.0};
    EulerSeq seq;
    EulerAngles euler;  // in seq, radians, with the lock flag
    std::vector<ToolForm> tools;  // when asked for, allTools()' forms in order
};

// The name of an input kind as a batch key: "euler", "quat", "matrix",
// "axis_angle", "rotvec" or "from_tool".
const char* inputKindName(const RotationInput& input);

// The sequence named by text, or an error naming field that lists what a
// sequence may be.
Result<EulerSeq> parseEulerSeq(std::string_view text, std::string_view field);

// text cut to at most maxBytes (plus "..." when cut), never inside a UTF-8
// letter, so that a megabyte of garbage does not come back as a megabyte of
// error.
std::string cutForMessage(std::string_view text, std::size_t maxBytes);

// text in double quotes for an error message, cut to a few dozen bytes, with
// control bytes shown as '?'.
std::string quoteForMessage(std::string_view text);

// The unit quaternion of one input, checked (finite numbers, angle range,
// known sequence, unit quaternion, proper rotation matrix, non-zero axis,
// known tool and order, a tool's count of numbers):
// a quat input keeps the sign it was given, every other form is canonical.
Result<Quat> unitQuatOf(const RotationInput& input);

// The Euler sequence of an answer: toSeq (an error naming "to_seq" if it is
// not a sequence), else that of the first of inputs given as Euler angles,
// else intrinsic XYZ.
Result<EulerSeq> outputSeq(const std::optional<std::string>& toSeq, std::initializer_list<const RotationInput*> inputs);

// A unit quaternion in every representation, Euler angles in seq.
Conversion conversionOf(const Quat& unitQ, const EulerSeq& seq);

// Checks the request (unitQuatOf, outputSeq) and converts it.
Result<Conversion> convert(const ConversionRequest& request);

}  // namespace gimbal
