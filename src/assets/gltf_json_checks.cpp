// gltf_json_checks.cpp — the raw-JSON checks listed in gltf_json_checks.h.
//
// Messages read `ELEMENT PROPERTY PROBLEM` ("node 2 rotation is not a finite
// unit quaternion"), or `ELEMENT: uri "..." PROBLEM` for URIs.
#include "assets/gltf_json_checks.h"

#include "assets/json_guard.h"
#include "assets/third_party.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <set>

namespace gimbal {
namespace detail {
namespace {

using json = nlohmann::json;

constexpr std::int64_t kMaxInt = std::numeric_limits<std::int32_t>::max();
constexpr std::int64_t kMinInt = std::numeric_limits<std::int32_t>::min();

// How far a node rotation's length may be from 1. Exporters write float32
// quaternions normalised in float (error ~1e-7), some rounded to 5 or 6
// decimals; 1e-3 accepts those and still refuses one nobody normalised.
constexpr double kUnitQuaternionTolerance = 1e-3;
// How far a node matrix's last row may be from (0, 0, 0, 1).
constexpr double kAffineTolerance = 1e-6;

// glTF 2.0 component types; 5124 (INT) and 5130 (DOUBLE), which tinygltf
// accepts, are not among them.
constexpr std::uint64_t kComponentTypes[] = {5120, 5121, 5122, 5123, 5125, 5126};
constexpr const char* kAccessorTypes[] = {"SCALAR", "VEC2", "VEC3", "VEC4", "MAT2", "MAT3", "MAT4"};

const char* const kDataUriBufferHeaders[] = {"data:application/octet-stream;base64,",
                                             "data:application/gltf-buffer;base64,"};

struct ArrayName {
    const char* plural;
    const char* singular;
};
constexpr ArrayName kArrays[] = {
    {"buffers", "buffer"},     {"bufferViews", "bufferView"}, {"accessors", "accessor"},
    {"meshes", "mesh"},        {"nodes", "node"},             {"scenes", "scene"},
    {"materials", "material"}, {"textures", "texture"},       {"images", "image"}};

std::string label(const char* kind, std::size_t index) {
    return std::string(kind) + " " + std::to_string(index);
}

std::string countText(std::size_t count, const char* plural) {
    const char* singular = plural;
    for (const ArrayName& a : kArrays) {
        if (std::strcmp(a.plural, plural) == 0) singular = a.singular;
    }
    if (count == 0) return std::string("there are no ") + plural;
    if (count == 1) return std::string("there is 1 ") + singular;
    return "there are " + std::to_string(count) + " " + plural;
}

const json& member(const json& doc, const char* key) {
    static const json kEmpty = json::array();
    const auto it = doc.find(key);
    return it == doc.end() ? kEmpty : *it;
}

// Finds an integer that tinygltf would narrow to int; `path` then names it.
// Recursion is bounded by the depth check that ran before parsing.
bool findWideInteger(const json& value, std::string& path, std::string& number) {
    if (value.is_number_integer()) {
        const bool wide = value.is_number_unsigned()
                              ? value.get<std::uint64_t>() > static_cast<std::uint64_t>(kMaxInt)
                              : value.get<std::int64_t>() < kMinInt;
        if (wide) number = value.dump();
        return wide;
    }
    const auto join = [](const std::string& head, const std::string& tail) {
        return tail.empty() || tail[0] == '[' ? head + tail : head + "." + tail;
    };
    if (value.is_object()) {
        for (auto it = value.begin(); it != value.end(); ++it) {
            // Free-form data and number arrays: never read as indices.
            const std::string& key = it.key();
            if (key == "extras" || key == "extensions" || key == "min" || key == "max") continue;
            if (findWideInteger(it.value(), path, number)) {
                path = join(printable(key, 40), path);
                return true;
            }
        }
    } else if (value.is_array()) {
        for (std::size_t i = 0; i < value.size(); ++i) {
            if (findWideInteger(value[i], path, number)) {
                path = join("[" + std::to_string(i) + "]", path);
                return true;
            }
        }
    }
    return false;
}

// A non-negative integer member. `present` tells whether it was there.
std::string getUnsigned(const json& obj, const char* key, const std::string& where,
                        bool required, std::uint64_t& value, bool& present) {
    present = false;
    const auto it = obj.find(key);
    if (it == obj.end()) return required ? where + " " + key + " is missing" : std::string();
    if (!it->is_number_unsigned()) {
        return where + " " + key + " must be a non-negative integer, got " + printableJson(*it);
    }
    value = it->get<std::uint64_t>();
    present = true;
    return {};
}

// An index into a top-level array of `count` elements; -1 when absent.
std::string getIndex(const json& obj, const char* key, const std::string& where,
                     const std::string& what, std::size_t count, const char* plural, bool required,
                     std::int64_t& index) {
    index = -1;
    std::uint64_t value = 0;
    bool present = false;
    if (auto e = getUnsigned(obj, key, where, required, value, present); !e.empty()) return e;
    if (!present) return {};
    if (value >= count) {
        return where + " " + what + " " + std::to_string(value) + " does not exist (" +
               countText(count, plural) + ")";
    }
    index = static_cast<std::int64_t>(value);
    return {};
}

// An optional array of exactly n finite numbers; `out` stays empty if absent.
std::string getNumbers(const json& obj, const char* key, const std::string& where, std::size_t n,
                       std::vector<double>& out) {
    out.clear();
    const auto it = obj.find(key);
    if (it == obj.end()) return {};
    const std::string shape = where + " " + key + " must be an array of " + std::to_string(n) +
                              " numbers, got " + printableJson(*it);
    if (!it->is_array() || it->size() != n) return shape;
    for (const json& x : *it) {
        if (!x.is_number()) return shape;
        const double d = x.get<double>();
        if (!std::isfinite(d)) return where + " " + key + " is not finite";
        out.push_back(d);
    }
    return {};
}

std::string getOptionalNumber(const json& obj, const char* key, const std::string& where) {
    const auto it = obj.find(key);
    if (it == obj.end()) return {};
    if (!it->is_number() || !std::isfinite(it->get<double>())) {
        return where + " " + key + " must be a finite number, got " + printableJson(*it);
    }
    return {};
}

std::string quoted(const std::string& uri) { return "\"" + printable(uri, 80) + "\""; }

// Decoded size of a base64 payload, as tinygltf's decoder would produce it;
// "" or the problem.
std::string base64Size(const std::string& payload, std::uint64_t& size) {
    std::size_t n = payload.size();
    std::size_t padding = 0;
    while (n > 0 && payload[n - 1] == '=' && padding < 2) {
        --n;
        ++padding;
    }
    for (std::size_t i = 0; i < n; ++i) {
        const char c = payload[i];
        const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                        c == '+' || c == '/';
        if (!ok) return "is not valid base64 (character " + std::to_string(i) + ")";
    }
    if (n % 4 == 1 || (padding > 0 && (n + padding) % 4 != 0)) return "is not valid base64 (length)";
    size = n / 4 * 3 + (n % 4 == 0 ? 0 : n % 4 - 1);
    return {};
}

struct BufferFields {
    std::uint64_t byteLength = 0;
};

struct ViewFields {
    std::int64_t buffer = -1;
    std::uint64_t byteOffset = 0;
    std::uint64_t byteLength = 0;
};

class Checker {
public:
    Checker(const json& doc, const GltfSource& source, const ModelFolder& folder,
            const LoadLimits& limits, CheckedFiles& files)
        : doc_(doc), source_(source), folder_(folder), limits_(limits), files_(files) {}

