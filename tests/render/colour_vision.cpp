#include "colour_vision.h"

#include <algorithm>
#include <cmath>

#include <glm/mat3x3.hpp>

namespace gimbal::test {

namespace {

constexpr double kPi = 3.14159265358979323846;

double radians(double deg) { return deg * kPi / 180.0; }
double degrees(double rad) { return rad * 180.0 / kPi; }

// Machado et al. 2009, Table 1, severity 1.0, as rows (GLM's constructor
// takes columns, hence the transpose).
glm::dmat3 rows(double a, double b, double c, double d, double e, double f, double g, double h, double i) {
    return glm::transpose(glm::dmat3(a, b, c, d, e, f, g, h, i));
}
const glm::dmat3 kDeuteranopia = rows(0.367322, 0.860646, -0.227968,  //
                                      0.280085, 0.672501, 0.047413,  //
                                      -0.011820, 0.042940, 0.968881);
const glm::dmat3 kProtanopia = rows(0.152286, 1.052583, -0.204868,  //
                                    0.114503, 0.786281, 0.099216,  //
                                    -0.003882, -0.048116, 1.051998);

// sRGB primaries, D65 (IEC 61966-2-1), and the D65 white point.
const glm::dmat3 kLinearToXyz = rows(0.4124564, 0.3575761, 0.1804375,  //
                                     0.2126729, 0.7151522, 0.0721750,  //
                                     0.0193339, 0.1191920, 0.9503041);
const glm::dvec3 kWhiteD65(0.95047, 1.0, 1.08883);

double labF(double t) {
    constexpr double kDelta = 6.0 / 29.0;
    return t > kDelta * kDelta * kDelta ? std::cbrt(t) : t / (3.0 * kDelta * kDelta) + 4.0 / 29.0;
}

// Hue angle in degrees, [0, 360); 0 where a and b are both 0 (Sharma's note).
double hueDeg(double b, double aPrime) {
    if (b == 0.0 && aPrime == 0.0) return 0.0;
    const double h = degrees(std::atan2(b, aPrime));
    return h < 0.0 ? h + 360.0 : h;
}

}  // namespace

const char* colourVisionName(ColourVision vision) {
    switch (vision) {
        case ColourVision::Normal: return "normal";
        case ColourVision::Deuteranopia: return "deuteranopia";
        case ColourVision::Protanopia: return "protanopia";
    }
    return "normal";
}

double srgbToLinear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

glm::dvec3 srgbToLinear(const glm::dvec3& srgb) {
    return {srgbToLinear(srgb.r), srgbToLinear(srgb.g), srgbToLinear(srgb.b)};
}

glm::dvec3 simulate(ColourVision vision, const glm::dvec3& linearRgb) {
    glm::dvec3 seen = linearRgb;
    if (vision == ColourVision::Deuteranopia) seen = kDeuteranopia * linearRgb;
    if (vision == ColourVision::Protanopia) seen = kProtanopia * linearRgb;
    return glm::clamp(seen, glm::dvec3(0.0), glm::dvec3(1.0));
}

CieLab linearRgbToLab(const glm::dvec3& linearRgb) {
    const glm::dvec3 xyz = kLinearToXyz * linearRgb;
    const double fx = labF(xyz.x / kWhiteD65.x);
    const double fy = labF(xyz.y / kWhiteD65.y);
    const double fz = labF(xyz.z / kWhiteD65.z);
    return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

// Sharma et al. 2005, equations (1)–(22).
double ciede2000(const CieLab& first, const CieLab& second) {
    const double c1 = std::hypot(first.a, first.b);
    const double c2 = std::hypot(second.a, second.b);
    const double cMean = 0.5 * (c1 + c2);
    const double cMean7 = std::pow(cMean, 7.0);
    const double g = 0.5 * (1.0 - std::sqrt(cMean7 / (cMean7 + std::pow(25.0, 7.0))));
    const double a1 = (1.0 + g) * first.a;
    const double a2 = (1.0 + g) * second.a;
    const double c1p = std::hypot(a1, first.b);
    const double c2p = std::hypot(a2, second.b);
    const double h1 = hueDeg(first.b, a1);
    const double h2 = hueDeg(second.b, a2);

    const double dL = second.l - first.l;
    const double dC = c2p - c1p;
    // The hue difference the short way round; none when a chroma is zero.
    double dh = 0.0;
    if (c1p * c2p != 0.0) {
        dh = h2 - h1;
        if (dh > 180.0) dh -= 360.0;
        if (dh < -180.0) dh += 360.0;
    }
    const double dH = 2.0 * std::sqrt(c1p * c2p) * std::sin(radians(0.5 * dh));

    const double lMean = 0.5 * (first.l + second.l);
    const double cpMean = 0.5 * (c1p + c2p);
    // The mean hue, also the short way round; the sum when a chroma is zero.
    double hMean = h1 + h2;
    if (c1p * c2p != 0.0) {
        if (std::abs(h1 - h2) <= 180.0)
            hMean = 0.5 * (h1 + h2);
        else
            hMean = h1 + h2 < 360.0 ? 0.5 * (h1 + h2 + 360.0) : 0.5 * (h1 + h2 - 360.0);
    }
    const double t = 1.0 - 0.17 * std::cos(radians(hMean - 30.0)) + 0.24 * std::cos(radians(2.0 * hMean)) +
                     0.32 * std::cos(radians(3.0 * hMean + 6.0)) - 0.20 * std::cos(radians(4.0 * hMean - 63.0));
    const double dTheta = 30.0 * std::exp(-std::pow((hMean - 275.0) / 25.0, 2.0));
    const double cpMean7 = std::pow(cpMean, 7.0);
    const double rC = 2.0 * std::sqrt(cpMean7 / (cpMean7 + std::pow(25.0, 7.0)));
    const double lFromMid2 = (lMean - 50.0) * (lMean - 50.0);
    const double sL = 1.0 + 0.015 * lFromMid2 / std::sqrt(20.0 + lFromMid2);
    const double sC = 1.0 + 0.045 * cpMean;
    const double sH = 1.0 + 0.015 * cpMean * t;
    const double rT = -std::sin(radians(2.0 * dTheta)) * rC;
    const double l = dL / sL;
    const double c = dC / sC;
    const double h = dH / sH;
    return std::sqrt(std::max(0.0, l * l + c * c + h * h + rT * c * h));
}

double seenDifference(ColourVision vision, const glm::dvec3& firstLinear, const glm::dvec3& secondLinear) {
    return ciede2000(linearRgbToLab(simulate(vision, firstLinear)), linearRgbToLab(simulate(vision, secondLinear)));
}

}  // namespace gimbal::test
