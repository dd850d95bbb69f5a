#include "ui/line_style.h"

#include <algorithm>
#include <cmath>

namespace gimbal {

namespace {

ImVec2 along(const ImVec2& a, const ImVec2& b, float w) { return ImVec2(a.x + (b.x - a.x) * w, a.y + (b.y - a.y) * w); }

}  // namespace

std::vector<std::array<ImVec2, 2>> styledPieces(const std::vector<ImVec2>& points, LineStyle style, float dashLength) {
    // The runs of each pattern, on and off by turns from an "on", in dash lengths.
    static const std::vector<float> kDashed{1.0f, 1.0f};
    static const std::vector<float> kDotted{0.25f, 0.75f};
    static const std::vector<float> kDashDot{1.5f, 0.6f, 0.3f, 0.6f};
    const std::vector<float>* pattern = style == LineStyle::Dashed    ? &kDashed
                                        : style == LineStyle::Dotted  ? &kDotted
                                        : style == LineStyle::DashDot ? &kDashDot
                                                                      : nullptr;
    std::vector<std::array<ImVec2, 2>> pieces;
    if (pattern == nullptr || !(dashLength > 0.0f)) {
        for (std::size_t k = 1; k < points.size(); ++k) pieces.push_back({points[k - 1], points[k]});
        return pieces;
    }
    float period = 0.0f;
    for (float run : *pattern) period += run * dashLength;
    float travelled = 0.0f;  // along the curve, up to the start of this segment
    for (std::size_t k = 1; k < points.size(); ++k) {
        const ImVec2& a = points[k - 1];
        const ImVec2& b = points[k];
        const float length = std::hypot(b.x - a.x, b.y - a.y);
        if (!(length > 0.0f)) continue;
        float from = 0.0f;
        while (from < length) {
            // Which run of the pattern this point is in, and where that run ends.
            float phase = std::fmod(travelled + from, period);
            std::size_t run = 0;
            while (run + 1 < pattern->size() && phase >= (*pattern)[run] * dashLength)
                phase -= (*pattern)[run++] * dashLength;
            const bool on = run % 2 == 0;
            // A step of at least a thousandth of a pixel, whatever round-off does to the phase.
            const float to = std::min(length, from + std::max(1e-3f, (*pattern)[run] * dashLength - phase));
            if (on) pieces.push_back({along(a, b, from / length), along(a, b, to / length)});
            from = to;
        }
        travelled += length;
    }
    return pieces;
}

void addStyledPolyline(ImDrawList* list, const std::vector<ImVec2>& points, ImU32 color, float thickness,
                       LineStyle style, float dashLength) {
    for (const std::array<ImVec2, 2>& piece : styledPieces(points, style, dashLength))
        list->AddLine(piece[0], piece[1], color, thickness);
}

void addLegendLine(ImDrawList* list, ImVec2 from, float width, ImU32 color, float thickness, LineStyle style,
                   float dashLength) {
    addStyledPolyline(list, {from, ImVec2(from.x + width, from.y)}, color, thickness, style, dashLength);
}

}  // namespace gimbal