    std::string run() {
        if (!doc_.is_object()) return "the JSON is not an object";
        if (auto e = checkAsset(); !e.empty()) return e;
        if (auto e = checkRequiredExtensions(); !e.empty()) return e;
        {
            std::string path;
            std::string number;
            if (findWideInteger(doc_, path, number)) {
                return "JSON at " + path + ": integer " + number +
                       " is out of range (glTF indices, counts and sizes fit in 31 bits)";
            }
        }
        for (const ArrayName& a : kArrays) {
            const json& array = member(doc_, a.plural);
            if (!array.is_array()) return std::string("\"") + a.plural + "\" must be an array";
            for (std::size_t i = 0; i < array.size(); ++i) {
                if (!array[i].is_object()) return label(a.singular, i) + " must be a JSON object";
            }
        }
        if (auto e = checkBufferFields(); !e.empty()) return e;
        if (auto e = checkBufferViewFields(); !e.empty()) return e;
        if (auto e = checkImages(); !e.empty()) return e;
        if (auto e = checkBufferViewRanges(); !e.empty()) return e;
        if (auto e = checkAccessors(); !e.empty()) return e;
        if (auto e = checkMeshes(); !e.empty()) return e;
        if (auto e = checkNodes(); !e.empty()) return e;
        if (auto e = checkScenes(); !e.empty()) return e;
        if (auto e = checkMaterials(); !e.empty()) return e;
        if (auto e = checkTextures(); !e.empty()) return e;
        // Last, once everything else is known to be sound: the only step
        // that reads files.
        return checkBufferSources();
    }

private:
    const json& array(const char* key) const { return member(doc_, key); }
    std::size_t count(const char* key) const { return array(key).size(); }

