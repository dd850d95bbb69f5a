// equivalence.h — checks, before any timing, that each benchmarked pair
// computes the same rotation on the benchmark's own inputs.
//
// GLM names its conventions differently from ours (its quat(vec3) and
// eulerAngles are extrinsic xyz, its eulerAngleXYZ and extractEulerAngleXYZ
// intrinsic XYZ), so a pair that looks alike could time different work. Each
// check prints its worst error to stderr.
#pragma once

namespace gimbal::bench {

// True when every pair agrees within its stated tolerance.
bool checkEquivalence();

}  // namespace gimbal::bench
