// conventions.h — one orientation as other tools write it, and their numbers
// read back: three.js, Unity, Unreal, ROS, aerospace, Blender, glTF, Eigen,
// GLM and scipy (docs/conventions.md states each with its source).
//
// Conventions (DESIGN.md, docs/conventions.md):
// - Ours: right-handed, column vectors, v' = R·v, z up; a body's forward is
//   +x, so its left is +y (the aircraft's nose, docs/aircraft.md; ROS's REP 103
//   body axes).
// - Each tool has a fixed axis mapping M (ToolConvention::fromOurs), a signed
//   permutation: v_tool = M·v_ours. An orientation R becomes R_tool = M·R·Mᵀ
//   in the tool's axes; as a quaternion q_tool = (w, det M · M·v), the vector
//   part of a quaternion being an axial vector. det M = −1 for the left-handed
//   tools (Unity, Unreal): their numbers are the same matrices, read in a
//   mirrored frame.
// - A tool's Euler angles, in the tool's axes, are one of our 24 sequences
//   with the tool's numbers put in sequence order and some negated
//   (EulerRecipe). The tool's units and ranges are applied at this edge only:
//   a ToolForm holds the numbers as the tool would print them (three.js's and
//   Blender's own extraction rules, lock bands included, are transcribed;
//   the others are our exact angles in the tool's ranges).
// - Quaternions a tool writes (ROS, glTF, scipy) are (x, y, z, w), canonical
//   (w ≥ 0, as our own printing).
// Depends on GLM only.
#pragma once

#include "core/euler.h"
#include "core/name_table.h"
#include "core/quaternion.h"
#include "core/result.h"

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace gimbal {

enum class Tool { ThreeJs, Unity, Unreal, Ros, Aerospace, Blender, Gltf, Eigen, Glm, Scipy };
inline constexpr NameTable<Tool, 10> kToolNames{{{
    {Tool::ThreeJs, "threejs"},
    {Tool::Unity, "unity"},
    {Tool::Unreal, "unreal"},
    {Tool::Ros, "ros"},
    {Tool::Aerospace, "aerospace"},
    {Tool::Blender, "blender"},
    {Tool::Gltf, "gltf"},
    {Tool::Eigen, "eigen"},
    {Tool::Glm, "glm"},
    {Tool::Scipy, "scipy"},
}}};

enum class ToolUnit { Rad, Deg, None };
inline constexpr NameTable<ToolUnit, 3> kToolUnitNames{{{
    {ToolUnit::Rad, "rad"},
    {ToolUnit::Deg, "deg"},
    {ToolUnit::None, "none"},
}}};

// What a tool's numbers mean, as docs/conventions.md states it.
struct ToolConvention {
    Tool tool = Tool::Scipy;
    const char* label = "";  // "three.js"
    const char* axes = "";  // "x left, y up, z forward; right-handed"
    glm::dmat3 fromOurs{1.0};  // v_tool = fromOurs · v_ours
    ToolUnit angleUnit = ToolUnit::Rad;  // of its Euler angles
    bool writesAngles = true;  // glTF writes only a quaternion
    bool writesQuat = false;  // (x, y, z, w): ROS, glTF, scipy
    // The Euler order, mode or sequence the tool is given ("XYZ"); "" for the
    // tools with one fixed convention. variants lists what it accepts.
    const char* defaultVariant = "";
    std::vector<std::string> variants;
    const char* order = "";  // the product its angles make, in its axes
    const char* source = "";  // the documentation or source it follows
};

const ToolConvention& toolConvention(Tool tool);
const std::array<Tool, 10>& allTools();

// The variant as the tool spells it (default if empty), or an error that
// lists what the tool accepts.
Result<std::string> toolVariant(Tool tool, std::string_view variant);

// One named number as the tool shows it.
struct ToolValue {
    const char* name;  // "x", "Pitch", "roll", "e0", "w"
    double value;
    ToolUnit unit;
};

// An orientation as one of the tool's forms writes it: its Euler angles, or
// its quaternion (x, y, z, w).
struct ToolForm {
    Tool tool = Tool::Scipy;
    std::string variant;  // the order used; "" for a quaternion or a fixed convention
    bool quaternion = false;
    std::vector<ToolValue> values;
    // At (or, for three.js and Blender, near) the lock: the tool's rule has
    // set the last angle of its order to 0 and put the turn into the first
    // (docs/conventions.md); false for a quaternion.
    bool gimbalLock = false;
    std::string code;  // how the tool is given these numbers: "new THREE.Euler(x, y, z, 'XYZ')"
};

// Every form the tool writes the orientation in (angles in variant, which
// must be one toolVariant() accepts, and the quaternion where it has one).
std::vector<ToolForm> toToolForms(Tool tool, const Quat& unitQ, std::string_view variant = "");

// The orientation, in our axes, of numbers typed in the tool's form: three
// angles in the tool's unit (in variant) or, for a tool that writes one, four
// quaternion numbers x, y, z, w. The error names the value ("unity: z: nan is
// not a finite number") or what is expected; a quaternion must be non-zero
// and is normalised (the caller decides how far from 1 it may be).
Result<Quat> fromTool(Tool tool, std::string_view variant, const std::vector<double>& values);

// The tool's Euler angles as one of our sequences: R_tool =
// eulerToMatrix(seq, (sign[k] · angle[number[k]])) in the tool's axes, the
// tool's numbers converted to radians.
struct EulerRecipe {
    EulerSeq seq;
    std::array<int, 3> number{0, 1, 2};
    std::array<double, 3> sign{1.0, 1.0, 1.0};
};
EulerRecipe eulerRecipe(Tool tool, std::string_view variant);

// The orientation in a tool's axes and back (q_tool = (w, det M · M·v)).
Quat toToolAxes(Tool tool, const Quat& q);
Quat fromToolAxes(Tool tool, const Quat& qTool);

}  // namespace gimbal