    std::string checkAsset() const {
        const auto asset = doc_.find("asset");
        if (asset == doc_.end() || !asset->is_object()) return "asset is missing";
        const auto version = asset->find("version");
        if (version == asset->end() || !version->is_string()) return "asset version is missing";
        const std::string v = version->get<std::string>();
        if (v.compare(0, 2, "2.") != 0) {
            return "asset version " + quoted(v) + " is not supported (glTF 2.0 only)";
        }
        return {};
    }

    std::string checkRequiredExtensions() const {
        const auto it = doc_.find("extensionsRequired");
        if (it == doc_.end()) return {};
        if (!it->is_array()) return "extensionsRequired must be an array";
        for (const json& name : *it) {
            if (!name.is_string()) return "extensionsRequired must hold strings";
            return "requires the extension " + quoted(name.get<std::string>()) +
                   ", which this loader does not support";
        }
        return {};
    }

    std::string checkBufferFields() {
        const json& buffers = array("buffers");
        for (std::size_t i = 0; i < buffers.size(); ++i) {
            const std::string where = label("buffer", i);
            BufferFields fields;
            bool present = false;
            if (auto e = getUnsigned(buffers[i], "byteLength", where, true, fields.byteLength,
                                     present);
                !e.empty()) {
                return e;
            }
            if (fields.byteLength == 0) return where + " byteLength must be at least 1";
            const auto uri = buffers[i].find("uri");
            if (uri != buffers[i].end() && !uri->is_string()) return where + " uri must be a string";
            buffers_.push_back(fields);
        }
        return {};
    }

    std::string checkBufferViewFields() {
        const json& views = array("bufferViews");
        for (std::size_t i = 0; i < views.size(); ++i) {
            const json& v = views[i];
            const std::string where = label("bufferView", i);
            ViewFields fields;
            bool present = false;
            if (auto e = getIndex(v, "buffer", where, "buffer", buffers_.size(), "buffers", true,
                                  fields.buffer);
                !e.empty()) {
                return e;
            }
            if (auto e = getUnsigned(v, "byteOffset", where, false, fields.byteOffset, present);
                !e.empty()) {
                return e;
            }
            if (auto e = getUnsigned(v, "byteLength", where, true, fields.byteLength, present);
                !e.empty()) {
                return e;
            }
            if (fields.byteLength == 0) return where + " byteLength must be at least 1";
            std::uint64_t stride = 0;
            if (auto e = getUnsigned(v, "byteStride", where, false, stride, present); !e.empty()) {
                return e;
            }
            if (present && (stride < 4 || stride > 252 || stride % 4 != 0)) {
                return where + " byteStride " + std::to_string(stride) +
                       " must be a multiple of 4 from 4 to 252";
            }
            views_.push_back(fields);
        }
        return {};
    }

    // "" if bufferView `v` lies inside its buffer (by the declared
    // byteLength, which checkBufferSources holds to the real data).
    std::string viewRange(std::size_t v, const std::string& where) const {
        const ViewFields& view = views_[v];
        const std::uint64_t bufferLength = buffers_[static_cast<std::size_t>(view.buffer)].byteLength;
        // Both terms are below 2^31 (findWideInteger), so the sum cannot wrap.
        const std::uint64_t end = view.byteOffset + view.byteLength;
        if (end > bufferLength) {
            return where + " (bytes " + std::to_string(view.byteOffset) + " to " +
                   std::to_string(end) + ") runs past buffer " + std::to_string(view.buffer) +
                   " (" + byteCount(bufferLength) + ")";
        }
        return {};
    }

