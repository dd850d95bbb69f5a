#include "render/image.h"

#include "io/files.h"

#include <png.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>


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

Result<ImageComparison> compareImages(const Image& a, const Image& b, int channelTolerance) {
    if (a.width != b.width || a.height != b.height) {
        return Result<ImageComparison>::failure("sizes differ: " + std::to_string(a.width) + "x" +
                                                std::to_string(a.height) + " against " + std::to_string(b.width) +
                                                "x" + std::to_string(b.height));
    }
    ImageComparison result;
    result.diff = a;
    const std::size_t pixels = static_cast<std::size_t>(a.width) * static_cast<std::size_t>(a.height);
    for (std::size_t p = 0; p < pixels; ++p) {
        int delta = 0;
        for (std::size_t c = 0; c < 4; ++c) delta = std::max(delta, std::abs(int(a.rgba[4 * p + c]) - int(b.rgba[4 * p + c])));
        result.maxChannelDelta = std::max(result.maxChannelDelta, delta);
        std::uint8_t* out = &result.diff.rgba[4 * p];
        if (delta > channelTolerance) {
            ++result.pixelsOverTolerance;
            out[0] = 255;
            out[1] = out[2] = 0;
        } else {
            const auto grey = static_cast<std::uint8_t>((out[0] + out[1] + out[2]) / 6);
            out[0] = out[1] = out[2] = grey;
        }
        out[3] = 255;
    }
    result.fractionOverTolerance = pixels ? static_cast<double>(result.pixelsOverTolerance) / static_cast<double>(pixels) : 0.0;
    return Result<ImageComparison>::success(std::move(result));
}

}  // namespace gimbal
