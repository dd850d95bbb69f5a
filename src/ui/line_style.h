// line_style.h — the paths' curves drawn in their line styles (frame.h: the
// Euler path solid, the right view's dashed; the quaternion sphere's NLERP
// dotted and LERP dash-dot), in the panel's plots, the lessons' pictures and
// their legends, so that the curves never differ by colour alone.
// Dashes are measured along the curve, in pixels, and carry on from one
// piece of the polyline to the next, so a curve sampled finely is dashed as
// evenly as a straight line.
#pragma once

#include "scene/frame.h"

#include <imgui.h>

#include <array>
#include <vector>

namespace gimbal {

// The plots' dashes and their legends' line samples, in pixels at UI scale 1.
inline constexpr float kDashLength = 6.0f;
inline constexpr float kLegendLineWidth = 5.0f * kDashLength;  // ends on a whole dash

// The pieces of `points` that are drawn: every segment when solid; when
// dashed, runs of dashLength pixels on and as many off, from the first
// point; dotted, a quarter of dashLength on and three quarters off;
// dash-dot, 1.5 dashLength on, 0.6 off, 0.3 on, 0.6 off.
std::vector<std::array<ImVec2, 2>> styledPieces(const std::vector<ImVec2>& points, LineStyle style, float dashLength);

void addStyledPolyline(ImDrawList* list, const std::vector<ImVec2>& points, ImU32 color, float thickness,
                       LineStyle style, float dashLength);

// A legend's sample of a line: `width` pixels from `from`, to the right.
void addLegendLine(ImDrawList* list, ImVec2 from, float width, ImU32 color, float thickness, LineStyle style,
                   float dashLength);

}  // namespace gimbal