    std::string checkImages() const {
        const json& images = array("images");
        for (std::size_t i = 0; i < images.size(); ++i) {
            const json& image = images[i];
            const std::string where = label("image", i);
            const auto uri = image.find("uri");
            const bool hasView = image.contains("bufferView");
            if ((uri != image.end()) == hasView) return where + " needs exactly one of uri and bufferView";
            if (hasView) {
                std::int64_t view = -1;
                if (auto e = getIndex(image, "bufferView", where, "bufferView", views_.size(),
                                      "bufferViews", true, view);
                    !e.empty()) {
                    return e;
                }
                // tinygltf hands &buffer.data[byteOffset] and byteLength to
                // the image loader unchecked: this is what keeps it in bounds.
                if (auto e = viewRange(static_cast<std::size_t>(view),
                                       where + ": bufferView " + std::to_string(view));
                    !e.empty()) {
                    return e;
                }
                continue;
            }
            if (!uri->is_string()) return where + " uri must be a string";
            const std::string text = uri->get<std::string>();
            // Data URIs are decoded by tinygltf; their format is checked
            // when (and if) a material uses the image.
            if (isDataUri(text)) continue;
            std::string relPath;
            if (auto problem = resolveRelativeUri(text, relPath); !problem.empty()) {
                return where + ": uri " + quoted(text) + " " + problem;
            }
        }
        return {};
    }

    std::string checkBufferViewRanges() const {
        for (std::size_t v = 0; v < views_.size(); ++v) {
            if (auto e = viewRange(v, label("bufferView", v)); !e.empty()) return e;
        }
        return {};
    }

    std::string checkAccessors() {
        const json& accessors = array("accessors");
        for (std::size_t i = 0; i < accessors.size(); ++i) {
            const json& a = accessors[i];
            const std::string where = label("accessor", i);
            std::int64_t view = -1;
            if (auto e = getIndex(a, "bufferView", where, "bufferView", views_.size(), "bufferViews",
                                  false, view);
                !e.empty()) {
                return e;
            }
            accessorHasView_.push_back(view >= 0);
            std::uint64_t value = 0;
            bool present = false;
            if (auto e = getUnsigned(a, "byteOffset", where, false, value, present); !e.empty()) {
                return e;
            }
            if (auto e = getUnsigned(a, "componentType", where, true, value, present); !e.empty()) {
                return e;
            }
            bool known = false;
            for (const std::uint64_t t : kComponentTypes) known = known || t == value;
            if (!known) {
                return where + " componentType " + std::to_string(value) +
                       " is not a glTF 2.0 component type";
            }
            if (auto e = getUnsigned(a, "count", where, true, value, present); !e.empty()) return e;
            if (value == 0) return where + " count must be at least 1";
            const auto type = a.find("type");
            if (type == a.end()) return where + " type is missing";
            bool typeKnown = false;
            for (const char* t : kAccessorTypes) typeKnown = typeKnown || (type->is_string() && *type == t);
            if (!typeKnown) {
                return where + " type " + printableJson(*type) +
                       " must be one of SCALAR, VEC2, VEC3, VEC4, MAT2, MAT3, MAT4";
            }
            const auto normalized = a.find("normalized");
            if (normalized != a.end() && !normalized->is_boolean()) {
                return where + " normalized must be true or false";
            }
            const auto sparse = a.find("sparse");
            if (sparse != a.end() && !sparse->is_object()) return where + " sparse must be an object";
        }
        return {};
    }

