// make_sword.cpp — make-sword: writes the procedural sword as a binary glTF.
//
//   make-sword OUT.glb
//
// assets/sword.glb is this program's output, committed; a test regenerates it
// and compares the bytes (tests/validator). The file holds one scene, four
// root nodes (blade, guard, grip, pommel), each with its own mesh and
// material (glb_writer.h). Geometry conventions and the materials' reasoning:
// docs/sword.md.
#include "glb_writer.h"
#include "sword_geometry.h"

namespace gimbal {
namespace {

// Chosen to read on a projector against a dark blue-grey background, with or
// without a renderer that converts linear colour to sRGB: the steel is near
// white, the brass saturated, the leather a mid brown lighter than the
// background rather than near black.
const ModelTool kSwordTool{
    "make-sword",
    "sword",
    "Writes the procedural sword (blade, guard, grip, pommel) as binary glTF.",
    buildSword,
    checkSword,
    {
        {"blade", {0.86, 0.88, 0.92, 1.0}, 0.8, 0.25},
        {"guard", {0.95, 0.70, 0.26, 1.0}, 0.8, 0.35},
        {"grip", {0.40, 0.22, 0.11, 1.0}, 0.0, 0.8},
        {"pommel", {0.95, 0.70, 0.26, 1.0}, 0.8, 0.35},
    },
};

}  // namespace
}  // namespace gimbal

int main(int argc, char** argv) { return gimbal::runModelTool(gimbal::kSwordTool, argc, argv); }
