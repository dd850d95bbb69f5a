// procedural.h — the meshes the picture is built from besides the model:
// gimbal rings (tori), pivot pins (cylinders), arrows and spheres.
//
// All are unit-free Primitives in their own frame, centred on the origin:
// a torus lies in the xy-plane (its axis is +z); cylinders, cones and arrows
// run along +z from z = 0. Front faces are counter-clockwise, normals point
// outwards. Depends on GLM only.
#pragma once

#include "assets/model.h"

namespace gimbal {

Primitive makeTorus(float majorRadius, float tubeRadius, int majorSegments, int tubeSegments);
// Capped cylinder of the given radius from z = 0 to z = length.
Primitive makeCylinder(float radius, float length, int segments);
// Capped cone with its base at z = 0 and its apex at z = length.
Primitive makeCone(float radius, float length, int segments);
// A shaft and a head, total length 1 along +z.
Primitive makeArrow(float shaftRadius, float headRadius, float headLength, int segments);
Primitive makeSphere(float radius, int rings, int segments);

// Appends src to dst, transforming positions by `transform` and normals by
// its inverse transpose.
void appendPrimitive(Primitive& dst, const Primitive& src, const glm::mat4& transform);

}  // namespace gimbal
