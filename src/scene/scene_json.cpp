// scene_json.cpp — reading and writing the JSON form of a Scene.
//
// Sections, in order:
// - messages: JSON paths ("path.a_deg[1]"), type names, quoting;
// - StructureCheck: a SAX pass over the text that finds what nlohmann's DOM
//   hides or cannot survive (duplicate keys, deep nesting, strings past
//   kMaxSceneStringBytes, a NUL byte that nlohmann takes for the end) and turns parse
//   errors into one line (nlohmann's line and column; for a number too large
//   for a double, its JSON path);
// - SceneReader: field-by-field validation of the parsed document;
// - writing: sceneToJson and its small pretty printer;
// - files: readSceneFile and writeSceneFile, through the one safe reader and
//   the one atomic writer (io/files.h).
// Nothing here recurses over the input: the SAX pass keeps its own stack,
// and the reader only descends into the few objects the format defines.

#include "scene/scene_json.h"

#include "io/files.h"
#include "io/messages.h"
#include "io/paths.h"

#include "core/optimiser.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cassert>
#include <cctype>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <set>
#include <utility>

namespace gimbal {

namespace {

using Json = nlohmann::json;
using OrderedJson = nlohmann::ordered_json;

constexpr const char* kVersionKey = "gimbal_lab_scene";

// A quaternion further than this from unit length is refused rather than
// normalised: it is a typo or a wrong convention, not round-off.
constexpr double kQuatNormTolerance = 1e-3;
// A quaternion within this of unit length is kept bit for bit, so that saving
// and loading a scene is exact; normalising again would change the last bits
// of an already normalised quaternion for no visible gain.
constexpr double kQuatKeepTolerance = 1e-12;

// Angles are not wrapped (a file saying 270 means 270 on the slider), only
// bounded: beyond 1e6° a value is surely a mistake.
constexpr double kMaxAngleDeg = 1e6;

// Values quoted in messages are cut to this many bytes, and nlohmann's parse
// messages (which quote the last token read) to this many characters.
constexpr std::size_t kMaxQuotedBytes = 40;
constexpr std::size_t kMaxParseMessageChars = 200;

// ---------------------------------------------------------------- messages

// JSON string syntax, so that control characters and quotes stay visible and
// the message stays on one line.
std::string quotedInFull(const std::string& text) {
    return Json(text).dump(-1, ' ', false, Json::error_handler_t::replace);
}

// The same for values from the file, which may be megabytes long.
std::string quoted(const std::string& text) {
    if (text.size() <= kMaxQuotedBytes) return quotedInFull(text);
    return quotedInFull(text.substr(0, kMaxQuotedBytes)) + "... (" + std::to_string(text.size()) + " bytes)";
}

bool isPlainKey(const std::string& key) {
    if (key.empty() || key.size() > kMaxQuotedBytes) return false;
    for (char c : key)
        if (std::isalnum(static_cast<unsigned char>(c)) == 0 && c != '_') return false;
    return true;
}

std::string withKey(const std::string& path, const std::string& key) {
    if (!isPlainKey(key)) return path + "[" + quoted(key) + "]";
    return path.empty() ? key : path + "." + key;
}

std::string withIndex(const std::string& path, std::size_t index) {
    return path + "[" + std::to_string(index) + "]";
}

// "got ..." part of a message.
std::string describe(const Json& value) {
    switch (value.type()) {
        case Json::value_t::null: return "null";
        case Json::value_t::boolean: return value.get<bool>() ? "true" : "false";
        case Json::value_t::number_integer:
        case Json::value_t::number_unsigned:
        case Json::value_t::number_float: return value.dump();
        case Json::value_t::string: return "a string";
        case Json::value_t::array:
            return "an array of " + std::to_string(value.size()) + (value.size() == 1 ? " element" : " elements");
        case Json::value_t::object: return "an object";
        default: return "a value of an unexpected kind";
    }
}

std::string located(const std::string& source, const std::string& path, const std::string& problem) {
    std::string line;
    if (!source.empty()) line += source + ": ";
    if (!path.empty()) line += path + ": ";
    line += problem;
    // One line per message, whatever a file name or nlohmann's text holds.
    for (char& c : line)
        if (c == '\n' || c == '\r') c = ' ';
    return line;
}

// nlohmann's what() starts with "[json.exception.parse_error.101] ".
std::string withoutExceptionTag(const std::string& what) {
    if (what.rfind("[json.exception.", 0) == 0) {
        const auto end = what.find("] ");
        if (end != std::string::npos) return what.substr(end + 2);
    }
    return what;
}

// ---------------------------------------------------------- StructureCheck

// Walks the token stream once, keeping per open container the keys seen so
// far (objects) or the element index (arrays), so every problem can name its
// JSON path. Returning false stops nlohmann's parser at once, so neither a
// deep nest nor anything after the first problem is ever looked at.
class StructureCheck final : public nlohmann::json_sax<Json> {
public:
    const std::string& path() const { return errorPath_; }
    const std::string& problem() const { return problem_; }

