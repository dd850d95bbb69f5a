// The colour science the palette tests rest on (colour_vision.h), checked
// against published figures: CIEDE2000 against Sharma et al.'s test pairs,
// the Lab conversion against the sRGB white and primaries, and the Machado
// simulation against what a dichromat cannot see.

#include "colour_vision.h"

#include <gtest/gtest.h>

#include <string>

namespace gimbal::test {
namespace {

struct SharmaPair {
    int number;  // the pair's row in Sharma, Wu and Dalal's Table 1
    CieLab first;
    CieLab second;
    double deltaE00;
};

// A spread of the 34 pairs: mostly blue (1), near-neutral (7), the hue
// mean and difference crossing 0°/360° (9–15, where implementations most
// often go wrong), large differences (17, 19) and real colours (25–34).
const SharmaPair kSharmaPairs[] = {
    {1, {50.0, 2.6772, -79.7751}, {50.0, 0.0, -82.7485}, 2.0425},
    {4, {50.0, -1.3802, -84.2814}, {50.0, 0.0, -82.7485}, 1.0000},
    {7, {50.0, 0.0, 0.0}, {50.0, -1.0, 2.0}, 2.3669},
    {9, {50.0, 2.4900, -0.0010}, {50.0, -2.4900, 0.0009}, 7.1792},
    {11, {50.0, 2.4900, -0.0010}, {50.0, -2.4900, 0.0011}, 7.2195},
    {13, {50.0, -0.0010, 2.4900}, {50.0, 0.0009, -2.4900}, 4.8045},
    {15, {50.0, -0.0010, 2.4900}, {50.0, 0.0011, -2.4900}, 4.7461},
    {17, {50.0, 2.5, 0.0}, {73.0, 25.0, -18.0}, 27.1492},
    {19, {50.0, 2.5, 0.0}, {56.0, -27.0, -3.0}, 31.9030},
    {25, {60.2574, -34.0099, 36.2677}, {60.4626, -34.1751, 39.4387}, 1.2644},
    {29, {22.7233, 20.0904, -46.6940}, {23.0331, 14.9730, -42.5619}, 2.0373},
    {33, {6.7747, -0.2908, -2.4247}, {5.8714, -0.0985, -2.2286}, 0.6377},
    {34, {2.0776, 0.0795, -1.1350}, {0.9033, -0.0636, -0.5514}, 0.9082},
};

TEST(Ciede2000, MatchesSharmasTestPairsBothWays) {
    for (const SharmaPair& pair : kSharmaPairs) {
        SCOPED_TRACE("pair " + std::to_string(pair.number));
        // The table gives four decimals.
        EXPECT_NEAR(ciede2000(pair.first, pair.second), pair.deltaE00, 5e-5);
        EXPECT_NEAR(ciede2000(pair.second, pair.first), pair.deltaE00, 5e-5);
    }
    EXPECT_EQ(ciede2000({50.0, 10.0, -20.0}, {50.0, 10.0, -20.0}), 0.0);
}

TEST(CieLab, WhiteBlackAndThePrimaries) {
    const CieLab white = linearRgbToLab({1.0, 1.0, 1.0});
    EXPECT_NEAR(white.l, 100.0, 1e-3);
    EXPECT_NEAR(white.a, 0.0, 1e-2);
    EXPECT_NEAR(white.b, 0.0, 1e-2);
    EXPECT_NEAR(linearRgbToLab({0.0, 0.0, 0.0}).l, 0.0, 1e-9);
    // sRGB red (53.24, 80.09, 67.20) and green (87.73, −86.18, 83.18).
    const CieLab red = linearRgbToLab({1.0, 0.0, 0.0});
    EXPECT_NEAR(red.l, 53.24, 0.01);
    EXPECT_NEAR(red.a, 80.09, 0.02);
    EXPECT_NEAR(red.b, 67.20, 0.02);
    const CieLab green = linearRgbToLab({0.0, 1.0, 0.0});
    EXPECT_NEAR(green.l, 87.73, 0.01);
    EXPECT_NEAR(green.a, -86.18, 0.02);
    EXPECT_NEAR(green.b, 83.18, 0.02);
    EXPECT_NEAR(srgbToLinear(0.5), 0.214041, 1e-6);
}

TEST(Machado, GreysAreSeenAsTheyAre) {
    // Each matrix's rows sum to 1: a dichromat loses hue, not lightness of grey.
    for (const ColourVision vision : {ColourVision::Deuteranopia, ColourVision::Protanopia}) {
        SCOPED_TRACE(colourVisionName(vision));
        for (double grey : {0.0, 0.2, 0.5, 1.0}) {
            const glm::dvec3 seen = simulate(vision, glm::dvec3(grey));
            EXPECT_NEAR(seen.r, grey, 1e-5);
            EXPECT_NEAR(seen.g, grey, 1e-5);
            EXPECT_NEAR(seen.b, grey, 1e-5);
        }
    }
}

TEST(Machado, RedAndGreenCollapseForADichromatButNotForNormalVision) {
    // A red and a green of equal lightness (Lab L ≈ 55): far apart for
    // normal vision, close for a deuteranope, as the model predicts.
    const glm::dvec3 red = srgbToLinear({0.80, 0.35, 0.25});
    const glm::dvec3 green = srgbToLinear({0.40, 0.55, 0.20});
    EXPECT_GT(seenDifference(ColourVision::Normal, red, green), 30.0);
    EXPECT_LT(seenDifference(ColourVision::Deuteranopia, red, green), 12.0);
    // Blue against yellow survives both deficiencies.
    const glm::dvec3 blue = srgbToLinear({0.0, 0.45, 0.70});
    const glm::dvec3 yellow = srgbToLinear({0.94, 0.89, 0.26});
    EXPECT_GT(seenDifference(ColourVision::Deuteranopia, blue, yellow), 40.0);
    EXPECT_GT(seenDifference(ColourVision::Protanopia, blue, yellow), 40.0);
}

}  // namespace
}  // namespace gimbal::test
