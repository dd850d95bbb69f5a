// The panel's line styles (ui/line_style.h): a solid curve is drawn whole;
// a dashed one in runs of one dash length on and one off, a dotted one a
// quarter on and three quarters off, a dash-dot one 1.5, 0.6, 0.3, 0.6,
// measured along the curve and carried from one segment to the next.

#include "ui/line_style.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace gimbal {
namespace {

float lengthOf(const std::array<ImVec2, 2>& piece) {
    return std::hypot(piece[1].x - piece[0].x, piece[1].y - piece[0].y);
}

void expectPoint(const ImVec2& actual, float x, float y) {
    EXPECT_NEAR(actual.x, x, 1e-4f);
    EXPECT_NEAR(actual.y, y, 1e-4f);
}

TEST(LineStyle, ASolidCurveIsEverySegment) {
    const std::vector<ImVec2> points = {{0, 0}, {3, 4}, {10, 4}};
    const auto pieces = styledPieces(points, LineStyle::Solid, 6.0f);
    ASSERT_EQ(pieces.size(), 2u);
    expectPoint(pieces[1][0], 3, 4);
    expectPoint(pieces[1][1], 10, 4);
}

TEST(LineStyle, ADashedLineIsDashesAndGapsOfOneLength) {
    const auto pieces = styledPieces({{0, 0}, {30, 0}}, LineStyle::Dashed, 6.0f);
    ASSERT_EQ(pieces.size(), 3u);
    for (int k = 0; k < 3; ++k) {
        expectPoint(pieces[static_cast<std::size_t>(k)][0], 12.0f * static_cast<float>(k), 0);
        expectPoint(pieces[static_cast<std::size_t>(k)][1], 12.0f * static_cast<float>(k) + 6.0f, 0);
    }
}

TEST(LineStyle, DashesCarryOnAcrossSegments) {
    // 4 px along x, then 8 along y: the first dash turns the corner and ends
    // 2 px up; the gap takes the rest.
    const auto pieces = styledPieces({{0, 0}, {4, 0}, {4, 8}}, LineStyle::Dashed, 6.0f);
    ASSERT_EQ(pieces.size(), 2u);
    expectPoint(pieces[0][1], 4, 0);
    expectPoint(pieces[1][0], 4, 0);
    expectPoint(pieces[1][1], 4, 2);
    // Over a finely sampled curve, half of the length is drawn.
    std::vector<ImVec2> arc;
    for (int k = 0; k <= 400; ++k) {
        const float angle = 0.01f * static_cast<float>(k);
        arc.emplace_back(100.0f * std::cos(angle), 100.0f * std::sin(angle));
    }
    float drawn = 0.0f;
    for (const auto& piece : styledPieces(arc, LineStyle::Dashed, 5.0f)) drawn += lengthOf(piece);
    EXPECT_NEAR(drawn, 0.5f * 400.0f, 3.0f);
}

TEST(LineStyle, ADottedLineIsAQuarterOnAndADashDotLineAlternatesALongAndAShortRun) {
    const auto dots = styledPieces({{0, 0}, {24, 0}}, LineStyle::Dotted, 8.0f);
    ASSERT_EQ(dots.size(), 3u);
    for (int k = 0; k < 3; ++k) {
        expectPoint(dots[static_cast<std::size_t>(k)][0], 8.0f * static_cast<float>(k), 0);
        expectPoint(dots[static_cast<std::size_t>(k)][1], 8.0f * static_cast<float>(k) + 2.0f, 0);
    }
    // 1.5, 0.6, 0.3, 0.6 dash lengths of 10 px: on 0–15, 21–24, 30–45, 51–54.
    const auto dashDot = styledPieces({{0, 0}, {10, 0}, {54, 0}}, LineStyle::DashDot, 10.0f);
    ASSERT_EQ(dashDot.size(), 5u) << "the first dash turns the corner at x = 10";
    expectPoint(dashDot[0][1], 10, 0);
    expectPoint(dashDot[1][0], 10, 0);
    expectPoint(dashDot[1][1], 15, 0);
    expectPoint(dashDot[2][0], 21, 0);
    expectPoint(dashDot[2][1], 24, 0);
    expectPoint(dashDot[3][0], 30, 0);
    expectPoint(dashDot[3][1], 45, 0);
    expectPoint(dashDot[4][0], 51, 0);
    expectPoint(dashDot[4][1], 54, 0);
}

}  // namespace
}  // namespace gimbal