    bool null() override { return scalar(); }
    bool boolean(bool) override { return scalar(); }
    bool number_integer(number_integer_t) override { return scalar(); }
    bool number_unsigned(number_unsigned_t) override { return scalar(); }
    bool number_float(number_float_t, const string_t&) override { return scalar(); }
    bool string(string_t& text) override {
        if (text.size() > kMaxSceneStringBytes) {
            errorPath_ = pathOf(frames_.size());
            problem_ = "a string of " + std::to_string(text.size()) + " bytes; strings in a scene are limited to " +
                       std::to_string(kMaxSceneStringBytes) + " bytes";
            return false;
        }
        return scalar();
    }
    bool binary(binary_t&) override { return scalar(); }

    bool start_object(std::size_t) override { return open(true); }
    bool end_object() override { return close(); }
    bool start_array(std::size_t) override { return open(false); }
    bool end_array() override { return close(); }

    bool key(string_t& name) override {
        Frame& frame = frames_.back();
        if (name.size() > kMaxSceneStringBytes) {
            errorPath_ = withKey(pathOf(frames_.size() - 1), name);
            problem_ = "a key of " + std::to_string(name.size()) + " bytes; keys in a scene are limited to " +
                       std::to_string(kMaxSceneStringBytes) + " bytes";
            return false;
        }
        if (!frame.keys.insert(name).second) {
            errorPath_ = withKey(pathOf(frames_.size() - 1), name);
            problem_ = "duplicate key (a key may appear only once in an object)";
            return false;
        }
        frame.key = name;
        frame.hasKey = true;
        return true;
    }

    // Where the parser stopped: the byte just past the offending character
    // (nlohmann counts from 1), or where the last value ended.
    std::size_t errorByte() const { return errorByte_; }

    bool parse_error(std::size_t position, const std::string& lastToken, const Json::exception& ex) override {
        errorByte_ = position > 0 ? position - 1 : 0;
        if (ex.id == 406) {
            // nlohmann refuses numbers that overflow a double ("1e999"); the
            // number is the value at the current path.
            errorPath_ = pathOf(frames_.size());
            // The token may be a million digits: quote an excerpt, so that
            // the message does not depend on where oneLine() would cut it.
            problem_ = "expected a finite number, got " + printable(lastToken, kMaxQuotedBytes) +
                       ", which is too large for a double";
        } else {
            // A syntax error has no meaningful path (it may sit between two
            // values); nlohmann's text gives the line and column.
            // nlohmann quotes the last token read, which may be megabytes.
            problem_ = "invalid JSON: " + printable(withoutExceptionTag(ex.what()), kMaxParseMessageChars);
        }
        return false;
    }

private:
    struct Frame {
        bool isObject = false;
        std::set<std::string> keys;  // objects: every key so far
        std::string key;             // objects: the key whose value is being read
        bool hasKey = false;
        std::size_t index = 0;       // arrays: the element being read
    };

    bool scalar() {
        advance();
        return true;
    }

    bool open(bool isObject) {
        if (frames_.size() >= static_cast<std::size_t>(kMaxSceneDepth)) {
            errorPath_ = pathOf(frames_.size());
            problem_ = "nested deeper than " + std::to_string(kMaxSceneDepth) + " levels";
            return false;
        }
        Frame frame;
        frame.isObject = isObject;
        frames_.push_back(std::move(frame));
        return true;
    }

    bool close() {
        frames_.pop_back();
        advance();
        return true;
    }

    void advance() {
        if (!frames_.empty() && !frames_.back().isObject) ++frames_.back().index;
    }

    // The JSON path of the value being read inside the first `count` frames.
    std::string pathOf(std::size_t count) const {
        std::string path;
        for (std::size_t n = 0; n < count; ++n) {
            const Frame& frame = frames_[n];
            if (frame.isObject) {
                if (!frame.hasKey) break;
                path = withKey(path, frame.key);
            } else {
                path = withIndex(path, frame.index);
            }
        }
        return path;
    }

