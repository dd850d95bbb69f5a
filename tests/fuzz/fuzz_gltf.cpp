// fuzz_gltf.cpp — libFuzzer target for the glTF loader (gltf_loader.h).
//
// The input is a model followed by the files of its folder, all in memory:
//
//   MODEL [ "\n#FILE " NAME "\n" BYTES ]...
//
// The first byte of MODEL picks the name the loader sees (even: "fuzz.glb",
// odd: "fuzz.gltf"), so an input without the GLB magic is read both ways;
// the byte itself is part of the model. Nothing is ever read from disk.
// What must hold: no crash, leak, hang or undefined behaviour, and every
// error is one line that starts with the file's name.
#include "assets/gltf_loader.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

namespace {

constexpr std::string_view kFileMarker = "\n#FILE ";

// Limits a tenth of the defaults: the same checks, but an input claiming a
// big model is refused before it costs the fuzzer seconds and gigabytes.
gimbal::LoadLimits fuzzLimits() {
    gimbal::LoadLimits limits;
    limits.maxFileBytes = 16u * 1024 * 1024;
    limits.maxTotalBytes = 32u * 1024 * 1024;
    limits.maxTriangles = 200'000;
    limits.maxVertices = 200'000;
    limits.maxTextureSize = 2048;
    limits.maxTexturePixels = 4u * 1024 * 1024;
    return limits;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view input(reinterpret_cast<const char*>(data), size);
    std::size_t at = input.find(kFileMarker);
    const std::string_view model = input.substr(0, at);

    gimbal::VirtualFolder folder;
    while (at != std::string_view::npos) {
        const std::size_t nameStart = at + kFileMarker.size();
        const std::size_t nameEnd = input.find('\n', nameStart);
        if (nameEnd == std::string_view::npos) break;
        const std::size_t next = input.find(kFileMarker, nameEnd + 1);
        const std::string_view bytes =
            input.substr(nameEnd + 1, next == std::string_view::npos ? std::string_view::npos : next - nameEnd - 1);
        folder[std::string(input.substr(nameStart, nameEnd - nameStart))] =
            std::vector<std::uint8_t>(bytes.begin(), bytes.end());
        at = next;
    }

    const std::vector<std::uint8_t> bytes(model.begin(), model.end());
    const std::string name = (!bytes.empty() && (bytes[0] & 1u) != 0) ? "fuzz.gltf" : "fuzz.glb";
    const auto result = gimbal::loadModelFromMemory(bytes, name, folder, fuzzLimits());
    if (!result.ok()) {
        const std::string& error = result.error();
        if (error.compare(0, name.size() + 2, name + ": ") != 0 || error.find('\n') != std::string::npos) {
            std::fprintf(stderr, "bad error message: %s\n", error.c_str());
            std::abort();
        }
    }
    return 0;
}
