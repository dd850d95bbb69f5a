#include "scene/palette.h"

namespace gimbal {

namespace {

// A colour given as 8-bit sRGB, as Okabe and Ito publish theirs.
constexpr glm::vec4 srgb8(int r, int g, int b) {
    return {static_cast<float>(r) / 255.0f, static_cast<float>(g) / 255.0f, static_cast<float>(b) / 255.0f, 1.0f};
}

// The lecture's colours: red, green, blue for the first, second and third
// ring (so XYZ looks as the textbooks draw it), orange for the warning.
constexpr PaletteColors kStandard{
    {{{0.93f, 0.30f, 0.27f, 1.0f}, {0.38f, 0.80f, 0.33f, 1.0f}, {0.30f, 0.52f, 0.96f, 1.0f}}},
    {1.0f, 0.62f, 0.10f, 1.0f},
    {0.95f, 0.35f, 0.85f, 1.0f},
    {0.74f, 0.64f, 1.0f, 1.0f},
    {0.36f, 0.84f, 1.0f, 1.0f},
    {1.0f, 0.72f, 0.30f, 1.0f},
    {0.62f, 0.90f, 0.38f, 1.0f},
    {1.0f, 0.50f, 0.78f, 1.0f},
};

// Okabe–Ito's vermillion, sky blue and yellow differ in lightness as well
// as in hue, so they stay apart when red and green cannot be told apart. On
// shaded pixels a deuteranope's vermillion and yellow were only ΔE00 20.1
// apart (docs/colour.md), so the vermillion (213, 94, 0) is a little darker
// and the yellow (240, 228, 66) a little lighter here: 26 apart. The rings
// bleach towards white, which no ring colour is near, as they approach one
// plane. Okabe–Ito's reddish purple marks the lost direction, its bluish
// green the rotation axis, and the trails are its sky blue and orange; the
// quaternion sphere's NLERP takes its yellow, its LERP the reddish purple
// (the lost direction's arrow is in the other view).
constexpr PaletteColors kSafe{
    {{srgb8(200, 70, 20), srgb8(86, 180, 233), srgb8(245, 232, 80)}},
    {0.96f, 0.96f, 0.96f, 1.0f},
    srgb8(204, 121, 167),
    srgb8(0, 158, 115),
    srgb8(86, 180, 233),
    srgb8(230, 159, 0),
    srgb8(240, 228, 66),
    srgb8(204, 121, 167),
};

}  // namespace

const PaletteColors& paletteColors(Palette palette) {
    switch (palette) {
        case Palette::Standard: return kStandard;
        case Palette::Safe: return kSafe;
    }
    return kStandard;
}

}  // namespace gimbal
