// third_party.h — the few things our loader needs from the third-party
// translation unit (tinygltf_impl.cpp), which compiles tinygltf and stb_image.
//
// stb_image is compiled there with STB_IMAGE_STATIC, so its symbols stay
// private to that file and cannot clash with Debian's libstb (which ImGui's
// pkg-config pulls into the same programs). These wrappers are the only way
// in. They decode nothing that has not been checked by gltf_loader.cpp first.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace gimbal {
namespace detail {

// Exactly tinygltf 2.7.0's own percent-decoding (dlib::urldecode, which also
// turns '+' into a space). tinygltf passes URIs decoded this way to its file
// callbacks, so the loader uses it to recognise the names tinygltf will ask for.
std::string tinygltfUrlDecode(const std::string& uri);

struct ImageHeader {
    int width = 0;
    int height = 0;
    int channels = 0;
};

// Reads only the image header (stbi_info_from_memory): no pixel allocation.
bool readImageHeader(const std::uint8_t* bytes, std::size_t size, ImageHeader& header);

// Decodes a PNG or JPEG to RGBA8, rows top-down. Call it only for bytes
// that passed image_checks.h (stb_image 2.27 has a known overflow there). No single allocation may
// exceed what an image of the size in its header needs, so a decompression
// bomb fails instead of taking gigabytes. On failure returns false and sets
// `reason` to stb_image's explanation.
bool decodeImageRgba8(const std::uint8_t* bytes, std::size_t size, int& width, int& height,
                      std::vector<std::uint8_t>& rgba, std::string& reason);

}  // namespace detail
}  // namespace gimbal
