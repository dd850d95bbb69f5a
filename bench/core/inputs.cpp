#include "inputs.h"

#include <cmath>
#include <random>

#include "core/angles.h"

namespace gimbal::bench {

namespace {

// A uniformly distributed rotation: four independent normals, normalised
// (the 4-D normal distribution is isotropic).
glm::dquat randomUnitQuat(std::mt19937_64& rng) {
    std::normal_distribution<double> normal(0.0, 1.0);
    for (;;) {
        const glm::dquat q(normal(rng), normal(rng), normal(rng), normal(rng));
        const double n = std::sqrt(glm::dot(q, q));
        if (n > 1e-3) return q / n;
    }
}

CoreInputs makeInputs() {
    std::mt19937_64 rng(kInputSeed);
    std::uniform_real_distribution<double> full(-kPi, kPi);
    std::uniform_real_distribution<double> half(-0.5 * kPi, 0.5 * kPi);
    std::uniform_real_distribution<double> unit(0.0, 1.0);

    CoreInputs in;
    for (std::size_t n = 0; n < kInputCount; ++n) {
        const glm::dvec3 angles(full(rng), half(rng), full(rng));
        const glm::dquat q = randomUnitQuat(rng);
        const glm::dquat qB = randomUnitQuat(rng);
        const double t = unit(rng);

        in.anglesRad.push_back(angles);
        in.anglesRadF.push_back(glm::vec3(angles));
        in.quats.push_back(q);
        in.quatsF.push_back(glm::quat(q));
        in.quatsB.push_back(qB);
        in.quatsBF.push_back(glm::quat(qB));
        in.t.push_back(t);
        in.tF.push_back(static_cast<float>(t));
        in.matrices.push_back(glm::mat3_cast(q));
        in.matricesF.push_back(glm::mat3(glm::mat3_cast(q)));
        in.matrices4.push_back(glm::dmat4(glm::mat3_cast(q)));
        in.matrices4F.push_back(glm::mat4(glm::dmat4(glm::mat3_cast(q))));
    }
    return in;
}

}  // namespace

const CoreInputs& coreInputs() {
    static const CoreInputs inputs = makeInputs();
    return inputs;
}

}  // namespace gimbal::bench
