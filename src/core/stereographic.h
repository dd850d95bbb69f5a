// stereographic.h — the unit quaternions S³ drawn in R³: stereographic
// projection from a pole, its inverse, great-circle arcs, and the four
// interpolations between two keyframes sampled as 4-vectors.
//
// Conventions (DESIGN.md):
// - A quaternion is (w, x, y, z), scalar first; the unit quaternions are the
//   sphere S³ in R⁴, and q and −q are the same rotation.
// - The pole is −e for one of the units e = 1, i, j, k. The projection
//   from −e is p(q) = (the other three components of q, in the order w, x,
//   y, z) / (1 + q_e): the point where the line from −e through q meets the
//   hyperplane q_e = 0, whose coordinates are those three components. On S³
//   it is the stereographic projection; it is conformal, and takes every
//   circle of S³ to a circle of R³, or to a line when the circle passes
//   through the pole. Off S³ (quaternion LERP's 4-vectors) it is the same
//   central projection, which takes every straight line of R⁴ (a chord) to
//   a straight line. It is defined where 1 + q_e > 0, which on S³ is
//   everywhere but the pole.
// - From −1, p(q) = v / (1 + w). For q = (cos θ/2, sin θ/2·u), p = tan(θ/4)·u:
//   the identity at the centre, p along the rotation axis, |p| = tan(θ/4)
//   (the modified Rodrigues parameters). So w > 0 (|θ| < 180°) lies inside
//   the unit ball, w = 0 (the turns by 180°) on the unit sphere, w < 0
//   outside, and −1 at infinity. p(−q) = −p(q) / |p(q)|²: −q is q inverted in
//   the unit sphere and then mirrored through the centre. A great circle
//   through ±1 (every turn about one axis from the identity) is a line
//   through the centre. Chosen wherever paths run between orientations: two
//   canonical keyframes (w ≥ 0) and the shorter arc between them stay in
//   the closed unit ball, and the picture reads as axis and angle.
// - From −i (−j and −k alike, their axes exchanged), p(q) = (w, y, z) /
//   (1 + x). A turn about y or z from the identity, q(θ) = (cos θ/2, 0,
//   sin θ/2, 0) or (cos θ/2, 0, 0, sin θ/2), lies in x = 0 and becomes the
//   unit circle in the (1, j) or (1, k) plane, whole and bounded, with q and
//   −q at the two ends of a diameter: the picture of the double cover. A
//   turn about x passes through −i and becomes a line.
// Angles in radians. Depends on the core (quaternion, interpolation, euler)
// and GLM only.
#pragma once

#include "core/euler.h"
#include "core/name_table.h"
#include "core/quaternion.h"

#include <glm/vec3.hpp>

#include <array>
#include <optional>
#include <vector>

namespace gimbal {

// The point of S³ a projection is taken from.
enum class SpherePole { MinusOne, MinusI, MinusJ, MinusK };
// As scene files write them.
inline constexpr NameTable<SpherePole, 4> kSpherePoleNames{{{
    {SpherePole::MinusOne, "-1"},
    {SpherePole::MinusI, "-i"},
    {SpherePole::MinusJ, "-j"},
    {SpherePole::MinusK, "-k"},
}}};

// Which component of (w, x, y, z) the pole lies on: 0 for −1, 1 for −i, ...
int poleComponent(SpherePole pole);
// The pole itself, as a unit quaternion (−1, −i, −j or −k).
Quat poleQuat(SpherePole pole);
// The components of (w, x, y, z) that are the projection's x, y, z, in order
// (the three that are not the pole's): {1, 2, 3} from −1, {0, 2, 3} from −i.
std::array<int, 3> projectedComponents(SpherePole pole);

// p(q) as above, for any 4-vector q with 1 + q_e > 0; nullopt otherwise
// (the pole itself, or a 4-vector beyond the hyperplane through it).
std::optional<glm::dvec3> stereographic(const Quat& q, SpherePole pole);
// The point of S³ whose projection is p: q_e = (1 − |p|²) / (1 + |p|²), the
// other components 2p / (1 + |p|²). Never the pole.
Quat inverseStereographic(const glm::dvec3& p, SpherePole pole);

// The great-circle arc of S³ from unit q0 to unit q1 as the two 4-vectors
// lie, of angle acos(q0·q1) in [0, π]: no sign is flipped, so a move of q
// by more than a quarter turn of S³ is drawn as it went (SLERP would take
// the shorter arc, to −q1). Points at most maxStepRad apart, both ends
// included; for q1 = −q0, which no single arc joins, just the two ends.
std::vector<Quat> greatArc(const Quat& q0, const Quat& q1, double maxStepRad);

// The interpolations of DESIGN.md between two keyframes, as 4-vectors.
enum class SpherePath { EulerLerp, QuatLerp, Nlerp, Slerp };
inline constexpr std::array<SpherePath, 4> kSpherePaths{SpherePath::EulerLerp, SpherePath::QuatLerp, SpherePath::Nlerp,
                                                        SpherePath::Slerp};

// The path's 4-vector at t in [0, 1] from keyframe A to B, Euler angles in
// radians in `sequence`, with qA = eulerToQuat(A) and qB = eulerToQuat(B):
// - Euler-LERP: eulerToQuat of the linearly interpolated angles, continuous
//   in t, from qA to qB: a curve on S³, in general not a great circle;
// - quaternion LERP: quatLerp(qA, qB, t), not normalised: the chord inside
//   S³ (its rotation is NLERP's);
// - NLERP and SLERP: the shorter arc from qA to ±qB, one great circle, NLERP
//   at uneven speed.
Quat spherePathAt(SpherePath path, const EulerSeq& sequence, const glm::dvec3& aRad, const glm::dvec3& bRad, double t);
// max(count, 2) samples of it, evenly in t from 0 to 1.
std::vector<Quat> sampleSpherePath(SpherePath path, const EulerSeq& sequence, const glm::dvec3& aRad,
                                   const glm::dvec3& bRad, int count);

}  // namespace gimbal
