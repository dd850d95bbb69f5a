// euler_track.h — a recorded orientation track read as Euler angles: where
// the angles lock and where they jump, and the angles an animation tool's
// Euler filter would key.
//
// Conventions (DESIGN.md, docs/recordings.md):
// - A track is samples (time in seconds, unit quaternion), times not
//   decreasing. Angles are extracted per sample in one sequence (euler.h).
// - Raw angles are quatToEuler's: a1, a3 in (−180°, 180°], a2 in the
//   sequence's range; at the lock a3 = 0.
// - Filtered angles (the "Euler filter"): the first sample's raw angles; then
//   for each sample both Euler solutions of its rotation are considered, the
//   raw one and its twin (a1 + 180°, 180° − a2, a3 + 180° for Tait–Bryan;
//   a1 + 180°, −a2, a3 + 180° for proper sequences), each angle moved by the
//   multiple of 360° that brings it nearest to the previous filtered angle,
//   and the solution whose three angles moved least in total (sum of
//   absolute changes) is kept; the raw one on a tie. Every filtered triple
//   makes the sample's rotation; a2 may leave its raw range (a loop pitches
//   on to 180°).
// - Distance from the lock is lock.h's meter: acos(nearness), the angle
//   between a2 and its lock value (90° − |a2| for Tait–Bryan). A sample is
//   locked when that distance is at most the margin (default 5°); a lock
//   event is a run of locked samples, from the first one's time to the last.
// - A jump: a raw angle changes between two samples by more than the jump
//   threshold (default 30°, the change taken the short way round the circle)
//   while the rotation itself turned by less than the threshold
//   (angleBetween): the angles move where the body hardly does.
// Depends on GLM only.
#pragma once

#include "core/euler.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace gimbal {

struct TimedQuat {
    double timeS = 0.0;
    Quat q{1, 0, 0, 0};  // unit
};

struct TrackSettings {
    EulerSeq seq;  // intrinsic XYZ
    double marginDeg = 5.0;
    double jumpThresholdDeg = 30.0;
};

struct TrackSample {
    double timeS = 0.0;
    glm::dvec3 rawDeg{0.0};
    glm::dvec3 filteredDeg{0.0};
    double lockDistanceDeg = 90.0;
    bool locked = false;  // lockDistanceDeg <= marginDeg
    bool jump = false;  // a raw angle jumped since the previous sample
};

struct LockEvent {
    double startS = 0.0;
    double endS = 0.0;
    std::size_t firstSample = 0;
    std::size_t lastSample = 0;
};

struct TrackJump {
    double timeS = 0.0;  // of the sample after the jump
    std::size_t sample = 0;
    int angle = 1;  // 1, 2 or 3
    double changeDeg = 0.0;  // signed, in (−180°, 180°]
};

struct TrackSummary {
    std::size_t samples = 0;
    std::vector<LockEvent> lockEvents;
    std::size_t jumps = 0;  // samples with a jump
    std::optional<TrackJump> largestJump;
    double closestLockDistanceDeg = 90.0;
};

struct EulerTrack {
    std::vector<TrackSample> samples;
    TrackSummary summary;
};

// The other Euler solution of the same rotation (see above), in radians.
glm::dvec3 twinEulerAngles(const EulerSeq& seq, const glm::dvec3& anglesRad);

// Preconditions: settings' margin and threshold finite and non-negative.
EulerTrack analyseTrack(const std::vector<TimedQuat>& track, const TrackSettings& settings);

}  // namespace gimbal
