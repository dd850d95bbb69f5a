#include "app/presets.h"

#include "scene/scene_json.h"

namespace gimbal {

std::string_view presetScene(std::string_view fileName);  // embedded at build time (src/app/CMakeLists.txt)

namespace {

// Lecture order. The same names are embedded by src/app/CMakeLists.txt.
constexpr const char* kPresetFiles[] = {
    "identity.json",
    "lock_xyz.json",
    "sword_example.json",
    "lock_zxz.json",
    "xyz_extrinsic_lock.json",
    "yxz_near_lock.json",
    "lock_sides_differ.json",
    "general.json",
    "zyx_general.json",
    "zyz_general.json",
    "path_euler_vs_slerp.json",
    "path_matrix_lerp.json",
    "path_through_lock.json",
    "path_nlerp_speed.json",
    "path_matrix_lerp_shear.json",
    "optimiser_lock.json",
    "optimiser_harmless.json",
    "aerospace_pitch_lock.json",
};

Result<Scene> parsePreset(const std::string& fileName) {
    const std::string_view text = presetScene(fileName);
    if (text.empty()) return Result<Scene>::failure("preset " + fileName + " is not embedded in this build");
    auto loaded = parseScene(text, "preset " + fileName);
    if (!loaded) return Result<Scene>::failure(loaded.error());
    return Result<Scene>::success(loaded.value().scene);
}

}  // namespace

const std::vector<Preset>& presets() {
    static const std::vector<Preset> list = [] {
        std::vector<Preset> out;
        for (const char* file : kPresetFiles) {
            auto scene = parsePreset(file);
            const std::string stem = std::string(file).substr(0, std::string(file).size() - 5);
            out.push_back({file, scene.ok() && !scene.value().title.empty() ? scene.value().title : stem});
        }
        return out;
    }();
    return list;
}

Result<Scene> loadPreset(std::size_t index) {
    if (index >= presets().size())
        return Result<Scene>::failure("there is no preset " + std::to_string(index + 1) + " (there are " +
                                      std::to_string(presets().size()) + ")");
    return parsePreset(presets()[index].fileName);
}

std::optional<std::size_t> findPreset(std::string_view name) {
    for (std::size_t i = 0; i < presets().size(); ++i) {
        const std::string& file = presets()[i].fileName;
        if (name == file || std::string(name) + ".json" == file) return i;
    }
    return std::nullopt;
}

}  // namespace gimbal
