// glb_writer.cpp — parts into a tinygltf model, through the atomic writer,
// and read back (glb_writer.h).
#include "glb_writer.h"

#include "io/files.h"

#include <glm/common.hpp>
#include <tiny_gltf.h>

#include <cassert>
#include <cstring>
#include <iostream>
#include <sstream>

namespace gimbal {
namespace {

const MaterialSpec& materialFor(const ModelTool& tool, const std::string& part) {
    for (const MaterialSpec& spec : tool.materials) {
        if (part == spec.name) return spec;
    }
    assert(!"every part a tool builds has a material");
    return tool.materials.front();
}

// Appends bytes to the buffer as a new bufferView, starting on a 4-byte
// boundary as the spec requires for float and index data.
int addBufferView(tinygltf::Model& model, const void* data, std::size_t byteLength, int target) {
    std::vector<unsigned char>& bytes = model.buffers[0].data;
    bytes.resize((bytes.size() + 3) / 4 * 4, 0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = bytes.size();
    view.byteLength = byteLength;
    view.target = target;
    const auto* first = static_cast<const unsigned char*>(data);
    bytes.insert(bytes.end(), first, first + byteLength);
    model.bufferViews.push_back(view);
    return int(model.bufferViews.size()) - 1;
}

int addAccessor(tinygltf::Model& model, int bufferView, int componentType, int type, std::size_t count) {
    tinygltf::Accessor accessor;
    accessor.bufferView = bufferView;
    accessor.componentType = componentType;
    accessor.type = type;
    accessor.count = count;
    model.accessors.push_back(accessor);
    return int(model.accessors.size()) - 1;
}

tinygltf::Model toGltf(const ModelTool& tool, const std::vector<MeshPart>& parts) {
    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = std::string("Gimbal Lab ") + tool.program;
    model.buffers.emplace_back();

    tinygltf::Scene scene;
    scene.name = tool.sceneName;
    for (const MeshPart& part : parts) {
        const MaterialSpec& spec = materialFor(tool, part.name);
        tinygltf::Material material;
        material.name = part.name;
        material.pbrMetallicRoughness.baseColorFactor.assign(spec.baseColor.begin(), spec.baseColor.end());
        material.pbrMetallicRoughness.metallicFactor = spec.metallic;
        material.pbrMetallicRoughness.roughnessFactor = spec.roughness;
        model.materials.push_back(material);

        const int positionView = addBufferView(model, part.positions.data(), part.positions.size() * sizeof(glm::vec3),
                                               TINYGLTF_TARGET_ARRAY_BUFFER);
        const int normalView = addBufferView(model, part.normals.data(), part.normals.size() * sizeof(glm::vec3),
                                             TINYGLTF_TARGET_ARRAY_BUFFER);
        const int indexView = addBufferView(model, part.indices.data(), part.indices.size() * sizeof(std::uint16_t),
                                            TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);

        tinygltf::Primitive primitive;
        primitive.mode = TINYGLTF_MODE_TRIANGLES;
        primitive.material = int(model.materials.size()) - 1;
        primitive.attributes["POSITION"] =
            addAccessor(model, positionView, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, part.positions.size());
        primitive.attributes["NORMAL"] =
            addAccessor(model, normalView, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, part.normals.size());
        primitive.indices = addAccessor(model, indexView, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR,
                                        part.indices.size());

        // The spec requires min and max on POSITION; they must equal the
        // stored floats exactly, which converting each float to double keeps.
        tinygltf::Accessor& positions = model.accessors[size_t(primitive.attributes["POSITION"])];
        glm::vec3 lo = part.positions.front();
        glm::vec3 hi = part.positions.front();
        for (const glm::vec3& p : part.positions) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
        positions.minValues = {double(lo.x), double(lo.y), double(lo.z)};
        positions.maxValues = {double(hi.x), double(hi.y), double(hi.z)};

        tinygltf::Mesh mesh;
        mesh.name = part.name;
        mesh.primitives.push_back(primitive);
        model.meshes.push_back(mesh);

        tinygltf::Node node;
        node.name = part.name;
        node.mesh = int(model.meshes.size()) - 1;
        model.nodes.push_back(node);
        scene.nodes.push_back(int(model.nodes.size()) - 1);
    }
    // The buffer's length is the spec's byteLength; keep it a multiple of 4 so
    // it equals the BIN chunk's length.
    model.buffers[0].data.resize((model.buffers[0].data.size() + 3) / 4 * 4, 0);
    model.scenes.push_back(scene);
    model.defaultScene = 0;
    return model;
}

// tinygltf 2.7.0 reports success even when the file could not be opened or
// written (its stream writes are unchecked), so read the file back and check
// that it holds what was meant to be written.
std::string checkWritten(const std::string& path, const tinygltf::Model& expected) {
    const gimbal::FileRead file = gimbal::readRegularFile(path, 64u << 20);
    if (!file.ok()) return path + ": could not be read back: " + file.problem;
    tinygltf::TinyGLTF loader;
    tinygltf::Model loaded;
    std::string err;
    std::string warn;
    if (!loader.LoadBinaryFromMemory(&loaded, &err, &warn, reinterpret_cast<const unsigned char*>(file.bytes.data()),
                                     static_cast<unsigned int>(file.bytes.size()))) {
        return path + ": could not be read back: " + err;
    }
    if (!warn.empty()) return path + ": reading it back warned: " + warn;
    if (loaded.buffers.size() != 1 || loaded.buffers[0].data != expected.buffers[0].data) {
        return path + ": the buffer read back differs from the one written";
    }
    if (loaded.meshes.size() != expected.meshes.size() || loaded.accessors.size() != expected.accessors.size() ||
        loaded.materials.size() != expected.materials.size()) {
        return path + ": the meshes, accessors or materials read back differ";
    }
    return {};
}

}  // namespace

int runModelTool(const ModelTool& tool, int argc, char** argv) {
    if (argc != 2 || std::strcmp(argv[1], "--help") == 0) {
        (argc == 2 ? std::cout : std::cerr) << "usage: " << tool.program << " OUT.glb\n" << tool.description << "\n";
        return argc == 2 ? 0 : 2;
    }
    const std::string path = argv[1];

    const std::vector<MeshPart> parts = tool.build();
    const std::string problems = tool.check(parts);
    if (!problems.empty()) {
        std::cerr << tool.program << ": the generated geometry is wrong:\n" << problems;
        return 1;
    }

    const tinygltf::Model model = toGltf(tool, parts);
    tinygltf::TinyGLTF writer;
    // Into memory, then through the one atomic writer (io/files.h): tinygltf's
    // own file writer opens the path as it is, links and devices included.
    std::ostringstream glb;
    if (!writer.WriteGltfSceneToStream(&model, glb, /*prettyPrint=*/false, /*writeBinary=*/true)) {
        std::cerr << tool.program << ": " << path << ": could not be encoded\n";
        return 1;
    }
    const auto saved = gimbal::writeFileAtomic(path, glb.str());
    if (!saved) {
        std::cerr << tool.program << ": " << path << ": cannot write: " << saved.error() << "\n";
        return 1;
    }
    const std::string written = checkWritten(path, model);
    if (!written.empty()) {
        std::cerr << tool.program << ": " << written << "\n";
        return 1;
    }

    std::size_t total = 0;
    std::cout << path << ":";
    for (const MeshPart& part : parts) {
        std::cout << " " << part.name << " " << part.triangleCount() << ",";
        total += part.triangleCount();
    }
    std::cout << " " << total << " triangles\n";
    return 0;
}

}  // namespace gimbal
