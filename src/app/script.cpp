#include "app/script.h"

#include <cmath>
#include <filesystem>
#include <iterator>
#include <sstream>

#include "core/euler.h"
#include "io/files.h"
#include "io/numbers.h"

namespace gimbal {

namespace {

using Parsed = Result<std::vector<Command>>;

// Splits a line into words; "double quoted" words may hold spaces.
bool tokenize(const std::string& line, std::vector<std::string>& words, std::string& error) {
    std::size_t i = 0;
    while (i < line.size()) {
        if (line[i] == ' ' || line[i] == '\t' || line[i] == '\r') {
            ++i;
        } else if (line[i] == '"') {
            const std::size_t end = line.find('"', i + 1);
            if (end == std::string::npos) {
                error = "a quoted name has no closing \"";
                return false;
            }
            words.push_back(line.substr(i + 1, end - i - 1));
            i = end + 1;
        } else {
            std::size_t end = i;
            while (end < line.size() && line[end] != ' ' && line[end] != '\t' && line[end] != '\r') ++end;
            words.push_back(line.substr(i, end - i));
            i = end;
        }
    }
    return true;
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
std::string parsePath(const std::vector<std::string>& w, Command& c) {
    const std::string usage =
        "path takes follow on|off, a|b and three angles, capture a|b, t and a value, play, pause, or "
        "interpolation slerp|nlerp|lerp|matrix_lerp";
    if (w.size() < 2) return usage;
    const std::string& what = w[1];
    const auto keyframe = [&](const std::string& name) { return name == "a" || name == "A" ? 0 : name == "b" || name == "B" ? 1 : -1; };
    if (what == "follow" && w.size() == 3 && (w[2] == "on" || w[2] == "off")) {
        c.kind = CommandKind::FollowPath;
        c.count = w[2] == "on" ? 1 : 0;
        return "";
    }
    if (w.size() == 5 && keyframe(what) >= 0) {
        c.kind = CommandKind::SetKeyframe;
        c.slider = keyframe(what);
        double* out[3] = {&c.x, &c.y, &c.value};
        for (int i = 0; i < 3; ++i)
            if (!parseNumber(w[static_cast<std::size_t>(i) + 2], *out[i]))
                return "expected a number within ±1e6, got \"" + w[static_cast<std::size_t>(i) + 2] + "\"";
        return "";
    }
    if (what == "capture" && w.size() == 3 && keyframe(w[2]) >= 0) {
        c.kind = CommandKind::CaptureKeyframe;
        c.slider = keyframe(w[2]);
        return "";
    }
    if (what == "t" && w.size() == 3) {
        if (!parseNumber(w[2], c.value) || c.value < 0.0 || c.value > 1.0)
            return "path t: expected a number in [0, 1], got \"" + w[2] + "\"";
        c.kind = CommandKind::SetPathT;
        return "";
    }
    if ((what == "play" || what == "pause") && w.size() == 2) {
        c.kind = CommandKind::PlayPath;
        c.count = what == "play" ? 1 : 0;
        return "";
    }
    if (what == "interpolation" && w.size() == 3) {
        if (w[2] != "slerp" && w[2] != "nlerp" && w[2] != "lerp" && w[2] != "matrix_lerp")
            return "path interpolation: expected slerp, nlerp, lerp or matrix_lerp, got \"" + w[2] + "\"";
        c.kind = CommandKind::SetInterpolation;
        c.text = w[2];
        return "";
    }
    return usage;
}

// One line to one command; an empty message means success.
std::string parseLine(const std::vector<std::string>& w, const std::string& folder, Command& c) {
    const std::string& verb = w[0];
    const std::size_t args = w.size() - 1;
    auto needArgs = [&](std::size_t n) -> std::string {
        return args == n ? "" : verb + " takes " + std::to_string(n) + (n == 1 ? " value" : " values") + ", got " +
                                    std::to_string(args);
    };
    auto number = [&](std::size_t index, double& out) -> std::string {
        return parseNumber(w[index], out) ? "" : "expected a number within ±1e6, got \"" + w[index] + "\"";
    };
    std::string error;
    if (verb == "set" || verb == "move") {
        if (!(error = needArgs(2)).empty()) return error;
        c.kind = verb == "set" ? CommandKind::SetSlider : CommandKind::NudgeSlider;
        c.slider = sliderIndex(w[1]);
        if (c.slider < 0) return "expected alpha, beta or gamma, got \"" + w[1] + "\"";
        // A scripted move is not kept inside the slider's range: it is the
        // way to step β past a lock on purpose.
        c.beyondRange = verb == "move";
        return number(2, c.value);
    }
    if (verb == "sequence") {
        if (!(error = needArgs(1)).empty()) return error;
        if (!EulerSeq::parse(w[1])) return "expected one of the 24 sequences (XYZ, zxz, ...), got \"" + w[1] + "\"";
        c.kind = CommandKind::SetSequence;
        c.text = w[1];
        return "";
    }
    if (verb == "axes") {
        if (!(error = needArgs(1)).empty()) return error;
        if (w[1] != "world" && w[1] != "body") return "expected world or body, got \"" + w[1] + "\"";
        c.kind = CommandKind::SetSliderAxes;
        c.text = w[1];
        return "";
    }
    if (verb == "sync" || verb == "reset" || verb == "reset-camera" || verb == "quit") {
        if (!(error = needArgs(0)).empty()) return error;
        c.kind = verb == "sync"           ? CommandKind::SyncQuatToEuler
                 : verb == "reset"        ? CommandKind::ResetOrientation
                 : verb == "reset-camera" ? CommandKind::ResetCamera
                                          : CommandKind::Quit;
        return "";
    }
    if (verb == "preset") {
        if (!(error = needArgs(1)).empty()) return error;
        c.kind = CommandKind::Preset;
        double n = 0.0;
        if (parseNumber(w[1], n)) {
            if (n < 1.0 || n != std::floor(n)) return "expected a preset number from 1, got \"" + w[1] + "\"";
            c.count = static_cast<int>(n) - 1;
            c.text.clear();
        } else {
            c.count = -1;
            c.text = w[1];
        }
        return "";
    }
    if (verb == "open" || verb == "save" || verb == "screenshot") {
        if (!(error = needArgs(1)).empty()) return error;
        c.kind = verb == "open" ? CommandKind::Open : verb == "save" ? CommandKind::Save : CommandKind::Screenshot;
        c.paths = {resolve(w[1], folder)};
        return "";
    }
    if (verb == "drop") {
        if (args == 0) return "drop takes one or more files";
        c.kind = CommandKind::Drop;
        for (std::size_t i = 1; i < w.size(); ++i) c.paths.push_back(resolve(w[i], folder));
        return "";
    }
    if (verb == "camera") {
        if (!(error = needArgs(3)).empty()) return error;
        c.kind = CommandKind::SetCamera;
        if (!(error = number(1, c.x)).empty() || !(error = number(2, c.y)).empty() ||
            !(error = number(3, c.value)).empty())
            return error;
        if (c.y < -89.0 || c.y > 89.0) return "camera pitch must lie in [-89, 89], got " + w[2];
        if (c.value < 0.1 || c.value > 1000.0) return "camera distance must lie in [0.1, 1000], got " + w[3];
        return "";
    }
    if (verb == "orbit") {
        if (!(error = needArgs(2)).empty()) return error;
        c.kind = CommandKind::Orbit;
        if (!(error = number(1, c.x)).empty()) return error;
        return number(2, c.y);
    }
    if (verb == "zoom") {
        if (!(error = needArgs(1)).empty()) return error;
        c.kind = CommandKind::Zoom;
        return number(1, c.value);
    }
    if (verb == "path") return parsePath(w, c);
    if (verb == "key") {
        if (!(error = needArgs(1)).empty()) return error;
        c.kind = CommandKind::Key;
        c.text = w[1];
        return "";
    }
    if (verb == "wait") {
        if (!(error = needArgs(1)).empty()) return error;
        double n = 0.0;
        if (!parseNumber(w[1], n) || n < 1.0 || n > 100000.0 || n != std::floor(n))
            return "expected a whole number of frames from 1 to 100000, got \"" + w[1] + "\"";
        c.kind = CommandKind::Wait;
        c.count = static_cast<int>(n);
        return "";
    }
    return "unknown command \"" + verb + "\"";
}

}  // namespace

Result<std::vector<Command>> parseScript(std::string_view text, const std::string& sourceName,
                                         const std::string& folder) {
    std::vector<Command> commands;
    std::istringstream lines{std::string(text)};
    std::string line;
    int number = 0;
    while (std::getline(lines, line)) {
        ++number;
        const std::size_t hash = line.find('#');
        std::string body = hash == std::string::npos ? line : line.substr(0, hash);
        std::vector<std::string> words;
        std::string error;
        const std::string where = sourceName + ":" + std::to_string(number) + ": ";
        if (line.find('\0') != std::string::npos) return Parsed::failure(where + "a NUL byte (a script is text)");
        if (!tokenize(body, words, error)) return Parsed::failure(where + error);
        if (words.empty()) continue;
        Command command;
        error = parseLine(words, folder, command);
        if (!error.empty()) return Parsed::failure(where + error);
        // The source as written, without the comment, for messages and the dump.
        const std::size_t last = body.find_last_not_of(" \t\r");
        const std::size_t first = body.find_first_not_of(" \t\r");
        command.source = body.substr(first, last - first + 1);
        commands.push_back(std::move(command));
    }
    return Parsed::success(std::move(commands));
}

Result<std::vector<Command>> readScriptFile(const std::string& path) {
    // Non-blocking, regular files only (io/files.h): a FIFO is refused, not waited on.
    const FileRead file = readRegularFile(path, kMaxScriptBytes);
    if (file.tooLarge)
        return Parsed::failure(path + ": scripts are limited to " + std::to_string(kMaxScriptBytes) + " bytes");
    if (!file.ok()) return Parsed::failure(path + ": " + file.problem);
    return parseScript(file.bytes, path, std::filesystem::path(path).parent_path().string());
}

}  // namespace gimbal
