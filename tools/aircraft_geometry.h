// aircraft_geometry.h — the procedural aircraft of assets/aircraft.glb, as six
// triangle meshes (fuselage, nose, canopy, wings, tailplane, fin), before any
// glTF is involved.
//
// Convention (fixed; the renderer and the scenes rely on it): the aircraft
// lies in the sword's frame (sword_geometry.h), so that the views draw both
// the same way (swordPlacement, src/scene/frame.h): units are sword lengths;
// the nose points along +X and its tip lies at x = 1.0, where the sword's tip
// is; the wings run along ±Y; the fin stands up along +Z. That is the body
// axes intrinsic ZYX turns: R = Rz(yaw)·Ry(pitch)·Rx(roll) rolls about the
// nose (x), pitches about the wings (y) and yaws about the fin (z). Every
// point lies within 0.65 of (0.35, 0, 0), the middle of the sword's length,
// which the views put on the pivot: nothing of the drawn aircraft reaches
// farther than the sword's tip. Triangles are counter-clockwise seen from
// outside; normals are unit and point outward; every coordinate is a
// multiple of kGridStep (mesh_builder.h). Depends on GLM and the standard
// library.
#pragma once

#include "mesh_builder.h"

#include <string>
#include <vector>

namespace gimbal {

// The point the views put on the pivot, and the reach from it that no point
// of the aircraft exceeds (the sword's: its tip at x = 1.0).
inline constexpr double kAircraftPivotX = 0.35;
inline constexpr double kAircraftReach = 0.65;

// Builds the six parts, in the order fuselage, nose, canopy, wings,
// tailplane, fin.
std::vector<MeshPart> buildAircraft();

// Checks what buildAircraft promises (checkParts, with each part's own core,
// and every point within kAircraftReach of the pivot). Returns an empty
// string when all hold, otherwise what broke.
std::string checkAircraft(const std::vector<MeshPart>& parts);

}  // namespace gimbal
