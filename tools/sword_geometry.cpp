// sword_geometry.cpp — builds the sword's four parts from a few profiles.
//
// Every part is made of grid patches (mesh_builder.h): the creases between
// patches keep the blade's edges, bevels and fuller walls sharp; the poles of
// a lathe, the clamped ends of the grip's wrap and the tip weld.
//
//   blade   diamond-bevelled edges, a flat on each side, a rounded fuller down
//           the middle of each flat that fades out at two thirds of the blade,
//           tapering to a point at x = 1.0
//   guard   a bar along Y with an elliptic section, thick at the centre block,
//           curving slightly toward the blade, ending in round knobs at ±0.18
//   grip    a bulged core wrapped by a helical leather strip
//   pommel  a slightly flattened ball whose far end is at x = −0.30
#include "sword_geometry.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace gimbal {
namespace {

// Blade. Widths and thicknesses are half-extents (from the centre plane).
constexpr double kBladeBaseX = -0.005;  // starts hidden inside the guard
constexpr double kPointStartX = 0.80;  // edges turn toward the tip here
constexpr double kTipX = 1.0;
constexpr double kBladeBaseHalfWidth = 0.045;
constexpr double kBladePointHalfWidth = 0.034;
constexpr double kBladeBaseHalfThickness = 0.011;
constexpr double kBladePointHalfThickness = 0.0075;
constexpr double kTipExponent = 1.5;  // >1: slightly convex sides at the point
constexpr double kFlatOuter = 0.58;  // bevel from the edge to this fraction of the width
constexpr double kFullerHalf = 0.30;  // the fuller spans ±this fraction of the width
constexpr double kFullerDepth = 0.0065;  // leaves 40 % of the base thickness at its bottom
constexpr int kFullerColumns = 6;

// Guard.
constexpr double kGuardHalfSpan = 0.18;
constexpr double kGuardCurve = 0.02;  // x offset of the knobs toward the blade
constexpr double kKnobRadius = 0.02;
constexpr double kKnobCentreY = kGuardHalfSpan - kKnobRadius;
constexpr int kGuardColumns = 12;

// Grip.
constexpr double kGripStartX = -0.012;  // inside the guard's centre block
constexpr double kGripEndX = -0.245;  // inside the pommel
constexpr double kGripEndRadius = 0.0155;
constexpr double kGripBulge = 0.0035;  // extra radius at the middle
constexpr int kWrapTurns = 6;
constexpr int kWrapRowsPerTurn = 4;
constexpr double kWrapDepth = 0.12;  // groove depth between turns, fraction of radius
constexpr int kGripColumns = 14;

// Pommel: an ellipsoid of revolution about X.
constexpr double kPommelEndX = -0.30;
constexpr double kPommelHalfLength = 0.032;
constexpr double kPommelRadius = 0.036;
constexpr double kPommelCentreX = kPommelEndX + kPommelHalfLength;
constexpr int kPommelRows = 13;
constexpr int kPommelColumns = 18;

// ---- blade ------------------------------------------------------------------

// Shape of the point: 1 at kPointStartX, 0 at the tip.
double pointTaper(double x) {
    if (x <= kPointStartX) return 1.0;
    const double s = std::min((x - kPointStartX) / (kTipX - kPointStartX), 1.0);
    return 1.0 - std::pow(s, kTipExponent);
}

double bladeHalfWidth(double x) {
    const double t = std::clamp((x - kBladeBaseX) / (kPointStartX - kBladeBaseX), 0.0, 1.0);
    return lerp(kBladeBaseHalfWidth, kBladePointHalfWidth, t) * pointTaper(x);
}

double bladeHalfThickness(double x) {
    const double t = std::clamp((x - kBladeBaseX) / (kPointStartX - kBladeBaseX), 0.0, 1.0);
    return lerp(kBladeBaseHalfThickness, kBladePointHalfThickness, t) * pointTaper(x);
}

// The fuller begins just past the guard and runs out before the point.
double fullerDepth(double x) { return kFullerDepth * smoothstep(0.015, 0.07, x) * (1.0 - smoothstep(0.52, 0.67, x)); }

MeshPart buildBlade() {
    // Rows only where something changes along X: between 0.07 and 0.52 the
    // width and thickness are linear and the fuller is uniform.
    const std::vector<double> rowsX{kBladeBaseX, 0.015, 0.03, 0.05, 0.07, 0.52, 0.56, 0.60,
                                    0.635,       0.67,  0.80, 0.85, 0.90, 0.94, 0.97, kTipX};

    // One face (z ≥ 0), as (y, z) pairs from y = −w to y = +w, split into
    // patches at the creases: bevel | flat | fuller | flat | bevel.
    using Section = std::vector<std::pair<double, double>>;
    const auto faceSections = [](double x) {
        const double w = bladeHalfWidth(x);
        const double t = bladeHalfThickness(x);
        const double d = fullerDepth(x);
        Section fuller;
        for (int k = 0; k <= kFullerColumns; ++k) {
            const double u = double(k) / kFullerColumns;
            fuller.emplace_back(kFullerHalf * w * (2.0 * u - 1.0), t - d * std::sin(kPi * u));
        }
        return std::vector<Section>{
            {{-w, 0.0}, {-kFlatOuter * w, t}},
            {{-kFlatOuter * w, t}, {-kFullerHalf * w, t}},
            fuller,
            {{kFullerHalf * w, t}, {kFlatOuter * w, t}},
            {{kFlatOuter * w, t}, {w, 0.0}},
        };
    };

    PartBuilder builder("blade");
    const std::size_t patchCount = faceSections(0.0).size();
    for (const double side : {1.0, -1.0}) {
        for (std::size_t p = 0; p < patchCount; ++p) {
            Grid grid;
            for (const double x : rowsX) {
                Section section = faceSections(x)[p];
                std::vector<glm::dvec3> row;
                for (const auto& [y, z] : section) row.emplace_back(x, y, side * z);
                // Columns must run toward +Y on the +Z face and toward −Y on
                // the −Z face so that d(row) × d(column) points away from the core.
                if (side < 0.0) std::reverse(row.begin(), row.end());
                grid.push_back(row);
            }
            builder.addPatch(grid);
        }
    }
    return std::move(builder).finish();
}

// ---- guard ------------------------------------------------------------------

double guardCentreX(double y) {
    const double s = y / kGuardHalfSpan;
    return kGuardCurve * s * s;
}

MeshPart buildGuard() {
    struct Ring {
        double y, halfX, halfZ;
    };
    // Half the profile, from the centre block out to the start of the knob.
    std::vector<Ring> half{
        {0.000, 0.0220, 0.0300}, {0.012, 0.0210, 0.0290}, {0.026, 0.0170, 0.0230}, {0.045, 0.0145, 0.0190},
        {0.075, 0.0130, 0.0165}, {0.105, 0.0120, 0.0150}, {0.128, 0.0115, 0.0145},
    };
    // The knob: a sphere about (guardCentreX, kKnobCentreY, 0), from where it
    // meets the neck round to its pole at y = kGuardHalfSpan.
    for (const double angle : {-0.75, -0.40, 0.0, 0.45, 0.90, 1.25, kPi / 2.0}) {
        const double r = kKnobRadius * std::cos(angle);
        half.push_back({kKnobCentreY + kKnobRadius * std::sin(angle), r, r});
    }

    std::vector<Ring> profile;
    for (auto it = half.rbegin(); it != half.rend(); ++it) {
        profile.push_back({-it->y, it->halfX, it->halfZ});
    }
    profile.insert(profile.end(), half.begin() + 1, half.end());

    Grid grid;
    for (const Ring& ring : profile) {
        std::vector<glm::dvec3> row;
        for (int k = 0; k <= kGuardColumns; ++k) {
            const double phi = 2.0 * kPi * k / kGuardColumns;
            row.emplace_back(guardCentreX(ring.y) + ring.halfX * std::cos(phi), ring.y, ring.halfZ * std::sin(phi));
        }
        grid.push_back(row);
    }
    PartBuilder builder("guard");
    builder.addPatch(grid);
    return std::move(builder).finish();
}

// ---- grip -------------------------------------------------------------------

MeshPart buildGrip() {
    const double length = kGripStartX - kGripEndX;
    const double pitch = length / kWrapTurns;
    // Rows are helices: row u (in turns) sits at x = start − pitch·(u + φ/2π),
    // clamped to the grip's ends, so the wrap's grooves follow the mesh
    // exactly with a few rows per turn. Row u at φ = 2π is row u + 1 at φ = 0,
    // which closes the seam. The groove fades out near both ends so the
    // clamped points coincide (and weld) into plain end rings.
    Grid grid;
    for (int i = -kWrapRowsPerTurn; i <= kWrapTurns * kWrapRowsPerTurn; ++i) {
        const double u = double(i) / kWrapRowsPerTurn;
        const double frac = u - std::floor(u);
        const double groove = std::pow(0.5 + 0.5 * std::cos(2.0 * kPi * frac), 3.0);
        std::vector<glm::dvec3> row;
        for (int k = 0; k <= kGripColumns; ++k) {
            const double turn = double(k) / kGripColumns;
            const double x = std::clamp(kGripStartX - pitch * (u + turn), kGripEndX, kGripStartX);
            const double s = (kGripStartX - x) / length;
            const double fade =
                smoothstep(0.0, 0.8 * pitch, kGripStartX - x) * smoothstep(0.0, 0.8 * pitch, x - kGripEndX);
            const double r = (kGripEndRadius + kGripBulge * std::sin(kPi * s)) * (1.0 - kWrapDepth * fade * groove);
            const double phi = 2.0 * kPi * turn;
            // φ turns from +Y toward +Z while rows run toward −X: d(row) × d(column)
            // then points outward.
            row.emplace_back(x, r * std::cos(phi), r * std::sin(phi));
        }
        grid.push_back(row);
    }
    PartBuilder builder("grip");
    builder.addPatch(grid);
    return std::move(builder).finish();
}

// ---- pommel -----------------------------------------------------------------

MeshPart buildPommel() {
    // From the grip's side to the far end.
    PartBuilder builder("pommel");
    builder.addPatch(ellipsoidGrid({kPommelCentreX, 0.0, 0.0}, {kPommelHalfLength, kPommelRadius, kPommelRadius},
                                   kPommelRows, kPommelColumns));
    return std::move(builder).finish();
}

// The point of a part's core closest to p: faces must turn away from it. The
// blade's core is its middle plane z = 0 (its fuller walls face each other).
glm::dvec3 corePoint(const std::string& part, const glm::dvec3& p) {
    if (part == "blade") return {p.x, p.y, 0.0};
    if (part == "guard") {
        const double y = std::clamp(p.y, -kKnobCentreY, kKnobCentreY);
        return {guardCentreX(y), y, 0.0};
    }
    if (part == "grip") return {std::clamp(p.x, kGripEndX, kGripStartX), 0.0, 0.0};
    return {kPommelCentreX, 0.0, 0.0};
}

}  // namespace

std::vector<MeshPart> buildSword() { return {buildBlade(), buildGuard(), buildGrip(), buildPommel()}; }

std::string checkSword(const std::vector<MeshPart>& parts) { return checkParts(parts, corePoint); }

}  // namespace gimbal
