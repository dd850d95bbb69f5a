// image.h — RGBA8 images: PNG read and atomic write, and the comparison the
// golden-image tests use.
//
// Rows are stored top-down, as PNG stores them (OpenGL reads bottom-up: see
// flipRows()). Writing goes to a temporary file in the same folder that is
// renamed over the target, so a reader never sees a partial PNG and a failed
// write leaves any existing file untouched. No GL here.
#pragma once

#include "core/result.h"
#include "io/files.h"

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

// Encodes and writes through the one atomic writer (io/files.h): refused
// when `path` is not a regular file or is one of `inputs`.
Result<bool> writePngAtomic(const Image& image, const std::string& path, const std::vector<FileIdentity>& inputs = {});
// PNGs larger than this are not read (the goldens are well under 1 MiB).
inline constexpr std::uint64_t kMaxPngBytes = 256u * 1024u * 1024u;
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
