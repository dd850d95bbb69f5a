// make_aircraft.cpp — make-aircraft: writes the procedural aircraft as a
// binary glTF.
//
//   make-aircraft OUT.glb
//
// assets/aircraft.glb is this program's output, committed; a test
// regenerates it and compares the bytes (tests/validator). The file holds one
// scene, six root nodes (fuselage, nose, canopy, wings, tailplane, fin), each
// with its own mesh and material (glb_writer.h). Geometry conventions and
// the colours' reasoning: docs/aircraft.md.
#include "aircraft_geometry.h"
#include "glb_writer.h"

namespace gimbal {
namespace {

// The attitude must read from the back of a hall: a white airframe, a red
// nose (where it points) and a dark canopy on top, ahead of the wings (which
// side is up); painted, so not metallic. None is a ring's colour.
const ModelTool kAircraftTool{
    "make-aircraft",
    "aircraft",
    "Writes the procedural aircraft (fuselage, nose, canopy, wings, tailplane, fin) as binary glTF.",
    buildAircraft,
    checkAircraft,
    {
        {"fuselage", {0.88, 0.89, 0.91, 1.0}, 0.0, 0.45},
        {"nose", {0.80, 0.06, 0.04, 1.0}, 0.0, 0.40},
        {"canopy", {0.05, 0.12, 0.26, 1.0}, 0.0, 0.15},
        {"wings", {0.80, 0.82, 0.86, 1.0}, 0.0, 0.50},
        {"tailplane", {0.80, 0.82, 0.86, 1.0}, 0.0, 0.50},
        {"fin", {0.10, 0.22, 0.50, 1.0}, 0.0, 0.40},
    },
};

}  // namespace
}  // namespace gimbal

int main(int argc, char** argv) { return gimbal::runModelTool(gimbal::kAircraftTool, argc, argv); }
