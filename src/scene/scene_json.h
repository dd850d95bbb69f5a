// scene_json.h — the versioned JSON form of a Scene, read and written.
//
// The format is documented key by key in docs/scene-format.md. In short: an
// object whose key "gimbal_lab_scene" holds the format version (1), and every
// other key optional, defaulting to Scene's own defaults.
//
// Reading is strict, because a lecturer should see a wrong scene fail loudly
// rather than show a silently different picture:
// - wrong types, non-finite numbers and out-of-range values are errors;
// - a duplicate key in any object is an error (nlohmann::json would keep the
//   last one silently; the one strict reader, io/json_reader.h, refuses it);
// - unknown keys are warnings, so a file written by a newer minor revision
//   still loads;
// - keys are read in the documented order, and the first problem is the one
//   reported;
// - the text is capped at kMaxSceneBytes and the nesting at kMaxSceneDepth,
//   so hostile input ends in an error, not in memory or stack exhaustion.
// Every error is one line: "SOURCE: JSON.PATH: problem", for example
// "scenes/lock.json: euler.deg[1]: expected a finite number ...".
//
// Writing is exact: parseScene(sceneToJson(s)) gives back s field for field,
// doubles included. writeSceneFile replaces a file through the one atomic
// writer (io/files.h), so a failed save never damages the old file.
// A scene's model lies in the scene's folder or below (sceneModelPath).
// Depends on the core, gimbal_io and nlohmann::json.
#pragma once

#include "core/result.h"
#include "scene/scene.h"

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace gimbal {

// 4 MiB: a scene is a few kilobytes; anything this large is a wrong file or
// an attack, and is refused before it is parsed.
inline constexpr std::size_t kMaxSceneBytes = 4u * 1024u * 1024u;
// The format itself nests three levels deep; 32 leaves room for unknown keys
// from later revisions while keeping hostile nesting harmless.
inline constexpr int kMaxSceneDepth = 32;
// Text a scene may carry, in bytes of UTF-8: a title is one line, a caption
// a few sentences; every other string (and every key, known or not) is a
// name or a path. Far above what the lecture's scenes use (41, 289 and 60
// bytes), far below what would cost the renderer anything.
inline constexpr std::size_t kMaxSceneTitleBytes = 160;
inline constexpr std::size_t kMaxSceneCaptionBytes = 1000;
inline constexpr std::size_t kMaxSceneStringBytes = 1024;
// At most this many warnings are listed one by one; the rest are counted in
// one final line, so a file full of unknown keys cannot flood the terminal.
inline constexpr std::size_t kMaxSceneWarnings = 20;

struct SceneLoad {
    Scene scene;
    std::vector<std::string> warnings;  // one line each, prefixed like errors
};

// Reads a scene from JSON text. sourceName prefixes every message (usually
// the file's path); when it is empty, messages start with the JSON path.
Result<SceneLoad> parseScene(std::string_view jsonText, const std::string& sourceName);

// Reads and parses a scene file. Files over kMaxSceneBytes, folders and
// unreadable paths are errors naming the path.
Result<SceneLoad> readSceneFile(const std::string& path);

// The file the scene's `model` names, inside the scene file's folder (with
// every symbolic link followed: paths.h), "" when the scene names none or a
// built-in model; an error "SCENE: model: ..." when it would lie outside.
Result<std::string> sceneModelPath(const std::string& scenePath, const Scene& scene);

// What a program shows as its body: a model file, or a built-in model.
struct ModelSource {
    std::string path;  // the file; "" for the built-in model
    BuiltinModel builtin = BuiltinModel::Sword;  // when path is ""

    bool isFile() const { return !path.empty(); }
    bool operator==(const ModelSource& other) const {
        return path == other.path && (isFile() || builtin == other.builtin);
    }
    bool operator!=(const ModelSource& other) const { return !(*this == other); }
};

// The model a program shows, as gimbal-lab and gimbal-render both choose it:
// `chosen` (--model: a file anywhere, the user's own choice, or a built-in
// model's name) when given, else the scene's own (a built-in model, or its
// file by sceneModelPath), else the built-in sword. An unknown built-in name
// is an error: "--model: unknown built-in model ...".
Result<ModelSource> modelToShow(const std::string& chosen, const std::string& scenePath, const Scene& scene);

// The source as a Scene's `model` holds it in memory: the file's path, ""
// for the sword, "builtin:NAME" for another built-in model.
std::string sceneModelName(const ModelSource& source);

// The scene as pretty JSON (two-space indent, keys in the documented order,
// doubles in the shortest form that reads back to the same bits), ending in a
// newline. Strings that are not valid UTF-8 have the bad bytes replaced by
// U+FFFD, since JSON cannot hold them.
std::string sceneToJson(const Scene& scene);

// Saves the scene atomically over path. The value is always true on success.
// A scene that would not load back (an out-of-range or non-finite value) is
// refused before anything is written; on any failure the file at path is
// unchanged and no temporary file is left behind.
Result<bool> writeSceneFile(const Scene& scene, const std::string& path);

}  // namespace gimbal
