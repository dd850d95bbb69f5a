// colour_vision.h — what the palette tests need to say whether two colours
// can be told apart: sRGB to linear RGB and CIELAB (D65), colour-vision
// deficiency simulated as Machado, Oliveira and Fernandes model it, and the
// CIEDE2000 colour difference.
//
// - Machado, Oliveira, Fernandes, "A Physiologically-based Model for
//   Simulation of Color Vision Deficiency", IEEE TVCG 15(6), 2009: one 3×3
//   matrix per deficiency and severity, applied to linear RGB. Severity 1.0
//   (dichromacy: no working L or M cones) is used here.
// - Sharma, Wu, Dalal, "The CIEDE2000 Color-Difference Formula:
//   Implementation Notes, Supplementary Test Data, and Mathematical
//   Observations", Color Research & Application 30(1), 2005: the formula as
//   implemented here, including its notes on the hue mean and the hue
//   difference across 0°/360° and for zero chroma; tests check it against
//   their test pairs.
// Test code: nothing in the programs depends on it.
#pragma once

#include <glm/vec3.hpp>

namespace gimbal::test {

enum class ColourVision { Normal, Deuteranopia, Protanopia };
const char* colourVisionName(ColourVision vision);

struct CieLab {
    double l = 0.0;
    double a = 0.0;
    double b = 0.0;
};

// sRGB in [0, 1] ↔ linear RGB in [0, 1] (IEC 61966-2-1).
double srgbToLinear(double c);
glm::dvec3 srgbToLinear(const glm::dvec3& srgb);

// Linear RGB as someone with `vision` sees it, clamped to [0, 1].
glm::dvec3 simulate(ColourVision vision, const glm::dvec3& linearRgb);

// Linear sRGB → XYZ → CIELAB, D65 white.
CieLab linearRgbToLab(const glm::dvec3& linearRgb);

// ΔE00 with kL = kC = kH = 1.
double ciede2000(const CieLab& first, const CieLab& second);

// The difference between two linear RGB colours as seen with `vision`.
double seenDifference(ColourVision vision, const glm::dvec3& firstLinear, const glm::dvec3& secondLinear);

}  // namespace gimbal::test
