// glb_container.h — the binary glTF (GLB) container, checked before use.
//
// Validated (glTF 2.0 spec, "GLB File Format Specification"): the 12-byte
// header (magic "glTF", version 2, total length within the file and a multiple
// of 4), every chunk header and chunk length inside that total length, chunk
// lengths multiples of 4, chunk 0 of type JSON, chunk 1 (if any) of type BIN.
// Later chunks are ignored, as the spec asks. tinygltf 2.7.0 checks part of
// this itself but only warns on a misaligned JSON chunk; after these checks
// its own ones cannot fail.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace gimbal {
namespace detail {

struct GlbChunks {
    std::uint32_t length = 0;  // the header's total length (≤ the file size)
    const char* json = nullptr;
    std::size_t jsonSize = 0;
    bool hasBin = false;
    std::uint64_t binSize = 0;
};

// True if the bytes start with the GLB magic "glTF".
bool hasGlbMagic(const std::uint8_t* bytes, std::size_t size);

// Returns "" and fills `out` if the container is sound, else the problem.
std::string parseGlb(const std::uint8_t* bytes, std::size_t size, GlbChunks& out);

}  // namespace detail
}  // namespace gimbal
