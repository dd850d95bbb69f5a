// builtin_models.h — the models every program carries: assets/sword.glb, shown
// when no model is named, and assets/aircraft.glb, which a scene names as
// "builtin:aircraft" (scene.h). Both are embedded at build time and loaded
// like any other file.
#pragma once

#include "assets/model.h"
#include "core/result.h"

#include <string_view>

namespace gimbal {

// The embedded model of that file name ("sword.glb", "aircraft.glb"); an
// error naming it when this build does not embed it.
Result<Model> loadBuiltinModel(std::string_view fileName);

Result<Model> loadBuiltinSword();  // loadBuiltinModel("sword.glb")

}  // namespace gimbal
