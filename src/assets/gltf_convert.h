// gltf_convert.h — a parsed, checked tinygltf::Model turned into a Model.
//
// - scene: the default scene, else scene 0, else every root node;
// - node transforms in double: glTF's column-major matrices as they are, TRS
//   as T·R·S with the rotation stored x,y,z,w in glTF (GLM's quaternion
//   constructor takes w first); an iterative traversal, so a deep hierarchy
//   cannot exhaust the stack;
// - each mesh primitive read once (gltf_accessors.h), then placed once per
//   node that uses the mesh; triangle counts after instancing are checked
//   against LoadLimits before any of that output is allocated;
// - positions by the world matrix (results must be finite), normals by its
//   inverse transpose (computed as the cofactor matrix, which stays finite
//   for a zero scale), winding flipped where the determinant is negative;
// - normals missing from the file, or degenerate after a zero scale, are
//   area-weighted smooth normals of the placed triangles; a vertex without
//   any triangle of non-zero area gets +Z, so every normal is unit length;
// - materials: all of them, in file order; base colour textures decoded
//   (PNG or JPEG only, size from the header checked before decoding) for
//   the materials that drawn primitives use.
#pragma once

#include "assets/gltf_loader.h"
#include "assets/model_files.h"

#include <tiny_gltf.h>

#include <cstdint>
#include <string>

namespace gimbal {
namespace detail {

struct ConvertContext {
    const ModelFolder& folder;
    const LoadLimits& limits;
    std::uint64_t& bytesRead;  // all files of the model so far
};

// Fills `out` (warnings included, without the file name). Returns "" or the problem.
std::string convertModel(const tinygltf::Model& gltf, ConvertContext& context, Model& out);

}  // namespace detail
}  // namespace gimbal
