// golden_check — compares a rendered PNG with its golden image.
//
//   golden_check ACTUAL.png GOLDEN.png DIFF.png CHANNEL_TOLERANCE MAX_FRACTION
//
// A pixel differs when any channel differs by more than CHANNEL_TOLERANCE;
// the test fails when more than MAX_FRACTION of the pixels differ, or when
// the sizes differ. On failure the diff image (differing pixels in red over
// a grey copy) is written to DIFF.png and both paths are printed.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "render/image.h"

int main(int argc, char** argv) {
    if (argc != 6) {
        std::fprintf(stderr, "usage: golden_check ACTUAL.png GOLDEN.png DIFF.png CHANNEL_TOLERANCE MAX_FRACTION\n");
        return 2;
    }
    const std::string actualPath = argv[1];
    const std::string goldenPath = argv[2];
    const std::string diffPath = argv[3];
    const int tolerance = std::atoi(argv[4]);
    const double maxFraction = std::atof(argv[5]);

    auto golden = gimbal::readPng(goldenPath);
    if (!golden) {
        std::fprintf(stderr, "golden image missing or unreadable: %s (%s); run scripts/update-goldens\n",
                     goldenPath.c_str(), golden.error().c_str());
        return 1;
    }
    auto actual = gimbal::readPng(actualPath);
    if (!actual) {
        std::fprintf(stderr, "%s\n", actual.error().c_str());
        return 1;
    }
    auto comparison = gimbal::compareImages(actual.value(), golden.value(), tolerance);
    if (!comparison) {
        std::fprintf(stderr, "%s against %s: %s\n", actualPath.c_str(), goldenPath.c_str(),
                     comparison.error().c_str());
        return 1;
    }
    const auto& c = comparison.value();
    std::printf("%s: max channel difference %d, %zu pixels (%.4f%%) over %d (allowed %.4f%%)\n", actualPath.c_str(),
                c.maxChannelDelta, c.pixelsOverTolerance, 100.0 * c.fractionOverTolerance, tolerance,
                100.0 * maxFraction);
    if (c.fractionOverTolerance > maxFraction) {
        auto written = gimbal::writePngAtomic(c.diff, diffPath);
        std::fprintf(stderr, "image differs from its golden\n  actual: %s\n  golden: %s\n  diff:   %s%s\n",
                     actualPath.c_str(), goldenPath.c_str(), diffPath.c_str(),
                     written ? "" : (" (not written: " + written.error() + ")").c_str());
        return 1;
    }
    return 0;
}
