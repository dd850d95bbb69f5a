// aircraft_geometry.cpp — builds the aircraft's six parts from sections.
//
// Every part is made of grid patches (mesh_builder.h).
//
//   fuselage   elliptic sections about the body axis, from the nose's join
//              at x = 0.80 to a blunt tail at x = −0.296 whose underside
//              sweeps up toward the tail
//   nose       a rounded cone from the join to its tip at x = 1.0 (its own
//              colour: where the aircraft points)
//   canopy     a bubble on top, ahead of the wings (its own colour: which
//              side is up)
//   wings      one low wing through the fuselage, tip to tip, tapered, with
//              6° of dihedral
//   tailplane  the same kind of surface at the tail, flat
//   fin        a swept vertical surface on top of the tail
//
// The wings, tailplane and fin are lifting surfaces: a NACA 4-digit
// symmetric section (its thickness at a fraction ξ of the chord from the
// leading edge) swept along a span axis. Each is one patch round the section
// from the upper trailing edge over the leading edge to the lower trailing
// edge (smooth over the nose of the section), a thin strip closing the
// trailing edge, and flat caps at the ends that show. Parts overlap where
// they join: what lies inside the fuselage is hidden, so no join needs a cut.
#include "aircraft_geometry.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <sstream>
#include <utility>