    std::vector<Frame> frames_;
    std::size_t errorByte_ = 0;  // 0 unless the parser failed (a check of ours stops earlier)
    std::string errorPath_;
    std::string problem_;
};

// ------------------------------------------------------------- SceneReader

struct NumberRule {
    double lo;
    double hi;
    const char* expected;  // as the message says it: "a number in [0, 1]"
};

constexpr NumberRule kAngleRule{-kMaxAngleDeg, kMaxAngleDeg, "a finite number in [-1e6, 1e6]"};
constexpr NumberRule kAnyFiniteRule{-DBL_MAX, DBL_MAX, "a finite number"};
// ±89° keeps the view direction off the vertical, where the camera's up
// vector would be undefined.
constexpr NumberRule kPitchRule{-89.0, 89.0, "a number in [-89, 89]"};
constexpr NumberRule kDistanceRule{0.1, 1000.0, "a number in [0.1, 1000]"};
constexpr NumberRule kFovRule{1.0, 179.0, "a number in [1, 179]"};
constexpr NumberRule kUnitIntervalRule{0.0, 1.0, "a number in [0, 1]"};
constexpr NumberRule kSpeedRule{0.0, DBL_MAX, "a finite number >= 0"};
constexpr NumberRule kVectorRule{-1e3, 1e3, "a number in [-1000, 1000]"};
constexpr NumberRule kDriftStepsRule{1.0, 1e6, "a whole number in [1, 1000000]"};
constexpr NumberRule kDriftStepRule{0.001, 180.0, "a number in [0.001, 180]"};
constexpr NumberRule kRoundoffRule{0.0, 1e6, "a number in [0, 1e6]"};
constexpr NumberRule kIterationRule{0.0, kOptimiserMaxIterations, "a whole number in [0, 10000]"};

struct InterpolationName {
    PathInterpolation value;
    const char* name;
};
constexpr InterpolationName kInterpolationNames[] = {
    {PathInterpolation::Slerp, "slerp"},
    {PathInterpolation::Nlerp, "nlerp"},
    {PathInterpolation::QuatLerp, "lerp"},
    {PathInterpolation::MatrixLerp, "matrix_lerp"},
};

struct LessonName {
    LessonKind value;
    const char* name;
};
constexpr LessonName kLessonNames[] = {
    {LessonKind::None, "none"},
    {LessonKind::Rotation2D, "rotation_2d"},
    {LessonKind::Drift, "drift"},
    {LessonKind::Optimiser, "optimiser"},
};

struct MethodName {
    bool value;  // LessonState::optimiserGaussNewton
    const char* name;
};
constexpr MethodName kMethodNames[] = {{false, "gd"}, {true, "gn"}};

template <typename Table, typename Value>
const char* nameIn(const Table& table, Value value) {
    for (const auto& entry : table)
        if (entry.value == value) return entry.name;
    assert(false && "every value has a name");
    return table[0].name;
}

const char* interpolationName(PathInterpolation value) { return nameIn(kInterpolationNames, value); }

const char* sliderAxesName(SliderAxes axes) { return axes == SliderAxes::Body ? "body" : "world"; }

const Json* member(const Json& object, const char* key) {
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
}

// Validates a parsed document into a Scene. Each read function returns false
// after recording the first error; keys that are absent keep their defaults.
class SceneReader {
public:
    const std::string& errorPath() const { return errorPath_; }
    const std::string& problem() const { return problem_; }
    const std::vector<std::string>& warnings() const { return warnings_; }
    std::size_t unlistedWarnings() const { return unlistedWarnings_; }

    bool read(const Json& root, Scene& scene) {
        if (!root.is_object())
            return fail("", "expected a JSON object at the top level, got " + describe(root));
        // The version first: a newer file must say so, not fail on a field
        // whose meaning changed.
        if (!readVersion(root)) return false;
        warnUnknownKeys(root, "",
                        {kVersionKey, "title", "caption", "euler", "quaternion", "slider_axes", "camera",
                         "view", "path", "lesson", "model"});
        return readString(root, "", "title", scene.title, kMaxSceneTitleBytes) &&
               readString(root, "", "caption", scene.caption, kMaxSceneCaptionBytes) &&
               readEuler(root, scene) && readQuaternion(root, scene.quatState) &&
               readSliderAxes(root, scene.sliderAxes) && readCamera(root, scene.camera) &&
               readView(root, scene.view) && readPath(root, scene.path) && readLesson(root, scene.lesson) &&
               readString(root, "", "model", scene.model) && checkModelPath(scene.model);
    }

private:
    bool fail(const std::string& path, const std::string& problem) {
        errorPath_ = path;
        problem_ = problem;
        return false;
    }

