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

// Pixels read back from GL (rows bottom-up, any alpha: a window's alpha is
// the driver's business) as the image both shells save: rows top-down,
// every pixel opaque.
Image imageFromReadBack(int width, int height, std::vector<std::uint8_t> rgba);

// Encodes and writes through the one atomic writer (io/files.h): refused
// when `path` is not a regular file or is one of `inputs`.
Result<bool> writePngAtomic(const Image& image, const std::string& path, const std::vector<FileIdentity>& inputs = {});
// PNGs larger than this are not read (the goldens are well under 1 MiB).
inline constexpr std::uint64_t kMaxPngBytes = 256u * 1024u * 1024u;
Result<Image> readPng(const std::string& path);

// The golden rule: when a render counts as the same picture as its golden.
// Tested by mutation in tests/render/test_golden_rule.cpp and stated with its
// reasons in docs/rendering.md. Each bound answers one kind of regression:
// - a pixel differs when a channel differs by more than `channelTolerance`
//   (llvmpipe on another CPU rounds lighting and edges by a level or two);
// - at most `maxFraction` of all pixels may differ (a moved ring, a new
//   picture);
// - at most `maxPixelsPerTile` of the pixels of any tile of `tile`×`tile` may
//   differ (a 12×12 block, a removed label or marker, a changed digit: all
//   local, all far under the image-wide fraction);
// - the mean |difference| of each channel over each of the blocks of a
//   `blocks`×`blocks` grid may not exceed `maxBlockMeanDelta` (a ring's
//   colour moved by 6 levels, the whole image 2 % darker: changes under the
//   channel tolerance that every pixel of a region shares).
struct GoldenRule {
    int channelTolerance = 8;
    double maxFraction = 0.001;
    int tile = 32;
    int maxPixelsPerTile = 16;
    int blocks = 4;
    double maxBlockMeanDelta = 0.05;
};

// Named rules, for golden_check --rule NAME; "default" is GoldenRule{}.
// Each widens the default only where a measurement showed it must, and says
// by how much (tests/web/test_page.py, 960x540, the 18 scenes and 18 tour
// steps):
// - "web": the page (src/web) in headless Chromium's SwiftShader against
//   its own goldens (tests/golden/web): the same rasteriser on both sides,
//   so the default rule, unwidened. Measured: two runs of the same page,
//   each in a Chromium of its own, were byte-identical in all 36 shots
//   (max channel difference 0).
// - "web-desktop": the page against the desktop goldens of the same scene
//   with the panel (tests/golden/NAME_ui.png, gimbal-render on llvmpipe), a
//   cross-check that the page draws the same picture. The test paints over,
//   in both, what differs by design: the panel's File row (the page names
//   the opened file and says "Open…") and, in tour steps, the "Step N / 18"
//   badge with the title it shortens. Two rasterisers draw the rest.
//   Measured maxima over the 36, each bound 1.5 times its maximum: 162
//   pixels over the tolerance (0.031 %, xyz_extrinsic_lock), so 0.05 %; 54
//   in one tile (lock_xyz and xyz_extrinsic_lock: the α slider's grab at
//   20° one pixel further left, 2 columns of 27 rows; edge pixels alone
//   reach 19, sword_example), so 81; block means up to 0.395
//   (path_nlerp_speed: the Path tab's widgets one level apart over a whole
//   block, and edges), so 0.6. The channel tolerance stays 8 (edge pixels
//   differ by up to 242).
// Returns nullptr for an unknown name.
const GoldenRule* namedGoldenRule(const std::string& name);
// The names namedGoldenRule knows, for a usage line: "default, web, ...".
std::string goldenRuleNames();

struct ImageComparison {
    int maxChannelDelta = 0;  // largest |a − b| over all channels
    std::size_t pixelsOverTolerance = 0;
    double fractionOverTolerance = 0.0;
    int worstTilePixels = 0;  // differing pixels in the worst tile
    int worstTileX = 0;  // its top-left corner
    int worstTileY = 0;
    double worstBlockMeanDelta = 0.0;  // largest mean |a − b| of one channel over one block
    Image diff;  // grey copy of a, differing pixels in red, the worst tile outlined

    bool passes(const GoldenRule& rule) const;
    // The figures and, when it fails, which bound: one line.
    std::string summary(const GoldenRule& rule) const;
};

// Compares two images of the same size under `rule`.
Result<ImageComparison> compareImages(const Image& a, const Image& b, const GoldenRule& rule = {});

}  // namespace gimbal