    std::string checkMeshes() const {
        const json& meshes = array("meshes");
        for (std::size_t m = 0; m < meshes.size(); ++m) {
            const auto primitives = meshes[m].find("primitives");
            if (primitives == meshes[m].end() || !primitives->is_array() || primitives->empty()) {
                return label("mesh", m) + " primitives must be a non-empty array";
            }
            for (std::size_t p = 0; p < primitives->size(); ++p) {
                const json& primitive = (*primitives)[p];
                const std::string where = label("mesh", m) + " primitive " + std::to_string(p);
                if (!primitive.is_object()) return where + " must be a JSON object";
                // tinygltf silently drops a primitive without attributes,
                // which would renumber the ones after it.
                const auto attributes = primitive.find("attributes");
                if (attributes == primitive.end() || !attributes->is_object()) {
                    return where + " has no attributes";
                }
                std::int64_t index = -1;
                for (auto it = attributes->begin(); it != attributes->end(); ++it) {
                    const std::string what = printable(it.key(), 40) + " accessor";
                    if (auto e = getIndex(*attributes, it.key().c_str(), where + ":", what,
                                          count("accessors"), "accessors", true, index);
                        !e.empty()) {
                        return e;
                    }
                }
                if (auto e = getIndex(primitive, "indices", where + ":", "indices accessor",
                                      count("accessors"), "accessors", false, index);
                    !e.empty()) {
                    return e;
                }
                // tinygltf refuses this too, but without saying which mesh.
                if (index >= 0 && !accessorHasView_[static_cast<std::size_t>(index)]) {
                    return where + ": indices accessor " + std::to_string(index) + " has no bufferView";
                }
                if (auto e = getIndex(primitive, "material", where, "material", count("materials"),
                                      "materials", false, index);
                    !e.empty()) {
                    return e;
                }
                std::uint64_t mode = 4;
                bool present = false;
                if (auto e = getUnsigned(primitive, "mode", where, false, mode, present); !e.empty()) {
                    return e;
                }
                if (mode > 6) {
                    return where + " mode " + std::to_string(mode) +
                           " is not a glTF primitive mode (0 to 6)";
                }
            }
        }
        return {};
    }

    std::string checkNodeTransform(const json& node, const std::string& where) const {
        std::vector<double> matrix, translation, rotation, scale;
        if (auto e = getNumbers(node, "matrix", where, 16, matrix); !e.empty()) return e;
        if (auto e = getNumbers(node, "translation", where, 3, translation); !e.empty()) return e;
        if (auto e = getNumbers(node, "rotation", where, 4, rotation); !e.empty()) return e;
        if (auto e = getNumbers(node, "scale", where, 3, scale); !e.empty()) return e;
        // tinygltf would keep the matrix and drop the rest without a word.
        if (!matrix.empty() && (!translation.empty() || !rotation.empty() || !scale.empty())) {
            return where + " has both a matrix and translation/rotation/scale";
        }
        if (!rotation.empty()) {
            double sum = 0.0;
            for (const double r : rotation) sum += r * r;
            const double length = std::sqrt(sum);
            if (!std::isfinite(length) || std::abs(length - 1.0) > kUnitQuaternionTolerance) {
                char text[32];
                std::snprintf(text, sizeof text, "%g", length);
                return where + " rotation is not a finite unit quaternion (its length is " +
                       text + ")";
            }
        }
        if (!matrix.empty()) {
            // Column-major: the last row is elements 3, 7, 11, 15.
            if (std::abs(matrix[3]) > kAffineTolerance || std::abs(matrix[7]) > kAffineTolerance ||
                std::abs(matrix[11]) > kAffineTolerance ||
                std::abs(matrix[15] - 1.0) > kAffineTolerance) {
                return where + " matrix is not affine (its last row must be 0 0 0 1)";
            }
        }
        return {};
    }

    std::string checkNodes() {
        const json& nodes = array("nodes");
        parent_.assign(nodes.size(), -1);
        for (std::size_t n = 0; n < nodes.size(); ++n) {
            const json& node = nodes[n];
            const std::string where = label("node", n);
            std::int64_t index = -1;
            if (auto e = getIndex(node, "mesh", where, "mesh", count("meshes"), "meshes", false, index);
                !e.empty()) {
                return e;
            }
            if (auto e = checkNodeTransform(node, where); !e.empty()) return e;
            const auto children = node.find("children");
            if (children == node.end()) continue;
            if (!children->is_array()) return where + " children must be an array";
            for (const json& c : *children) {
                if (!c.is_number_unsigned() || c.get<std::uint64_t>() >= nodes.size()) {
                    return where + " child " + printableJson(c) + " does not exist (" +
                           countText(nodes.size(), "nodes") + ")";
                }
                const auto child = c.get<std::size_t>();
                if (child == n) return where + " is its own child";
                if (parent_[child] >= 0) {
                    return label("node", child) + " is a child of both node " +
                           std::to_string(parent_[child]) + " and node " + std::to_string(n);
                }
                parent_[child] = static_cast<std::int64_t>(n);
            }
        }
        // With one parent each, a cycle is the only way left for a traversal
        // not to end: walk up from every node.
        std::vector<char> state(nodes.size(), 0);  // 0 new, 1 on this walk, 2 done
        for (std::size_t n = 0; n < nodes.size(); ++n) {
            std::vector<std::size_t> walk;
            std::int64_t v = static_cast<std::int64_t>(n);
            while (v >= 0 && state[static_cast<std::size_t>(v)] == 0) {
                state[static_cast<std::size_t>(v)] = 1;
                walk.push_back(static_cast<std::size_t>(v));
                v = parent_[static_cast<std::size_t>(v)];
            }
            if (v >= 0 && state[static_cast<std::size_t>(v)] == 1) {
                return label("node", static_cast<std::size_t>(v)) +
                       " is its own ancestor (the node hierarchy has a cycle)";
            }
            for (const std::size_t w : walk) state[w] = 2;
        }
        return {};
    }