namespace gimbal {
namespace {

// ---- round parts: elliptic sections about an axis parallel to x ---------

struct Ring {
    double x, halfWidth, halfHeight, centreZ;
};

constexpr int kRoundColumns = 24;

// The fuselage, from the nose's join toward the tail; the last ring is the
// tail's pole. The top stays nearly level while the underside rises.
constexpr Ring kFuselage[] = {
    {0.80, 0.058, 0.064, 0.0},     {0.72, 0.065, 0.075, 0.0},     {0.62, 0.070, 0.083, 0.0},
    {0.50, 0.072, 0.086, 0.0},     {0.38, 0.070, 0.083, 0.002},   {0.26, 0.064, 0.075, 0.005},
    {0.14, 0.055, 0.064, 0.009},   {0.02, 0.045, 0.052, 0.013},   {-0.08, 0.036, 0.041, 0.016},
    {-0.16, 0.028, 0.032, 0.018},  {-0.22, 0.022, 0.025, 0.019},  {-0.26, 0.017, 0.019, 0.019},
    {-0.285, 0.011, 0.012, 0.018}, {-0.296, 0.000, 0.000, 0.016},
};
constexpr double kNoseJoinX = 0.80;
constexpr double kNoseTipX = 1.0;
constexpr double kTailX = -0.296;

// The nose: the join's ring shrunk toward the tip by (1 − u^kNosePoint)^kNoseRound
// at these fractions u of the way: round at the join, pointed at the tip.
constexpr double kNoseRows[] = {0.0, 0.25, 0.45, 0.62, 0.76, 0.87, 0.94, 0.98, 1.0};
constexpr double kNosePoint = 1.7;
constexpr double kNoseRound = 0.6;

// The canopy: an ellipsoid whose lower half lies inside the fuselage.
constexpr double kCanopyCentreX = 0.60;
constexpr double kCanopyCentreZ = 0.06;
constexpr double kCanopyHalfLength = 0.13;
constexpr double kCanopyHalfWidth = 0.045;
constexpr double kCanopyHalfHeight = 0.075;
constexpr int kCanopyRows = 10;
constexpr int kCanopyColumns = 16;

// φ turns from +Y toward +Z and rows run toward −X: d(row) × d(column)
// then points outward.
std::vector<glm::dvec3> ringRow(const Ring& ring) {
    std::vector<glm::dvec3> row;
    for (int k = 0; k <= kRoundColumns; ++k) {
        const double phi = 2.0 * kPi * k / kRoundColumns;
        row.emplace_back(ring.x, ring.halfWidth * std::cos(phi), ring.centreZ + ring.halfHeight * std::sin(phi));
    }
    return row;
}

MeshPart buildFuselage() {
    Grid grid;
    for (const Ring& ring : kFuselage) grid.push_back(ringRow(ring));
    PartBuilder builder("fuselage");
    builder.addPatch(grid);
    return std::move(builder).finish();
}

MeshPart buildNose() {
    const Ring& join = kFuselage[0];
    Grid grid;
    for (auto it = std::rbegin(kNoseRows); it != std::rend(kNoseRows); ++it) {
        const double u = *it;
        const double shrink = std::pow(std::max(0.0, 1.0 - std::pow(u, kNosePoint)), kNoseRound);
        grid.push_back(
            ringRow({lerp(kNoseJoinX, kNoseTipX, u), join.halfWidth * shrink, join.halfHeight * shrink, join.centreZ}));
    }
    PartBuilder builder("nose");
    builder.addPatch(grid);
    return std::move(builder).finish();
}

MeshPart buildCanopy() {
    PartBuilder builder("canopy");
    builder.addPatch(ellipsoidGrid({kCanopyCentreX, 0.0, kCanopyCentreZ},
                                   {kCanopyHalfLength, kCanopyHalfWidth, kCanopyHalfHeight}, kCanopyRows,
                                   kCanopyColumns));
    return std::move(builder).finish();
}

// ---- lifting surfaces -----------------------------------------------------

// A section of a surface at one place along its span.
struct Station {
    double span;  // along the surface's span axis
    double leadingX;  // the leading edge; the chord runs from here toward −X
    double chord;
    double offset;  // of the chord plane along the thickness axis (dihedral, a low wing)
};

struct Surface {
    const char* name;
    glm::dvec3 spanAxis;  // +Y or +Z; the thickness axis is x̂ × spanAxis
    double thickness;  // of the section, as a fraction of the chord
    std::vector<Station> stations;  // by decreasing span
    bool capHigh;  // close the end of the greatest span (its tip)
    bool capLow;  // close the other end (a surface through the fuselage)
};

constexpr int kChordColumns = 8;  // per side of a section, cosine-spaced
// The core that faces turn away from stays this far inside the ends.
constexpr double kCoreInset = 0.01;

// Wings: low on the fuselage, the quarter-chord line nearly straight.
constexpr double kWingHalfSpan = 0.56;
constexpr double kWingRootLeadingX = 0.48;
constexpr double kWingRootChord = 0.24;
constexpr double kWingTipLeadingX = 0.45;
constexpr double kWingTipChord = 0.12;
constexpr double kWingRootZ = -0.045;
constexpr double kWingDihedralDeg = 6.0;
constexpr double kWingThickness = 0.12;

double sectionHalfThickness(double xi, double chord, double thickness) {
    return 5.0 * thickness * chord *
           (0.2969 * std::sqrt(xi) - 0.1260 * xi - 0.3516 * xi * xi + 0.2843 * xi * xi * xi -
            0.1015 * xi * xi * xi * xi);
}

double chordFraction(int k) { return 0.5 * (1.0 - std::cos(kPi * k / kChordColumns)); }

glm::dvec3 thicknessAxis(const Surface& surface) { return glm::cross(glm::dvec3(1.0, 0.0, 0.0), surface.spanAxis); }

glm::dvec3 at(const Surface& surface, const Station& station, double x, double across) {
    return glm::dvec3(x, 0.0, 0.0) + surface.spanAxis * station.span +
           thicknessAxis(surface) * (station.offset + across);
}

// The section's outline, from the upper trailing edge over the leading edge
// to the lower trailing edge (upper: along the thickness axis).
std::vector<glm::dvec3> outline(const Surface& surface, const Station& station) {
    std::vector<glm::dvec3> row;
    for (int k = kChordColumns; k >= 0; --k) {
        const double xi = chordFraction(k);
        row.push_back(at(surface, station, station.leadingX - xi * station.chord,
                         sectionHalfThickness(xi, station.chord, surface.thickness)));
    }
    for (int k = 1; k <= kChordColumns; ++k) {
        const double xi = chordFraction(k);
        row.push_back(at(surface, station, station.leadingX - xi * station.chord,
                         -sectionHalfThickness(xi, station.chord, surface.thickness)));
    }
    return row;
}

// The outline's points moved onto the chord line: an end cap's inner row.
std::vector<glm::dvec3> chordLine(const Surface& surface, const Station& station) {
    std::vector<glm::dvec3> row;
    for (const glm::dvec3& p : outline(surface, station)) {
        const glm::dvec3 n = thicknessAxis(surface);
        row.push_back(p - n * (glm::dot(p, n) - station.offset));
    }
    return row;
}

MeshPart buildSurface(const Surface& surface) {
    PartBuilder builder(surface.name);
    // Rows toward lower span and columns from the trailing edge to the
    // leading edge on the upper side: d(row) × d(column) = x̂ × span axis,
    // the upper side's outward direction.
    Grid skin;
    Grid trailing;
    for (const Station& station : surface.stations) {
        const std::vector<glm::dvec3> row = outline(surface, station);
        skin.push_back(row);
        trailing.push_back({row.back(), row.front()});  // lower, then upper
    }
    // Mirrored from the leading edge on, so the lower side is split as the
    // upper side is.
    builder.addPatch(skin, kChordColumns);
    builder.addPatch(trailing);
    if (surface.capHigh) builder.addPatch({chordLine(surface, surface.stations.front()), skin.front()});
    if (surface.capLow) builder.addPatch({skin.back(), chordLine(surface, surface.stations.back())});
    return std::move(builder).finish();
}

Station stationAt(const Surface& surface, double span) {
    const std::vector<Station>& s = surface.stations;
    for (std::size_t k = 0; k + 1 < s.size(); ++k) {
        if (span >= s[k + 1].span || k + 2 == s.size()) {
            const double t = std::clamp((span - s[k].span) / (s[k + 1].span - s[k].span), 0.0, 1.0);
            return {span, lerp(s[k].leadingX, s[k + 1].leadingX, t), lerp(s[k].chord, s[k + 1].chord, t),
                    lerp(s[k].offset, s[k + 1].offset, t)};
        }
    }
    return s.front();
}

// The chord line inside the surface at p's place: the middle of the section,
// kept a tenth of the chord from either edge and inside the capped ends.
glm::dvec3 surfaceCore(const Surface& surface, const glm::dvec3& p) {
    const double high = surface.stations.front().span - (surface.capHigh ? kCoreInset : 0.0);
    const double low = surface.stations.back().span + (surface.capLow ? kCoreInset : 0.0);
    const Station station = stationAt(surface, std::clamp(glm::dot(p, surface.spanAxis), low, high));
    const double x = std::clamp(p.x, station.leadingX - 0.9 * station.chord, station.leadingX - 0.1 * station.chord);
    return at(surface, station, x, 0.0);
}

Surface wings() {
    const double tipZ = kWingRootZ + kWingHalfSpan * std::tan(kWingDihedralDeg * kPi / 180.0);
    const auto station = [&](double span) {
        const double t = std::abs(span) / kWingHalfSpan;
        return Station{span, lerp(kWingRootLeadingX, kWingTipLeadingX, t), lerp(kWingRootChord, kWingTipChord, t),
                       lerp(kWingRootZ, tipZ, t)};
    };
    return {"wings",
            {0.0, 1.0, 0.0},
            kWingThickness,
            {station(kWingHalfSpan), station(0.5 * kWingHalfSpan), station(0.0), station(-0.5 * kWingHalfSpan),
             station(-kWingHalfSpan)},
            true,
            true};
}

Surface tailplane() {
    return {"tailplane", {0.0, 1.0, 0.0},
            0.10,        {{0.20, -0.15, 0.07, 0.02}, {0.0, -0.13, 0.13, 0.02}, {-0.20, -0.15, 0.07, 0.02}},
            true,        true};
}

// From its tip down into the fuselage, where its root is hidden.
Surface fin() {
    return {"fin", {0.0, 0.0, 1.0},
            0.10,  {{0.20, -0.17, 0.08, 0.0}, {0.1075, -0.12, 0.14, 0.0}, {0.015, -0.07, 0.20, 0.0}},
            true,  false};
}

double fuselageCentreZ(double x) {
    for (std::size_t k = 0; k + 1 < std::size(kFuselage); ++k) {
        const Ring& a = kFuselage[k];
        const Ring& b = kFuselage[k + 1];
        if (x >= b.x) return lerp(a.centreZ, b.centreZ, std::clamp((x - a.x) / (b.x - a.x), 0.0, 1.0));
    }
    return kFuselage[std::size(kFuselage) - 1].centreZ;
}

glm::dvec3 corePoint(const std::string& part, const glm::dvec3& p) {
    if (part == "fuselage") {
        const double x = std::clamp(p.x, kTailX + 0.01, kNoseJoinX);
        return {x, 0.0, fuselageCentreZ(x)};
    }
    if (part == "nose") return {std::clamp(p.x, kNoseJoinX, kNoseTipX - 0.01), 0.0, 0.0};
    if (part == "canopy") return {kCanopyCentreX, 0.0, kCanopyCentreZ};
    if (part == "wings") return surfaceCore(wings(), p);
    if (part == "tailplane") return surfaceCore(tailplane(), p);
    return surfaceCore(fin(), p);
}

}  // namespace

std::vector<MeshPart> buildAircraft() {
    return {buildFuselage(),           buildNose(),        buildCanopy(), buildSurface(wings()),
            buildSurface(tailplane()), buildSurface(fin())};
}

std::string checkAircraft(const std::vector<MeshPart>& parts) {
    std::ostringstream problems;
    problems << checkParts(parts, corePoint);
    const glm::dvec3 pivot(kAircraftPivotX, 0.0, 0.0);
    for (const MeshPart& part : parts) {
        for (std::size_t v = 0; v < part.positions.size(); ++v) {
            // A little over the reach for the float the grid's point becomes.
            const double reach = glm::length(glm::dvec3(part.positions[v]) - pivot);
            if (reach > kAircraftReach + 1e-6)
                problems << part.name << ": vertex " << v << " is " << reach << " from the pivot, beyond "
                         << kAircraftReach << "\n";
        }
    }
    return problems.str();
}

}  // namespace gimbal
