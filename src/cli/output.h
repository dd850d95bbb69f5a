// output.h — how gimbal-convert writes its answers: one JSON object (the
// --batch and --json form) or readable text (the default for flags).
//
// A conversion's JSON keys (DESIGN.md, "Command lines"): "quat" [w, x, y, z]
// canonical, "matrix" [[row 0], [row 1], [row 2]], "axis_angle" {"axis",
// "deg"}, "rotvec" [3] in radians, "euler" {"seq", "deg" [3], "gimbal_lock"};
// with --tools also "tools", one object per tool's form (core/conventions.h):
// {"tool", "label", "axes", "form" ("euler" or "quat"), "order" (where the
// tool takes one), "names", "values", "unit" ("rad", "deg" or "none"),
// "gimbal_lock", "code"}.
// The operations (operations.h):
// - compose: "a", "b" {"quat"}, "a_then_b" and "b_then_a" (each a
//   conversion's object), "angle_between_deg";
// - apply: "quat", "matrix", "vector", "matrix_times_vector" (R·v),
//   "sandwich" [w, x, y, z] (q·(0, v)·q⁻¹), "largest_difference";
// - interp: "a", "b" {"quat"} as used, "t", "dot", "shortest", "negated",
//   "target" [w, x, y, z], "arc_deg" {"shorter", "longer", "path"}, "lerp"
//   {"quat", "norm"}, "nlerp" and "slerp" {"quat", "turned_deg"}.
// Numbers are written with the fewest digits that read back to the same
// double (std::to_chars), so JSON output is exact. Text shows 6 significant
// digits and prints round-off below kTextZeroBelow as 0.
#pragma once

#include "cli/convert.h"
#include "cli/operations.h"

#include <string>
#include <string_view>

namespace gimbal {

// cos 90° is 6.1e-17 in doubles; in text such entries would read as noise
// next to 0.707107, so text (never JSON) shows magnitudes below this as 0.
inline constexpr double kTextZeroBelow = 1e-12;

// Appends the conversion as one JSON object, without a newline.
void appendConversionJson(const Conversion& conversion, std::string& out);

// Appends {"error": message} without a newline; bytes that are not UTF-8 are
// replaced, so the line is valid JSON whatever the message quotes.
void appendErrorJson(std::string_view message, std::string& out);

// The same for the operations.
void appendCompositionJson(const Composition& composition, std::string& out);
void appendApplicationJson(const Application& application, std::string& out);
void appendInterpolationJson(const Interpolation& interpolation, std::string& out);

enum class AnswerForm { Json, Text };

// Answers a request: checks and computes it (convert.h, operations.h) and
// appends its JSON object (without a newline) or its readable text; the
// error, with nothing appended, for a bad input.
Result<bool> appendAnswer(const Request& request, AnswerForm form, std::string& out);

// The readable forms, several lines, each ending in '\n'.
std::string formatConversionText(const Conversion& conversion);
std::string formatCompositionText(const Composition& composition);
std::string formatApplicationText(const Application& application);
std::string formatInterpolationText(const Interpolation& interpolation);

}  // namespace gimbal
