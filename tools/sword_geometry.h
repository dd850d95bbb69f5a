// sword_geometry.h — the procedural sword of assets/sword.glb, as four
// triangle meshes (blade, guard, grip, pommel), before any glTF is involved.
//
// Convention (fixed; the renderer and the scenes rely on it): units are sword
// lengths; the origin is the centre of the cross-guard; the tip points along +X
// and lies at x = 1.0; the pommel ends at x = −0.30; the blade's width and the
// guard run along Y, the blade's thickness along Z. Triangles are
// counter-clockwise seen from outside; normals are unit and point outward.
// Every coordinate is a multiple of kGridStep (mesh_builder.h), so the output
// does not depend on the last bit of the maths library. Depends on GLM and
// the standard library.
#pragma once

#include "mesh_builder.h"

#include <string>
#include <vector>

namespace gimbal {

// Builds the four parts, in the order blade, guard, grip, pommel.
std::vector<MeshPart> buildSword();

// Checks what buildSword promises (checkParts, with each part's own core).
// Returns an empty string when all hold, otherwise what broke.
std::string checkSword(const std::vector<MeshPart>& parts);

}  // namespace gimbal