    void warn(const std::string& path, const std::string& problem) {
        if (warnings_.size() < kMaxSceneWarnings)
            warnings_.push_back(located("", path, problem));
        else
            ++unlistedWarnings_;
    }

    void warnUnknownKeys(const Json& object, const std::string& path, std::initializer_list<const char*> known) {
        for (const auto& item : object.items()) {
            bool isKnown = false;
            for (const char* name : known) isKnown = isKnown || item.key() == name;
            if (!isKnown) warn(withKey(path, item.key()), "unknown key, ignored");
        }
    }

    bool readVersion(const Json& root) {
        const Json* value = member(root, kVersionKey);
        const std::string current = std::to_string(Scene::kVersion);
        if (value == nullptr)
            return fail("", std::string("not a Gimbal Lab scene: the key \"") + kVersionKey +
                                "\" (the format version, " + current + ") is missing");
        if (value->is_number_unsigned()) {
            const auto version = value->get<std::uint64_t>();
            if (version == static_cast<std::uint64_t>(Scene::kVersion)) return true;
            if (version > static_cast<std::uint64_t>(Scene::kVersion))
                return fail(kVersionKey, "version " + std::to_string(version) +
                                             " is newer than this program reads (version " + current +
                                             "); a newer Gimbal Lab is needed");
        }
        if (value->is_number_integer())
            return fail(kVersionKey, "version " + value->dump() + " does not exist (this program reads version " +
                                         current + ")");
        return fail(kVersionKey, "expected the format version as a whole number (" + current + "), got " +
                                     describe(*value));
    }

    bool readObject(const Json& parent, const std::string& parentPath, const char* key, const Json*& out) {
        out = member(parent, key);
        if (out == nullptr) return true;
        if (!out->is_object()) return fail(withKey(parentPath, key), "expected an object, got " + describe(*out));
        return true;
    }

    bool readString(const Json& object, const std::string& path, const char* key, std::string& out,
                    std::size_t maxBytes = kMaxSceneStringBytes) {
        const Json* value = member(object, key);
        if (value == nullptr) return true;
        if (!value->is_string()) return fail(withKey(path, key), "expected a string, got " + describe(*value));
        const auto& text = value->get_ref<const std::string&>();
        if (text.size() > maxBytes)
            return fail(withKey(path, key), "a string of " + std::to_string(text.size()) + " bytes, longer than the " +
                                                std::to_string(maxBytes) + " bytes allowed here");
        out = text;
        return true;
    }

    // A scene names its model relative to its own folder, and only there
    // (paths.h): a scene someone sends cannot make the program read any file.
    bool checkModelPath(const std::string& model) {
        if (model.empty()) return true;
        const std::string problem = relativePathProblem(model);
        return problem.empty() || fail("model", quoted(model) + " " + problem);
    }

    bool readBool(const Json& object, const std::string& path, const char* key, bool& out) {
        const Json* value = member(object, key);
        if (value == nullptr) return true;
        if (!value->is_boolean()) return fail(withKey(path, key), "expected true or false, got " + describe(*value));
        out = value->get<bool>();
        return true;
    }

    bool readNumber(const Json& value, const std::string& path, const NumberRule& rule, double& out) {
        const std::string expected = std::string("expected ") + rule.expected;
        if (!value.is_number()) return fail(path, expected + ", got " + describe(value));
        const double number = value.get<double>();
        // The parser already refuses overflowing literals; this guards the rule.
        if (!std::isfinite(number)) return fail(path, expected + ", got a non-finite number");
        if (number < rule.lo || number > rule.hi) return fail(path, value.dump() + " is out of range: " + expected);
        out = number;
        return true;
    }

    bool readNumber(const Json& object, const std::string& path, const char* key, const NumberRule& rule,
                    double& out) {
        const Json* value = member(object, key);
        if (value == nullptr) return true;
        return readNumber(*value, withKey(path, key), rule, out);
    }

    // An array of exactly `count` numbers, each checked by `rule`.
    bool readNumbers(const Json& value, const std::string& path, std::size_t count, const char* what,
                     const NumberRule& rule, double* out) {
        if (!value.is_array() || value.size() != count)
            return fail(path, std::string("expected ") + what + ", got " + describe(value));
        for (std::size_t n = 0; n < count; ++n)
            if (!readNumber(value[n], withIndex(path, n), rule, out[n])) return false;
        return true;
    }

