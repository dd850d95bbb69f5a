// output.h — how gimbal-convert writes a conversion: one JSON object (the
// --batch and --json form) or readable text (the default for flags).
//
// JSON keys (DESIGN.md, "Command lines"): "quat" [w, x, y, z] canonical,
// "matrix" [[row 0], [row 1], [row 2]], "axis_angle" {"axis", "deg"},
// "rotvec" [3] in radians, "euler" {"seq", "deg" [3], "gimbal_lock"}.
// Numbers are written with the fewest digits that read back to the same
// double (std::to_chars), so JSON output is exact. Text shows 6 significant
// digits and prints round-off below kTextZeroBelow as 0.
#pragma once

#include "cli/convert.h"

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

// The readable form, several lines, each ending in '\n'.
std::string formatConversionText(const Conversion& conversion);

}  // namespace gimbal
