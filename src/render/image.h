// image.h — RGBA8 images: PNG read and atomic write, and the comparison the
// golden-image tests use.
//
// Rows are stored top-down, as PNG stores them (OpenGL reads bottom-up: see
// flipRows()). Writing goes to a temporary file in the same folder that is
// renamed over the target, so a reader never sees a partial PNG and a failed
// write leaves any existing file untouched. No GL here.
#pragma once

#include "core/result.h"

#include <cstdint>
#include <string>
#include <vector>

namespace gimbal {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;  // width·height·4 bytes, rows top-down
};

void flipRows(Image& image);

Result<bool> writePngAtomic(const Image& image, const std::string& path);
Result<Image> readPng(const std::string& path);

struct ImageComparison {
    int maxChannelDelta = 0;          // largest |a − b| over all channels
    std::size_t pixelsOverTolerance = 0;
    double fractionOverTolerance = 0.0;
    Image diff;                       // grey copy of a, differing pixels in red
};

// Compares two images of the same size; a pixel differs when any channel
// differs by more than `channelTolerance`.
Result<ImageComparison> compareImages(const Image& a, const Image& b, int channelTolerance);

}  // namespace gimbal
