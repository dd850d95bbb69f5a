// timing.h — the small statistics the shells' benchmarks print
// (gimbal-render --bench, gimbal-lab --bench-frames): percentiles of frame
// times and a JSON string escape for the GL renderer's name.
#pragma once

#include <string>
#include <vector>

namespace gimbal {

// The p-quantile (0 ≤ p ≤ 1) of the values, interpolating linearly between
// ranks; 0 for no values.
double percentile(std::vector<double> values, double p);

// `text` as the inside of a JSON string: quotes and backslashes escaped,
// control characters dropped.
std::string jsonEscape(const std::string& text);

}  // namespace gimbal