    bool readAngles(const Json& object, const std::string& path, const char* key, glm::dvec3& out) {
        const Json* value = member(object, key);
        if (value == nullptr) return true;
        double angles[3] = {out.x, out.y, out.z};
        if (!readNumbers(*value, withKey(path, key), 3, "an array of 3 angles in degrees", kAngleRule, angles))
            return false;
        out = glm::dvec3(angles[0], angles[1], angles[2]);
        return true;
    }

    bool readEuler(const Json& root, Scene& scene) {
        const Json* euler = nullptr;
        if (!readObject(root, "", "euler", euler)) return false;
        if (euler == nullptr) return true;
        warnUnknownKeys(*euler, "euler", {"seq", "deg"});
        if (const Json* seq = member(*euler, "seq")) {
            if (!seq->is_string())
                return fail("euler.seq", "expected a sequence name such as \"XYZ\" or \"zxz\", got " + describe(*seq));
            const auto parsed = EulerSeq::parse(seq->get<std::string>());
            if (!parsed) {
                std::string names;
                for (std::size_t n = 0; n < 12; ++n) names += EulerSeq::all()[n].name() + ", ";
                return fail("euler.seq", "unknown sequence " + quoted(seq->get<std::string>()) +
                                             " (expected one of " + names + "or lower case for extrinsic)");
            }
            scene.sequence = *parsed;
        }
        return readAngles(*euler, "euler", "deg", scene.eulerDeg);
    }

