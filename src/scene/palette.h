// palette.h — the colours of the picture and the panel, one set per Palette
// (scene.h), so the frame description, the overlay and the panel agree.
//
// Rings are coloured by their place in the sequence, not by their axis: the
// ring α turns has the first colour, β's the second, γ's the third, so the
// three are always distinct (ZXZ turns two rings about z) and each slider's
// letter in the panel has its ring's colour. For an intrinsic sequence the
// first ring is the outer one, for an extrinsic one the inner (core/lock.h).
// The safe palette is built from Okabe and Ito's colour-blind-safe set
// ("Color Universal Design", 2002); tests/render checks its rings on
// rendered pixels under simulated deuteranopia and protanopia (ΔE00 ≥ 20,
// docs/colour.md). Colours are sRGB values in [0, 1], as the renderer and
// ImGui take them.
// Depends on the scene (the enum) and GLM only.
#pragma once

#include "scene/scene.h"

#include <glm/vec4.hpp>

#include <array>

namespace gimbal {

struct PaletteColors {
    std::array<glm::vec4, 3> rings;  // by order: the ring of α, of β, of γ
    glm::vec4 warning;  // rings approaching one plane are tinted towards it
    glm::vec4 lostDirection;  // the arrow no slider can turn about, at the lock
    glm::vec4 rotationAxis;  // the right view's axis arrow (not the hilt's brass)
    glm::vec4 eulerTrail;  // the left path's trail and curves (drawn solid)
    glm::vec4 rightTrail;  // the right path's trail and curves (drawn dashed)
    // The quaternion sphere's other two paths; its Euler-LERP and SLERP
    // take the two trails' colours.
    glm::vec4 nlerpPath;  // NLERP (drawn dotted)
    glm::vec4 lerpPath;  // quaternion LERP (drawn dash-dot)
};

const PaletteColors& paletteColors(Palette palette);

}  // namespace gimbal
