#include "app/script.h"

#include <cmath>
#include <filesystem>
#include <iterator>
#include <optional>
#include <sstream>

#include "app/keys.h"
#include "app/presets.h"
#include "core/euler.h"
#include "io/files.h"
#include "io/numbers.h"

namespace gimbal {

namespace {

using ParsedScript = Result<std::vector<ScriptLine>>;
using ParsedLine = Result<Command>;

// Splits a line into words; "double quoted" words may hold spaces.
Result<std::vector<std::string>> tokenize(const std::string& line) {
    std::vector<std::string> words;
    std::size_t i = 0;
    while (i < line.size()) {
        if (line[i] == ' ' || line[i] == '\t' || line[i] == '\r') {
            ++i;
        } else if (line[i] == '"') {
            const std::size_t end = line.find('"', i + 1);
            if (end == std::string::npos)
                return Result<std::vector<std::string>>::failure("a quoted name has no closing \"");
            words.push_back(line.substr(i + 1, end - i - 1));
            i = end + 1;
        } else {
            std::size_t end = i;
            while (end < line.size() && line[end] != ' ' && line[end] != '\t' && line[end] != '\r') ++end;
            words.push_back(line.substr(i, end - i));
            i = end;
        }
    }
    return Result<std::vector<std::string>>::success(std::move(words));
}

bool parseNumber(const std::string& text, double& out) {
    double value = 0.0;
    if (parseDecimalNumber(text, value) != NumberError::None || std::abs(value) > 1e6) return false;
    out = value;
    return true;
}

int sliderIndex(const std::string& name) {
    if (name == "alpha" || name == "α") return 0;
    if (name == "beta" || name == "β") return 1;
    if (name == "gamma" || name == "γ") return 2;
    return -1;
}

std::string resolve(const std::string& path, const std::string& folder) {
    const std::filesystem::path p(path);
    if (p.is_absolute() || folder.empty()) return path;
    return (std::filesystem::path(folder) / p).string();
}

// "path follow on|off", "path a|b A1 A2 A3", "path capture a|b",
// "path t T", "path play|pause", "path interpolation NAME".
ParsedLine parsePath(const std::vector<std::string>& w) {
    const std::string usage =
        "path takes follow on|off, a|b and three angles, capture a|b, t and a value, play, pause, or "
        "interpolation slerp|nlerp|lerp|matrix_lerp";
    const auto bad = [](std::string message) { return ParsedLine::failure(std::move(message)); };
    if (w.size() < 2) return bad(usage);
    const std::string& what = w[1];
    const auto keyframe = [](const std::string& name) -> std::optional<Keyframe> {
        if (name == "a" || name == "A") return Keyframe::A;
        if (name == "b" || name == "B") return Keyframe::B;
        return std::nullopt;
    };
    if (what == "follow" && w.size() == 3 && (w[2] == "on" || w[2] == "off")) {
        return ParsedLine::success(cmd::FollowPath{w[2] == "on"});
    }
    if (w.size() == 5 && keyframe(what)) {
        cmd::SetKeyframe set{*keyframe(what), glm::dvec3(0.0)};
        for (int i = 0; i < 3; ++i)
            if (!parseNumber(w[static_cast<std::size_t>(i) + 2], set.deg[i]))
                return bad("expected a number within ±1e6, got \"" + w[static_cast<std::size_t>(i) + 2] + "\"");
        return ParsedLine::success(set);
    }
    if (what == "capture" && w.size() == 3 && keyframe(w[2])) {
        return ParsedLine::success(cmd::CaptureKeyframe{*keyframe(w[2])});
    }
    if (what == "t" && w.size() == 3) {
        double t = 0.0;
        if (!parseNumber(w[2], t) || t < 0.0 || t > 1.0)
            return bad("path t: expected a number in [0, 1], got \"" + w[2] + "\"");
        return ParsedLine::success(cmd::SetPathT{t});
    }
    if ((what == "play" || what == "pause") && w.size() == 2) {
        return ParsedLine::success(cmd::PlayPath{what == "play"});
    }
    if (what == "interpolation" && w.size() == 3) {
        const auto interpolation = kPathInterpolationNames.parse(w[2]);
        if (!interpolation)
            return bad("path interpolation: expected " + kPathInterpolationNames.orList() + ", got \"" + w[2] + "\"");
        return ParsedLine::success(cmd::SetInterpolation{*interpolation});
    }
    return bad(usage);
}

// One line to one command, or what is wrong with it.
ParsedLine parseLine(const std::vector<std::string>& w, const std::string& folder) {
    const std::string& verb = w[0];
    const std::size_t args = w.size() - 1;
    auto needArgs = [&](std::size_t n) -> std::string {
        return args == n ? ""
                         : verb + " takes " + std::to_string(n) + (n == 1 ? " value" : " values") + ", got " +
                               std::to_string(args);
    };
    auto number = [&](std::size_t index, double& out) -> std::string {
        return parseNumber(w[index], out) ? "" : "expected a number within ±1e6, got \"" + w[index] + "\"";
    };
    std::string error;
    const auto bad = [](std::string message) { return ParsedLine::failure(std::move(message)); };
    if (verb == "set" || verb == "move") {
        if (!(error = needArgs(2)).empty()) return bad(error);
        const int slider = sliderIndex(w[1]);
        if (slider < 0) return bad("expected alpha, beta or gamma, got \"" + w[1] + "\"");
        double deg = 0.0;
        if (!(error = number(2, deg)).empty()) return bad(error);
        // A scripted move is not kept inside the slider's range: it is the
        // way to step β past a lock on purpose.
        if (verb == "set") return ParsedLine::success(cmd::SetSlider{slider, deg});
        return ParsedLine::success(cmd::NudgeSlider{slider, deg, true});
    }
    if (verb == "sequence") {
        if (!(error = needArgs(1)).empty()) return bad(error);
        const auto sequence = EulerSeq::parse(w[1]);
        if (!sequence) return bad("expected one of the 24 sequences (XYZ, zxz, ...), got \"" + w[1] + "\"");
        return ParsedLine::success(cmd::SetSequence{*sequence});
    }
    if (verb == "axes") {
        if (!(error = needArgs(1)).empty()) return bad(error);
        const auto axes = kSliderAxesNames.parse(w[1]);
        if (!axes) return bad("expected " + kSliderAxesNames.orList() + ", got \"" + w[1] + "\"");
        return ParsedLine::success(cmd::SetSliderAxes{*axes});
    }
    if (verb == "palette") {
        if (!(error = needArgs(1)).empty()) return bad(error);
        const auto palette = kPaletteNames.parse(w[1]);
        if (!palette) return bad("expected " + kPaletteNames.orList() + ", got \"" + w[1] + "\"");
        return ParsedLine::success(cmd::SetPalette{*palette});
    }
    if (verb == "sync" || verb == "reset" || verb == "reset-camera" || verb == "quit") {
        if (!(error = needArgs(0)).empty()) return bad(error);
        if (verb == "sync") return ParsedLine::success(cmd::SyncQuatToEuler{});
        if (verb == "reset") return ParsedLine::success(cmd::ResetOrientation{});
        if (verb == "reset-camera") return ParsedLine::success(cmd::ResetCamera{});
        return ParsedLine::success(cmd::Quit{});
    }
    if (verb == "preset") {
        if (!(error = needArgs(1)).empty()) return bad(error);
        double n = 0.0;
        if (parseNumber(w[1], n)) {
            if (n < 1.0 || n != std::floor(n) || n > static_cast<double>(presets().size()))
                return bad("expected a preset number from 1 to " + std::to_string(presets().size()) + ", got \"" +
                           w[1] + "\"");
            return ParsedLine::success(cmd::Preset{static_cast<int>(n) - 1});
        }
        if (const auto index = findPreset(w[1])) return ParsedLine::success(cmd::Preset{static_cast<int>(*index)});
        return bad("there is no preset called \"" + w[1] + "\"");
    }
    if (verb == "open" || verb == "save" || verb == "screenshot") {
        if (!(error = needArgs(1)).empty()) return bad(error);
        const std::string path = resolve(w[1], folder);
        if (verb == "open") return ParsedLine::success(cmd::Open{path});
        if (verb == "save") return ParsedLine::success(cmd::Save{path});
        return ParsedLine::success(cmd::Screenshot{path});
    }
    if (verb == "drop") {
        if (args == 0) return bad("drop takes one or more files");
        cmd::Drop drop;
        for (std::size_t i = 1; i < w.size(); ++i) drop.paths.push_back(resolve(w[i], folder));
        return ParsedLine::success(drop);
    }
    if (verb == "camera") {
        if (!(error = needArgs(3)).empty()) return bad(error);
        cmd::SetCamera camera;
        if (!(error = number(1, camera.yawDeg)).empty() || !(error = number(2, camera.pitchDeg)).empty() ||
            !(error = number(3, camera.distance)).empty())
            return bad(error);
        if (camera.pitchDeg < -89.0 || camera.pitchDeg > 89.0)
            return bad("camera pitch must lie in [-89, 89], got " + w[2]);
        if (camera.distance < 0.1 || camera.distance > 1000.0)
            return bad("camera distance must lie in [0.1, 1000], got " + w[3]);
        return ParsedLine::success(camera);
    }
    if (verb == "orbit") {
        if (!(error = needArgs(2)).empty()) return bad(error);
        cmd::Orbit orbit;
        if (!(error = number(1, orbit.dx)).empty() || !(error = number(2, orbit.dy)).empty()) return bad(error);
        return ParsedLine::success(orbit);
    }
    if (verb == "zoom") {
        if (!(error = needArgs(1)).empty()) return bad(error);
        cmd::Zoom zoom;
        if (!(error = number(1, zoom.steps)).empty()) return bad(error);
        return ParsedLine::success(zoom);
    }
    if (verb == "path") return parsePath(w);
    if (verb == "key") {
        if (!(error = needArgs(1)).empty()) return bad(error);
        const auto press = keyFromName(w[1]);
        if (!press) return bad("key " + w[1] + ": unknown key name (see docs/window.md)");
        return ParsedLine::success(cmd::Key{*press});
    }
    if (verb == "wait") {
        if (!(error = needArgs(1)).empty()) return bad(error);
        double n = 0.0;
        if (!parseNumber(w[1], n) || n < 1.0 || n > 100000.0 || n != std::floor(n))
            return bad("expected a whole number of frames from 1 to 100000, got \"" + w[1] + "\"");
        return ParsedLine::success(cmd::Wait{static_cast<int>(n)});
    }
    return bad("unknown command \"" + verb + "\"");
}

}  // namespace

Result<std::vector<ScriptLine>> parseScript(std::string_view text, const std::string& sourceName,
                                            const std::string& folder) {
    std::vector<ScriptLine> commands;
    std::istringstream lines{std::string(text)};
    std::string line;
    int number = 0;
    while (std::getline(lines, line)) {
        ++number;
        const std::size_t hash = line.find('#');
        std::string body = hash == std::string::npos ? line : line.substr(0, hash);
        const std::string where = sourceName + ":" + std::to_string(number) + ": ";
        if (line.find('\0') != std::string::npos) return ParsedScript::failure(where + "a NUL byte (a script is text)");
        const auto words = tokenize(body);
        if (!words) return ParsedScript::failure(where + words.error());
        if (words.value().empty()) continue;
        auto parsed = parseLine(words.value(), folder);
        if (!parsed) return ParsedScript::failure(where + parsed.error());
        ScriptLine command;
        command.command = parsed.take();
        // The source as written, without the comment, for messages and the dump.
        const std::size_t last = body.find_last_not_of(" \t\r");
        const std::size_t first = body.find_first_not_of(" \t\r");
        command.source = body.substr(first, last - first + 1);
        commands.push_back(std::move(command));
    }
    return ParsedScript::success(std::move(commands));
}

Result<std::vector<ScriptLine>> readScriptFile(const std::string& path) {
    // Non-blocking, regular files only (io/files.h): a FIFO is refused, not waited on.
    const FileRead file = readRegularFile(path, kMaxScriptBytes);
    if (file.tooLarge)
        return ParsedScript::failure(path + ": scripts are limited to " + std::to_string(kMaxScriptBytes) + " bytes");
    if (!file.ok()) return ParsedScript::failure(path + ": " + file.problem);
    return parseScript(file.bytes, path, std::filesystem::path(path).parent_path().string());
}

}  // namespace gimbal
