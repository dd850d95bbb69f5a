#include "core/lock.h"

#include <cmath>

namespace gimbal {

LockAnalysis analyseLock(const EulerSeq& seq, const glm::dvec3& anglesRad) {
    // Work with the intrinsic form: the outer ring is its first axis.
    const EulerSeq nested = seq.isIntrinsic() ? seq : seq.reversed();
    const glm::dvec3 angles = seq.isIntrinsic() ? anglesRad : reverseAngles(anglesRad);

    LockAnalysis result;
    glm::dmat3 frame(1.0);
    for (int n = 0; n < 3; ++n) {
        GimbalRing& ring = result.rings[static_cast<std::size_t>(n)];
        ring.axis = nested.axis(n);
        ring.angleRad = angles[n];
        ring.axisWorld = frame * unitVector(ring.axis);
        frame = frame * rotAbout(ring.axis, angles[n]);
        ring.frame = frame;
    }
    const glm::dvec3& outer = result.rings[0].axisWorld;
    const glm::dvec3& middle = result.rings[1].axisWorld;
    const glm::dvec3& inner = result.rings[2].axisWorld;

    result.nearness = std::fmin(1.0, std::abs(glm::dot(outer, inner)));
    result.singularValues = glm::dvec3(std::sqrt(1.0 - result.nearness), 1.0, std::sqrt(1.0 + result.nearness));
    result.lostDirectionWorld = glm::normalize(glm::cross(outer, middle));
    result.atLock = quatToEuler(seq, eulerToQuat(seq, anglesRad)).gimbalLock;
    return result;
}

}  // namespace gimbal
