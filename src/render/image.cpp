#include "render/image.h"

#include "io/files.h"

#include <png.h>

#include <algorithm>
#include <cassert>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <utility>

namespace gimbal {

void flipRows(Image& image) {
    const std::size_t rowBytes = static_cast<std::size_t>(image.width) * 4;
    std::vector<std::uint8_t> row(rowBytes);
    for (int y = 0; y < image.height / 2; ++y) {
        std::uint8_t* top = image.rgba.data() + static_cast<std::size_t>(y) * rowBytes;
        std::uint8_t* bottom = image.rgba.data() + static_cast<std::size_t>(image.height - 1 - y) * rowBytes;
        std::memcpy(row.data(), top, rowBytes);
        std::memcpy(top, bottom, rowBytes);
        std::memcpy(bottom, row.data(), rowBytes);
    }
}

Image imageFromReadBack(int width, int height, std::vector<std::uint8_t> rgba) {
    Image image;
    image.width = width;
    image.height = height;
    image.rgba = std::move(rgba);
    flipRows(image);
    for (std::size_t p = 3; p < image.rgba.size(); p += 4) image.rgba[p] = 255;
    return image;
}

Result<bool> writePngAtomic(const Image& image, const std::string& path, const std::vector<FileIdentity>& inputs) {
    png_image png;
    std::memset(&png, 0, sizeof png);
    png.version = PNG_IMAGE_VERSION;
    png.width = static_cast<png_uint_32>(image.width);
    png.height = static_cast<png_uint_32>(image.height);
    png.format = PNG_FORMAT_RGBA;
    png_alloc_size_t size = 0;
    if (!png_image_write_to_memory(&png, nullptr, &size, 0, image.rgba.data(), 0, nullptr))
        return Result<bool>::failure(path + ": cannot encode PNG: " + png.message);
    std::vector<std::uint8_t> bytes(size);
    if (!png_image_write_to_memory(&png, bytes.data(), &size, 0, image.rgba.data(), 0, nullptr))
        return Result<bool>::failure(path + ": cannot encode PNG: " + png.message);

    auto written = writeFileAtomic(
        path, std::string_view(reinterpret_cast<const char*>(bytes.data()), static_cast<std::size_t>(size)), inputs);
    if (!written) return Result<bool>::failure(path + ": cannot write: " + written.error());
    return Result<bool>::success(true);
}

Result<Image> readPng(const std::string& path) {
    const FileRead file = readRegularFile(path, kMaxPngBytes);
    if (!file.ok()) return Result<Image>::failure(path + ": cannot read PNG: " + file.problem);
    png_image png;
    std::memset(&png, 0, sizeof png);
    png.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_memory(&png, file.bytes.data(), file.bytes.size()))
        return Result<Image>::failure(path + ": cannot read PNG: " + png.message);
    png.format = PNG_FORMAT_RGBA;
    Image image;
    image.width = static_cast<int>(png.width);
    image.height = static_cast<int>(png.height);
    image.rgba.resize(PNG_IMAGE_SIZE(png));
    if (!png_image_finish_read(&png, nullptr, image.rgba.data(), 0, nullptr)) {
        png_image_free(&png);
        return Result<Image>::failure(path + ": cannot decode PNG: " + png.message);
    }
    return Result<Image>::success(std::move(image));
}

