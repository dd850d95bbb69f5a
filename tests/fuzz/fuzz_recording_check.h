// fuzz_recording_check.h — what every recording read by a fuzz target must
// hold (recording.h): an error is one line starting with the source name; a
// recording has samples, finite times that never decrease, unit
// quaternions, and its analysis (euler_track.h) keys filtered angles that
// make each sample's rotation.
#pragma once

#include "core/euler_track.h"
#include "scene/recording.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

inline void checkRecordingRead(const gimbal::Result<gimbal::Recording>& read, const std::string& source) {
    if (!read.ok()) {
        const std::string& error = read.error();
        if (error.compare(0, source.size() + 1, source + ":") != 0 || error.find('\n') != std::string::npos) {
            std::fprintf(stderr, "bad error message: %s\n", error.c_str());
            std::abort();
        }
        return;
    }
    const auto& samples = read.value().samples;
    if (samples.empty()) {
        std::fprintf(stderr, "a recording without samples\n");
        std::abort();
    }
    for (std::size_t n = 0; n < samples.size(); ++n) {
        const bool timeOk = std::isfinite(samples[n].timeS) && (n == 0 || samples[n].timeS >= samples[n - 1].timeS);
        if (!timeOk || !(std::abs(gimbal::norm(samples[n].q) - 1.0) < 1e-12)) {
            std::fprintf(stderr, "sample %zu: time %g, |q| - 1 = %g\n", n, samples[n].timeS,
                         gimbal::norm(samples[n].q) - 1.0);
            std::abort();
        }
    }
    // The analysis on what was read, for its first thousand samples.
    std::vector<gimbal::TimedQuat> first(
        samples.begin(), samples.begin() + static_cast<long>(std::min<std::size_t>(samples.size(), 1000)));
    const gimbal::EulerTrack track = gimbal::analyseTrack(first, {});
    for (std::size_t n = 0; n < first.size(); ++n) {
        const gimbal::Quat q = gimbal::eulerToQuat({}, gimbal::degToRad(track.samples[n].filteredDeg));
        if (!(gimbal::angleBetween(q, first[n].q) < 1e-6)) {
            std::fprintf(stderr, "sample %zu: the filtered angles make another rotation\n", n);
            std::abort();
        }
    }
}
