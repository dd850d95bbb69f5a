#include "core/euler_track.h"

#include "core/lock.h"

#include <cassert>
#include <cmath>

namespace gimbal {

namespace {

// angleRad plus the multiple of 2π that brings it nearest to nearRad.
double unwrapNear(double angleRad, double nearRad) { return nearRad + wrapAngleRad(angleRad - nearRad); }

glm::dvec3 unwrapNear(const glm::dvec3& anglesRad, const glm::dvec3& nearRad) {
    return {unwrapNear(anglesRad.x, nearRad.x), unwrapNear(anglesRad.y, nearRad.y), unwrapNear(anglesRad.z, nearRad.z)};
}

double totalChange(const glm::dvec3& a, const glm::dvec3& b) {
    return std::abs(a.x - b.x) + std::abs(a.y - b.y) + std::abs(a.z - b.z);
}

glm::dvec3 toDeg(const glm::dvec3& rad) { return {radToDeg(rad.x), radToDeg(rad.y), radToDeg(rad.z)}; }

}  // namespace

glm::dvec3 twinEulerAngles(const EulerSeq& seq, const glm::dvec3& anglesRad) {
    const double middle = seq.isProper() ? -anglesRad.y : kPi - anglesRad.y;
    return {anglesRad.x + kPi, middle, anglesRad.z + kPi};
}

EulerTrack analyseTrack(const std::vector<TimedQuat>& track, const TrackSettings& settings) {
    assert(std::isfinite(settings.marginDeg) && settings.marginDeg >= 0.0);
    assert(std::isfinite(settings.jumpThresholdDeg) && settings.jumpThresholdDeg >= 0.0);
    const double thresholdRad = degToRad(settings.jumpThresholdDeg);
    EulerTrack result;
    result.samples.reserve(track.size());
    TrackSummary& summary = result.summary;
    summary.samples = track.size();

    glm::dvec3 previousRaw(0.0);
    glm::dvec3 previousFiltered(0.0);
    for (std::size_t n = 0; n < track.size(); ++n) {
        const TimedQuat& input = track[n];
        const glm::dvec3 raw = quatToEuler(settings.seq, input.q).anglesRad;
        TrackSample sample;
        sample.timeS = input.timeS;
        sample.rawDeg = toDeg(raw);

        glm::dvec3 filtered = raw;
        if (n > 0) {
            const glm::dvec3 same = unwrapNear(raw, previousFiltered);
            const glm::dvec3 twin = unwrapNear(twinEulerAngles(settings.seq, raw), previousFiltered);
            filtered = totalChange(twin, previousFiltered) < totalChange(same, previousFiltered) ? twin : same;
        }
        sample.filteredDeg = toDeg(filtered);

        // The lock meter of the gimbal at these angles (lock.h).
        sample.lockDistanceDeg = radToDeg(std::acos(analyseLock(settings.seq, raw).nearness));
        sample.locked = sample.lockDistanceDeg <= settings.marginDeg;
        if (sample.lockDistanceDeg < summary.closestLockDistanceDeg)
            summary.closestLockDistanceDeg = sample.lockDistanceDeg;

        if (n > 0 && angleBetween(track[n - 1].q, input.q) < thresholdRad) {
            for (int k = 0; k < 3; ++k) {
                const double changeRad = wrapAngleRad(raw[k] - previousRaw[k]);
                if (std::abs(changeRad) <= thresholdRad) continue;
                sample.jump = true;
                const TrackJump jump{input.timeS, n, k + 1, radToDeg(changeRad)};
                if (!summary.largestJump || std::abs(jump.changeDeg) > std::abs(summary.largestJump->changeDeg))
                    summary.largestJump = jump;
            }
        }
        if (sample.jump) ++summary.jumps;

        if (sample.locked) {
            if (n > 0 && result.samples.back().locked) {
                summary.lockEvents.back().endS = input.timeS;
                summary.lockEvents.back().lastSample = n;
            } else {
                summary.lockEvents.push_back({input.timeS, input.timeS, n, n});
            }
        }
        result.samples.push_back(sample);
        previousRaw = raw;
        previousFiltered = filtered;
    }
    return result;
}

}  // namespace gimbal