Result<ImageComparison> compareImages(const Image& a, const Image& b, const GoldenRule& rule) {
    if (a.width != b.width || a.height != b.height) {
        return Result<ImageComparison>::failure("sizes differ: " + std::to_string(a.width) + "x" +
                                                std::to_string(a.height) + " against " + std::to_string(b.width) + "x" +
                                                std::to_string(b.height));
    }
    assert(rule.tile > 0 && rule.blocks > 0);
    ImageComparison result;
    result.diff = a;
    const int tilesX = (a.width + rule.tile - 1) / rule.tile;
    const int tilesY = (a.height + rule.tile - 1) / rule.tile;
    std::vector<int> tileCounts(static_cast<std::size_t>(tilesX) * static_cast<std::size_t>(tilesY), 0);
    // Per block and channel: the sum of |a − b|, and the pixel count.
    const std::size_t blockCount = static_cast<std::size_t>(rule.blocks) * static_cast<std::size_t>(rule.blocks);
    std::vector<double> blockSums(blockCount * 3, 0.0);
    std::vector<std::size_t> blockPixels(blockCount, 0);
    for (int y = 0; y < a.height; ++y) {
        const std::size_t blockRow = static_cast<std::size_t>(y * rule.blocks / a.height);
        for (int x = 0; x < a.width; ++x) {
            const std::size_t p =
                static_cast<std::size_t>(y) * static_cast<std::size_t>(a.width) + static_cast<std::size_t>(x);
            const std::size_t block =
                blockRow * static_cast<std::size_t>(rule.blocks) + static_cast<std::size_t>(x * rule.blocks / a.width);
            int delta = 0;
            for (std::size_t c = 0; c < 4; ++c) {
                const int d = std::abs(int(a.rgba[4 * p + c]) - int(b.rgba[4 * p + c]));
                delta = std::max(delta, d);
                if (c < 3) blockSums[3 * block + c] += d;
            }
            ++blockPixels[block];
            result.maxChannelDelta = std::max(result.maxChannelDelta, delta);
            std::uint8_t* out = &result.diff.rgba[4 * p];
            if (delta > rule.channelTolerance) {
                ++result.pixelsOverTolerance;
                ++tileCounts[static_cast<std::size_t>(y / rule.tile) * static_cast<std::size_t>(tilesX) +
                             static_cast<std::size_t>(x / rule.tile)];
                out[0] = 255;
                out[1] = out[2] = 0;
            } else {
                const auto grey = static_cast<std::uint8_t>((out[0] + out[1] + out[2]) / 6);
                out[0] = out[1] = out[2] = grey;
            }
            out[3] = 255;
        }
    }
    const std::size_t pixels = static_cast<std::size_t>(a.width) * static_cast<std::size_t>(a.height);
    result.fractionOverTolerance =
        pixels ? static_cast<double>(result.pixelsOverTolerance) / static_cast<double>(pixels) : 0.0;
    for (int ty = 0; ty < tilesY; ++ty) {
        for (int tx = 0; tx < tilesX; ++tx) {
            const int count = tileCounts[static_cast<std::size_t>(ty) * static_cast<std::size_t>(tilesX) +
                                         static_cast<std::size_t>(tx)];
            if (count > result.worstTilePixels) {
                result.worstTilePixels = count;
                result.worstTileX = tx * rule.tile;
                result.worstTileY = ty * rule.tile;
            }
        }
    }
    for (std::size_t block = 0; block < blockCount; ++block) {
        if (blockPixels[block] == 0) continue;
        for (std::size_t c = 0; c < 3; ++c)
            result.worstBlockMeanDelta = std::max(result.worstBlockMeanDelta,
                                                  blockSums[3 * block + c] / static_cast<double>(blockPixels[block]));
    }
    // The worst tile outlined in yellow in the diff, where a local change is.
    if (result.worstTilePixels > 0) {
        for (int i = 0; i < rule.tile; ++i) {
            for (const auto& [x, y] : {std::pair{result.worstTileX + i, result.worstTileY},
                                       std::pair{result.worstTileX + i, result.worstTileY + rule.tile - 1},
                                       std::pair{result.worstTileX, result.worstTileY + i},
                                       std::pair{result.worstTileX + rule.tile - 1, result.worstTileY + i}}) {
                if (x < 0 || y < 0 || x >= a.width || y >= a.height) continue;
                std::uint8_t* out =
                    &result.diff.rgba[4 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(a.width) +
                                           static_cast<std::size_t>(x))];
                out[0] = out[1] = 255;
                out[2] = 0;
            }
        }
    }
    return Result<ImageComparison>::success(std::move(result));
}

namespace {

struct NamedRule {
    const char* name;
    GoldenRule rule;
};

// The figures and their measurements are in image.h, beside GoldenRule.
const NamedRule kNamedRules[] = {
    {"default", GoldenRule{}},
    {"web", GoldenRule{}},
    {"web-desktop", GoldenRule{8, 0.0005, 32, 81, 4, 0.6}},
};

}  // namespace

const GoldenRule* namedGoldenRule(const std::string& name) {
    for (const auto& named : kNamedRules) {
        if (name == named.name) return &named.rule;
    }
    return nullptr;
}

std::string goldenRuleNames() {
    std::string names;
    for (const auto& named : kNamedRules) {
        if (!names.empty()) names += ", ";
        names += named.name;
    }
    return names;
}

bool ImageComparison::passes(const GoldenRule& rule) const {
    return fractionOverTolerance <= rule.maxFraction && worstTilePixels <= rule.maxPixelsPerTile &&
           worstBlockMeanDelta <= rule.maxBlockMeanDelta;
}

std::string ImageComparison::summary(const GoldenRule& rule) const {
    char line[512];
    std::snprintf(line, sizeof line,
                  "max channel difference %d; %zu pixels (%.4f%%) over %d (allowed %.4f%%); worst %dx%d tile at "
                  "(%d, %d): %d pixels over (allowed %d); worst block mean difference %.4f (allowed %.4f)",
                  maxChannelDelta, pixelsOverTolerance, 100.0 * fractionOverTolerance, rule.channelTolerance,
                  100.0 * rule.maxFraction, rule.tile, rule.tile, worstTileX, worstTileY, worstTilePixels,
                  rule.maxPixelsPerTile, worstBlockMeanDelta, rule.maxBlockMeanDelta);
    std::string text = line;
    if (fractionOverTolerance > rule.maxFraction) text += "; FAILS: too many pixels differ";
    if (worstTilePixels > rule.maxPixelsPerTile) text += "; FAILS: a local change";
    if (worstBlockMeanDelta > rule.maxBlockMeanDelta) text += "; FAILS: a shift shared by a whole region";
    return text;
}

}  // namespace gimbal