    bool readQuaternion(const Json& root, Quat& out) {
        const Json* value = member(root, "quaternion");
        if (value == nullptr) return true;
        double wxyz[4] = {};
        if (!readNumbers(*value, "quaternion", 4, "an array of 4 numbers [w, x, y, z]", kAnyFiniteRule, wxyz))
            return false;
        const Quat q(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
        // hypot cannot overflow for finite components, unlike the sum of squares.
        const double length = std::hypot(std::hypot(q.w, q.x), std::hypot(q.y, q.z));
        if (length == 0.0) return fail("quaternion", "[0, 0, 0, 0] has length 0 and is not a rotation");
        if (std::abs(length - 1.0) > kQuatNormTolerance) {
            char text[32];
            std::snprintf(text, sizeof text, "%.6g", length);
            return fail("quaternion", std::string("length ") + text +
                                          " is not within 0.001 of 1: expected a unit quaternion [w, x, y, z]");
        }
        out = std::abs(length - 1.0) <= kQuatKeepTolerance ? q : q / length;
        return true;
    }

    bool readSliderAxes(const Json& root, SliderAxes& out) {
        const Json* value = member(root, "slider_axes");
        if (value == nullptr) return true;
        const std::string expected = "\"world\" or \"body\"";
        if (!value->is_string()) return fail("slider_axes", "expected " + expected + ", got " + describe(*value));
        const auto& text = value->get_ref<const std::string&>();
        if (text == "world") {
            out = SliderAxes::World;
        } else if (text == "body") {
            out = SliderAxes::Body;
        } else {
            return fail("slider_axes", "unknown value " + quoted(text) + " (expected " + expected + ")");
        }
        return true;
    }

    bool readCamera(const Json& root, Camera& camera) {
        const Json* object = nullptr;
        if (!readObject(root, "", "camera", object)) return false;
        if (object == nullptr) return true;
        warnUnknownKeys(*object, "camera", {"yaw_deg", "pitch_deg", "distance", "fov_deg"});
        return readNumber(*object, "camera", "yaw_deg", kAngleRule, camera.yawDeg) &&
               readNumber(*object, "camera", "pitch_deg", kPitchRule, camera.pitchDeg) &&
               readNumber(*object, "camera", "distance", kDistanceRule, camera.distance) &&
               readNumber(*object, "camera", "fov_deg", kFovRule, camera.fovDeg);
    }

    bool readView(const Json& root, ViewOptions& view) {
        const Json* object = nullptr;
        if (!readObject(root, "", "view", object)) return false;
        if (object == nullptr) return true;
        warnUnknownKeys(*object, "view",
                        {"rings", "world_axes", "lock_meter", "lost_direction", "rotation_axis", "trail"});
        return readBool(*object, "view", "rings", view.showRings) &&
               readBool(*object, "view", "world_axes", view.showWorldAxes) &&
               readBool(*object, "view", "lock_meter", view.showLockMeter) &&
               readBool(*object, "view", "lost_direction", view.showLostDirection) &&
               readBool(*object, "view", "rotation_axis", view.showRotationAxis) &&
               readBool(*object, "view", "trail", view.showTrail);
    }

    // A string naming one entry of `table` ({value, name} pairs).
    template <typename Table, typename Value>
    bool readChoice(const Json& object, const std::string& path, const char* key, const Table& table, Value& out) {
        const Json* value = member(object, key);
        if (value == nullptr) return true;
        std::string expected = "one of";
        for (const auto& entry : table) expected += std::string(" \"") + entry.name + "\",";
        expected.pop_back();
        if (!value->is_string()) return fail(withKey(path, key), "expected " + expected + ", got " + describe(*value));
        for (const auto& entry : table) {
            if (value->template get_ref<const std::string&>() == entry.name) {
                out = entry.value;
                return true;
            }
        }
        return fail(withKey(path, key),
                    "unknown value " + quoted(value->template get<std::string>()) + " (expected " + expected + ")");
    }

    bool readPath(const Json& root, PathState& path) {
        const Json* object = nullptr;
        if (!readObject(root, "", "path", object)) return false;
        if (object == nullptr) return true;
        warnUnknownKeys(*object, "path",
                        {"enabled", "a_deg", "b_deg", "interpolation", "t", "playing", "loop", "speed"});
        return readBool(*object, "path", "enabled", path.enabled) &&
               readAngles(*object, "path", "a_deg", path.keyADeg) &&
               readAngles(*object, "path", "b_deg", path.keyBDeg) && readChoice(*object, "path", "interpolation", kInterpolationNames, path.interpolation) &&
               readNumber(*object, "path", "t", kUnitIntervalRule, path.t) &&
               readBool(*object, "path", "playing", path.playing) && readBool(*object, "path", "loop", path.loop) &&
               readNumber(*object, "path", "speed", kSpeedRule, path.speed);
    }

    bool readLesson(const Json& root, LessonState& lesson) {
        const Json* object = nullptr;
        if (!readObject(root, "", "lesson", object)) return false;
        if (object == nullptr) return true;
        warnUnknownKeys(*object, "lesson",
                        {"kind", "angle_deg", "vector", "drift_steps", "drift_step_deg", "drift_roundoff_scale",
                         "optimiser_preset", "optimiser_method", "optimiser_iteration"});
        double steps = lesson.driftSteps;
        double iteration = lesson.optimiserIteration;
        const bool ok = readChoice(*object, "lesson", "kind", kLessonNames, lesson.kind) &&
                        readNumber(*object, "lesson", "angle_deg", kAngleRule, lesson.angleDeg) &&
                        readVector2(*object, "lesson", "vector", lesson.vector) &&
                        readNumber(*object, "lesson", "drift_steps", kDriftStepsRule, steps) &&
                        readNumber(*object, "lesson", "drift_step_deg", kDriftStepRule, lesson.driftStepDeg) &&
                        readNumber(*object, "lesson", "drift_roundoff_scale", kRoundoffRule, lesson.driftRoundoffScale) &&
                        readString(*object, "lesson", "optimiser_preset", lesson.optimiserPreset) &&
                        readChoice(*object, "lesson", "optimiser_method", kMethodNames, lesson.optimiserGaussNewton) &&
                        readNumber(*object, "lesson", "optimiser_iteration", kIterationRule, iteration);
        if (!ok) return false;
        if (findOptimiserPreset(lesson.optimiserPreset) == nullptr) {
            std::string known;
            for (const OptimiserPreset& preset : optimiserPresets())
                known += std::string(known.empty() ? "" : ", ") + "\"" + preset.name + "\"";
            return fail("lesson.optimiser_preset",
                        "unknown preset " + quoted(std::string(lesson.optimiserPreset)) + " (expected one of " + known + ")");
        }
        if (iteration != std::floor(iteration))
            return fail("lesson.optimiser_iteration", std::string("expected ") + kIterationRule.expected + ", got " +
                                                          member(*object, "optimiser_iteration")->dump());
        lesson.optimiserIteration = static_cast<int>(iteration);
        if (steps != std::floor(steps))
            return fail("lesson.drift_steps", std::string("expected ") + kDriftStepsRule.expected + ", got " +
                                                  member(*object, "drift_steps")->dump());
        lesson.driftSteps = static_cast<int>(steps);
        return true;
    }

    bool readVector2(const Json& object, const std::string& path, const char* key, glm::dvec2& out) {
        const Json* value = member(object, key);
        if (value == nullptr) return true;
        double xy[2] = {out.x, out.y};
        if (!readNumbers(*value, withKey(path, key), 2, "an array of 2 numbers", kVectorRule, xy)) return false;
        if (xy[0] == 0.0 && xy[1] == 0.0) return fail(withKey(path, key), "expected a non-zero vector, got [0, 0]");
        out = {xy[0], xy[1]};
        return true;
    }

    std::string errorPath_;
    std::string problem_;
    std::vector<std::string> warnings_;
    std::size_t unlistedWarnings_ = 0;
};

// ----------------------------------------------------------------- writing

std::string scalarText(const OrderedJson& value) {
    // dump() writes doubles in the shortest form that reads back exactly.
    return value.dump(-1, ' ', false, OrderedJson::error_handler_t::replace);
}

// Objects one key per line; arrays (only ever short lists of numbers here)
// on one line, so "deg": [30.0, 20.0, 40.0] reads like the panel does.
// Recursion is bounded by the format's own three levels.
void printJson(const OrderedJson& value, int indent, std::string& out) {
    if (value.is_object() && !value.empty()) {
        out += "{\n";
        bool first = true;
        for (const auto& item : value.items()) {
            if (!first) out += ",\n";
            first = false;
            out.append(static_cast<std::size_t>(indent + 2), ' ');
            out += scalarText(OrderedJson(item.key()));
            out += ": ";
            printJson(item.value(), indent + 2, out);
        }
        out += "\n";
        out.append(static_cast<std::size_t>(indent), ' ');
        out += "}";
    } else if (value.is_array()) {
        out += "[";
        for (std::size_t n = 0; n < value.size(); ++n) {
            assert(value[n].is_primitive() && "scene arrays hold numbers only");
            if (n > 0) out += ", ";
            out += scalarText(value[n]);
        }
        out += "]";
    } else {
        out += scalarText(value);
    }
}

OrderedJson anglesJson(const glm::dvec3& deg) { return OrderedJson::array({deg.x, deg.y, deg.z}); }

// ------------------------------------------------------------------- files

std::string sizeLimitProblem(const std::string& size) {
    return "the file is " + size + " bytes; scene files are limited to " + std::to_string(kMaxSceneBytes) +
           " bytes (4 MiB)";
}

}  // namespace

Result<SceneLoad> parseScene(std::string_view jsonText, const std::string& sourceName) {
    if (jsonText.size() > kMaxSceneBytes)
        return Result<SceneLoad>::failure(
            located(sourceName, "", "the scene text is " + std::to_string(jsonText.size()) +
                                        " bytes; scenes are limited to " + std::to_string(kMaxSceneBytes) +
                                        " bytes (4 MiB)"));
    // nlohmann's lexer takes a NUL byte for the end of the input and would
    // ignore whatever follows it; strict JSON means the whole text. The NUL
    // is reported unless an error comes before it.
    const std::size_t nul = jsonText.find('\0');
    const auto nulFailure = [&] {
        return Result<SceneLoad>::failure(located(
            sourceName, "", "invalid JSON: byte " + std::to_string(nul) + " is a NUL byte, which JSON text may not hold"));
    };
    StructureCheck check;
    bool structureOk = false;
    try {
        structureOk = Json::sax_parse(jsonText.begin(), jsonText.end(), &check);
    } catch (const Json::exception& ex) {
        return Result<SceneLoad>::failure(
            located(sourceName, "", "invalid JSON: " + printable(withoutExceptionTag(ex.what()), kMaxParseMessageChars)));
    }
    if (nul != std::string_view::npos && (structureOk || check.errorByte() >= nul)) return nulFailure();
    if (!structureOk) return Result<SceneLoad>::failure(located(sourceName, check.path(), check.problem()));

    // The text is known to be well-formed, shallow and free of duplicates.
    const Json root = Json::parse(jsonText.begin(), jsonText.end(), nullptr, false);
    if (root.is_discarded())
        return Result<SceneLoad>::failure(located(sourceName, "", "invalid JSON"));

    SceneReader reader;
    SceneLoad load;
    if (!reader.read(root, load.scene))
        return Result<SceneLoad>::failure(located(sourceName, reader.errorPath(), reader.problem()));
    for (const std::string& warning : reader.warnings()) load.warnings.push_back(located(sourceName, "", warning));
    if (reader.unlistedWarnings() > 0)
        load.warnings.push_back(
            located(sourceName, "", "and " + std::to_string(reader.unlistedWarnings()) + " more warnings"));
    return Result<SceneLoad>::success(std::move(load));
}

Result<SceneLoad> readSceneFile(const std::string& path) {
    // Non-blocking and regular files only: a FIFO or a device named as the
    // scene is refused at once instead of hanging or reading forever.
    const FileRead file = readRegularFile(path, kMaxSceneBytes);
    if (file.tooLarge)
        return Result<SceneLoad>::failure(located(
            path, "", sizeLimitProblem(file.size > 0 ? std::to_string(file.size)
                                                     : "more than " + std::to_string(kMaxSceneBytes))));
    if (!file.ok()) return Result<SceneLoad>::failure(located(path, "", file.problem));
    return parseScene(file.bytes, path);
}

Result<std::string> sceneModelPath(const std::string& scenePath, const Scene& scene) {
    if (scene.model.empty()) return Result<std::string>::success("");
    auto resolved = resolveInsideFolder(std::filesystem::path(scenePath).parent_path().string(), scene.model);
    if (!resolved) return Result<std::string>::failure(located(scenePath, "model", quoted(scene.model) + " " + resolved.error()));
    return resolved;
}

std::string sceneToJson(const Scene& scene) {
    OrderedJson doc = OrderedJson::object();
    doc[kVersionKey] = Scene::kVersion;
    doc["title"] = scene.title;
    doc["caption"] = scene.caption;

    OrderedJson euler = OrderedJson::object();
    euler["seq"] = scene.sequence.name();
    euler["deg"] = anglesJson(scene.eulerDeg);
    doc["euler"] = std::move(euler);

    const Quat& q = scene.quatState;
    doc["quaternion"] = OrderedJson::array({q.w, q.x, q.y, q.z});
    doc["slider_axes"] = sliderAxesName(scene.sliderAxes);

    OrderedJson camera = OrderedJson::object();
    camera["yaw_deg"] = scene.camera.yawDeg;
    camera["pitch_deg"] = scene.camera.pitchDeg;
    camera["distance"] = scene.camera.distance;
    camera["fov_deg"] = scene.camera.fovDeg;
    doc["camera"] = std::move(camera);

    OrderedJson view = OrderedJson::object();
    view["rings"] = scene.view.showRings;
    view["world_axes"] = scene.view.showWorldAxes;
    view["lock_meter"] = scene.view.showLockMeter;
    view["lost_direction"] = scene.view.showLostDirection;
    view["rotation_axis"] = scene.view.showRotationAxis;
    view["trail"] = scene.view.showTrail;
    doc["view"] = std::move(view);

    OrderedJson path = OrderedJson::object();
    path["enabled"] = scene.path.enabled;
    path["a_deg"] = anglesJson(scene.path.keyADeg);
    path["b_deg"] = anglesJson(scene.path.keyBDeg);
    path["interpolation"] = interpolationName(scene.path.interpolation);
    path["t"] = scene.path.t;
    path["playing"] = scene.path.playing;
    path["loop"] = scene.path.loop;
    path["speed"] = scene.path.speed;
    doc["path"] = std::move(path);

    if (scene.lesson.kind != LessonKind::None) {
        OrderedJson lesson = OrderedJson::object();
        lesson["kind"] = nameIn(kLessonNames, scene.lesson.kind);
        lesson["angle_deg"] = scene.lesson.angleDeg;
        lesson["vector"] = OrderedJson::array({scene.lesson.vector.x, scene.lesson.vector.y});
        lesson["drift_steps"] = scene.lesson.driftSteps;
        lesson["drift_step_deg"] = scene.lesson.driftStepDeg;
        lesson["drift_roundoff_scale"] = scene.lesson.driftRoundoffScale;
        lesson["optimiser_preset"] = scene.lesson.optimiserPreset;
        lesson["optimiser_method"] = nameIn(kMethodNames, scene.lesson.optimiserGaussNewton);
        lesson["optimiser_iteration"] = scene.lesson.optimiserIteration;
        doc["lesson"] = std::move(lesson);
    }

    doc["model"] = scene.model;

    std::string text;
    printJson(doc, 0, text);
    text += "\n";
    return text;
}

Result<bool> writeSceneFile(const Scene& scene, const std::string& path) {
    auto failure = [&path](const std::string& problem) {
        return Result<bool>::failure(located(path, "", "not saved: " + problem));
    };
    const std::string text = sceneToJson(scene);
    // Never write a file that would not load back (NaN, a pitch of 95°, ...).
    const auto check = parseScene(text, "");
    if (!check) return failure("the scene would not load back: " + check.error());
    auto written = writeFileAtomic(path, text);
    if (!written) return failure(written.error());
    return Result<bool>::success(true);
}

}  // namespace gimbal