    std::string checkScenes() const {
        const json& scenes = array("scenes");
        for (std::size_t s = 0; s < scenes.size(); ++s) {
            const std::string where = label("scene", s);
            const auto nodes = scenes[s].find("nodes");
            if (nodes == scenes[s].end()) continue;
            if (!nodes->is_array()) return where + " nodes must be an array";
            std::set<std::size_t> seen;
            for (const json& n : *nodes) {
                if (!n.is_number_unsigned() || n.get<std::uint64_t>() >= parent_.size()) {
                    return where + " node " + printableJson(n) + " does not exist (" +
                           countText(parent_.size(), "nodes") + ")";
                }
                const auto node = n.get<std::size_t>();
                if (parent_[node] >= 0) {
                    return where + " node " + std::to_string(node) + " is not a root (it is a child of node " +
                           std::to_string(parent_[node]) + ")";
                }
                if (!seen.insert(node).second) {
                    return where + " lists node " + std::to_string(node) + " twice";
                }
            }
        }
        std::int64_t scene = -1;
        return getIndex(doc_, "scene", "the default", "scene", scenes.size(), "scenes", false, scene);
    }

    std::string checkMaterials() const {
        const json& materials = array("materials");
        for (std::size_t m = 0; m < materials.size(); ++m) {
            const std::string where = label("material", m);
            const auto pbr = materials[m].find("pbrMetallicRoughness");
            if (pbr == materials[m].end()) continue;
            if (!pbr->is_object()) return where + " pbrMetallicRoughness must be an object";
            std::vector<double> factor;
            if (auto e = getNumbers(*pbr, "baseColorFactor", where, 4, factor); !e.empty()) return e;
            if (auto e = getOptionalNumber(*pbr, "metallicFactor", where); !e.empty()) return e;
            if (auto e = getOptionalNumber(*pbr, "roughnessFactor", where); !e.empty()) return e;
            const auto texture = pbr->find("baseColorTexture");
            if (texture == pbr->end()) continue;
            if (!texture->is_object()) return where + " baseColorTexture must be an object";
            std::int64_t index = -1;
            if (auto e = getIndex(*texture, "index", where + " baseColorTexture", "texture",
                                  count("textures"), "textures", true, index);
                !e.empty()) {
                return e;
            }
            std::uint64_t texCoord = 0;
            bool present = false;
            if (auto e = getUnsigned(*texture, "texCoord", where + " baseColorTexture", false,
                                     texCoord, present);
                !e.empty()) {
                return e;
            }
        }
        return {};
    }

    std::string checkTextures() const {
        const json& textures = array("textures");
        for (std::size_t t = 0; t < textures.size(); ++t) {
            std::int64_t index = -1;
            if (auto e = getIndex(textures[t], "source", label("texture", t), "source image",
                                  count("images"), "images", false, index);
                !e.empty()) {
                return e;
            }
        }
        return {};
    }

    std::string addBytesRead(std::uint64_t size, const std::string& where) {
        if (size > limits_.maxTotalBytes - std::min(limits_.maxTotalBytes, files_.bytesRead)) {
            return where + " would take the model past the limit of " +
                   byteCount(limits_.maxTotalBytes) + " for all its files";
        }
        files_.bytesRead += size;
        return {};
    }

