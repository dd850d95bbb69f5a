#include "assets/builtin_models.h"

#include <cstdint>
#include <string>
#include <vector>

#include "assets/gltf_loader.h"

namespace gimbal {

std::string_view builtinAsset(std::string_view fileName);  // embedded at build time

Result<Model> loadBuiltinModel(std::string_view fileName) {
    const std::string name(fileName);
    const std::string_view glb = builtinAsset(fileName);
    if (glb.empty()) return Result<Model>::failure(name + " is not embedded in this build");
    const std::vector<std::uint8_t> bytes(glb.begin(), glb.end());
    return loadModelFromMemory(bytes, name, {});
}

Result<Model> loadBuiltinSword() { return loadBuiltinModel("sword.glb"); }

}  // namespace gimbal
