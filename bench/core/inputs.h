// inputs.h — precomputed random inputs for the rotation-core benchmarks.
//
// Every benchmark cycles through one of these arrays (kInputCount entries,
// fixed seed), so each iteration sees a different rotation: branches cannot be
// learnt from one repeated value and nothing folds to a constant. The same
// rotations are given to both sides in the form each side takes (a glm::dmat4
// for GLM's extractEulerAngleXYZ, a glm::dmat3 for ours; float copies for
// GLM's float rows), so ours and GLM do the same work on the same data.
// Built once, before any timing.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace gimbal::bench {

// A power of two, so cycling is a mask; 4096 entries of the largest array
// (dmat4, 128 bytes) are 512 KiB: the working set of one benchmark stays
// within L2 on current x86 cores, so memory is not what is measured.
inline constexpr std::size_t kInputCount = 4096;
inline constexpr std::size_t kInputMask = kInputCount - 1;
inline constexpr unsigned kInputSeed = 20240611u;

struct CoreInputs {
    // Euler angles in radians: a1, a3 uniform in (−π, π], a2 uniform in
    // (−π/2, π/2), so Tait–Bryan extraction returns the same angles.
    std::vector<glm::dvec3> anglesRad;
    std::vector<glm::vec3> anglesRadF;
    // Uniformly distributed unit quaternions (independent of anglesRad).
    std::vector<glm::dquat> quats;
    std::vector<glm::quat> quatsF;
    // Second keyframe for SLERP and the interpolation parameter t in [0, 1].
    std::vector<glm::dquat> quatsB;
    std::vector<glm::quat> quatsBF;
    std::vector<double> t;
    std::vector<float> tF;
    // The rotation matrices of `quats`, as 3×3 (ours, glm::mat3_cast's type)
    // and 4×4 (what glm::extractEulerAngleXYZ takes).
    std::vector<glm::dmat3> matrices;
    std::vector<glm::mat3> matricesF;
    std::vector<glm::dmat4> matrices4;
    std::vector<glm::mat4> matrices4F;
};

const CoreInputs& coreInputs();

}  // namespace gimbal::bench