    std::string checkBufferSources() {
        const json& buffers = array("buffers");
        std::map<std::string, std::string> pathByTinygltfName;
        for (std::size_t i = 0; i < buffers.size(); ++i) {
            const std::string where = label("buffer", i);
            const std::uint64_t byteLength = buffers_[i].byteLength;
            const auto uriIt = buffers[i].find("uri");
            if (uriIt == buffers[i].end()) {
                if (!source_.isGlb) return where + " has no uri";
                if (i != 0) return where + " has no uri; only buffer 0 may use the GLB's BIN chunk";
                if (!source_.glbHasBin) return where + " has no uri and the GLB has no BIN chunk";
                if (byteLength > source_.glbBinSize) {
                    return where + " byteLength is " + std::to_string(byteLength) +
                           ", the GLB's BIN chunk has " + byteCount(source_.glbBinSize);
                }
                continue;
            }
            const std::string uri = uriIt->get<std::string>();
            if (isDataUri(uri)) {
                const char* header = nullptr;
                for (const char* h : kDataUriBufferHeaders) {
                    if (uri.compare(0, std::strlen(h), h) == 0) header = h;
                }
                if (header == nullptr) {
                    return where + ": data URI " + quoted(dataUriHeader(uri)) +
                           " is not base64 application/octet-stream or application/gltf-buffer";
                }
                std::uint64_t size = 0;
                if (auto problem = base64Size(uri.substr(std::strlen(header)), size);
                    !problem.empty()) {
                    return where + ": data URI " + problem;
                }
                if (size != byteLength) {
                    return where + ": data URI holds " + byteCount(size) + ", byteLength says " +
                           std::to_string(byteLength);
                }
                continue;
            }
            std::string relPath;
            if (auto problem = resolveRelativeUri(uri, relPath); !problem.empty()) {
                return where + ": uri " + quoted(uri) + " " + problem;
            }
            const std::string uriText = where + ": uri " + quoted(uri);
            const FileStat stat = folder_.stat(relPath);
            switch (stat.state) {
            case FileState::Missing: return uriText + ": file not found";
            case FileState::Outside: return uriText + " leaves the model's folder";
            case FileState::NotAFile: return uriText + " is not a regular file";
            case FileState::Found: break;
            }
            if (stat.size != byteLength) {
                return uriText + ": the file has " + byteCount(stat.size) + ", byteLength says " +
                       std::to_string(byteLength);
            }
            if (byteLength > limits_.maxFileBytes) {
                return uriText + ": the file is over the limit of " + byteCount(limits_.maxFileBytes);
            }
            // tinygltf asks for files by its own decoding of the URI, in
            // which '+' is a space: two URIs that differ for us may look the
            // same to it, and it must not get the wrong file.
            const std::string name = tinygltfUrlDecode(uri);
            const auto known = pathByTinygltfName.find(name);
            if (known != pathByTinygltfName.end()) {
                if (known->second != relPath) {
                    return uriText + " is ambiguous to tinygltf (it reads it as \"" +
                           printable(name, 80) + "\", like another buffer's uri)";
                }
                continue;
            }
            if (auto e = addBytesRead(byteLength, uriText); !e.empty()) return e;
            std::vector<std::uint8_t> bytes;
            if (auto problem = folder_.read(relPath, byteLength, bytes); !problem.empty()) {
                return uriText + ": " + problem;
            }
            pathByTinygltfName[name] = relPath;
            files_.buffersByTinygltfName[name] = std::move(bytes);
        }
        return {};
    }

    const json& doc_;
    const GltfSource& source_;
    const ModelFolder& folder_;
    const LoadLimits& limits_;
    CheckedFiles& files_;

    std::vector<BufferFields> buffers_;
    std::vector<ViewFields> views_;
    std::vector<bool> accessorHasView_;
    std::vector<std::int64_t> parent_;
};

}  // namespace

std::string checkGltfJson(const nlohmann::json& doc, const GltfSource& source,
                          const ModelFolder& folder, const LoadLimits& limits,
                          CheckedFiles& files) {
    return Checker(doc, source, folder, limits, files).run();
}

std::string dataUriHeader(const std::string& uri) {
    const std::size_t comma = uri.find(',');
    return comma == std::string::npos ? uri.substr(0, 40) : uri.substr(0, comma + 1);
}

}  // namespace detail
}  // namespace gimbal
