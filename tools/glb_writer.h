// glb_writer.h — the one program the model tools share: parts (mesh_builder.h)
// written as a binary glTF, deterministically, and read back.
//
// Layout of the file: one scene, one root node per part without transforms,
// each with its own mesh of one indexed triangle primitive (POSITION and
// NORMAL, 16-bit indices) and its own material; node, mesh and material
// share the part's name. One buffer holds, per part, positions, normals and
// indices, each in its own bufferView with its target. tinygltf writes JSON
// keys in sorted order and every coordinate sits on the 2⁻¹⁶ grid, so the
// bytes are the same on every run and build.
#pragma once

#include "mesh_builder.h"

#include <array>
#include <string>
#include <vector>

namespace gimbal {

struct MaterialSpec {
    const char* name;  // the part it colours
    std::array<double, 4> baseColor;  // linear RGBA, as glTF defines it
    double metallic;
    double roughness;
};

struct ModelTool {
    const char* program;  // "make-sword": the usage line, messages and the file's generator
    const char* sceneName;  // the glTF scene's name
    const char* description;  // the line under the usage
    std::vector<MeshPart> (*build)();
    std::string (*check)(const std::vector<MeshPart>& parts);  // "" when the parts are right
    std::vector<MaterialSpec> materials;  // one for every part
};

// The tool's main: `PROGRAM OUT.glb` builds and checks the parts, writes them
// atomically (io/files.h), reads the file back and prints the triangle
// counts. Returns the exit status: 0, 1 for a failure, 2 for bad arguments.
int runModelTool(const ModelTool& tool, int argc, char** argv);

}  // namespace gimbal
