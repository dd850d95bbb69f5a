// fuzz_scene.cpp — libFuzzer target for the scene JSON reader (scene_json.h).
//
// Any bytes are handed to parseScene. What must hold: no crash, leak, hang
// or undefined behaviour; an error is one line starting with the source
// name; a scene that loads writes JSON that loads back to the same JSON
// (the writer's exactness, on whatever the reader let through).
#include "scene/scene_json.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const auto loaded = gimbal::parseScene(text, "fuzz.json");
    if (!loaded.ok()) {
        const std::string& error = loaded.error();
        if (error.compare(0, 11, "fuzz.json: ") != 0 || error.find('\n') != std::string::npos) {
            std::fprintf(stderr, "bad error message: %s\n", error.c_str());
            std::abort();
        }
        return 0;
    }
    const std::string written = gimbal::sceneToJson(loaded.value().scene);
    const auto again = gimbal::parseScene(written, "fuzz.json");
    if (!again.ok() || gimbal::sceneToJson(again.value().scene) != written) {
        std::fprintf(stderr, "a loaded scene does not round-trip:\n%s\n%s\n", written.c_str(),
                     again.ok() ? "(different on the second write)" : again.error().c_str());
        std::abort();
    }
    return 0;
}
