// trace.cpp — gimbal-convert trace (see trace.h).
#include "cli/trace.h"

#include "cli/convert.h"
#include "core/euler_track.h"
#include "io/files.h"
#include "io/numbers.h"

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>

namespace gimbal {

namespace {

Result<std::string> takeTraceValue(const std::vector<std::string>& args, std::size_t& next, const std::string& flag,
                                   const char* expected) {
    using R = Result<std::string>;
    if (next == args.size() || (args[next].size() >= 2 && args[next].compare(0, 2, "--") == 0))
        return R::failure("trace: " + flag + ": expected " + expected);
    return R::success(args[next++]);
}

// One of two words: false for the first, true for the second.
Result<bool> takeChoice(const std::vector<std::string>& args, std::size_t& next, const std::string& flag,
                        const std::string& first, const std::string& second) {
    const std::string expected = first + " or " + second;
    const auto text = takeTraceValue(args, next, flag, expected.c_str());
    if (!text) return Result<bool>::failure(text.error());
    if (text.value() != first && text.value() != second)
        return Result<bool>::failure("trace: " + flag + ": " + quoteForMessage(text.value()) + " is not " + expected);
    return Result<bool>::success(text.value() == second);
}

// A decimal number of degrees in [low, high].
Result<double> takeDegrees(const std::vector<std::string>& args, std::size_t& next, const std::string& flag, double low,
                           double high, const char* expected) {
    const auto text = takeTraceValue(args, next, flag, expected);
    if (!text) return Result<double>::failure(text.error());
    double value = 0.0;
    if (parseDecimalNumber(text.value(), value) != NumberError::None || value < low || value > high)
        return Result<double>::failure("trace: " + flag + ": " + quoteForMessage(text.value()) + " is not " + expected);
    return Result<double>::success(value);
}

// Shortest text that reads back exactly; −0 printed as 0.
void appendNumber(std::string& out, double value) {
    char buffer[32];
    const auto written = std::to_chars(buffer, buffer + sizeof buffer, value + 0.0);
    out.append(buffer, written.ptr);
}

void appendTriple(std::string& out, const glm::dvec3& v, const char* open, const char* separator, const char* close) {
    out += open;
    appendNumber(out, v.x);
    out += separator;
    appendNumber(out, v.y);
    out += separator;
    appendNumber(out, v.z);
    out += close;
}

void appendSample(std::string& out, const TrackSample& s, TraceFormat format) {
    if (format == TraceFormat::Jsonl) {
        out += "{\"t\":";
        appendNumber(out, s.timeS);
        appendTriple(out, s.rawDeg, ",\"raw_deg\":[", ",", "]");
        appendTriple(out, s.filteredDeg, ",\"filtered_deg\":[", ",", "]");
        out += s.locked ? ",\"lock\":true" : ",\"lock\":false";
        out += ",\"lock_distance_deg\":";
        appendNumber(out, s.lockDistanceDeg);
        out += s.jump ? ",\"jump\":true}\n" : ",\"jump\":false}\n";
        return;
    }
    appendNumber(out, s.timeS);
    appendTriple(out, s.rawDeg, ",", ",", "");
    appendTriple(out, s.filteredDeg, ",", ",", "");
    out += s.locked ? ",1," : ",0,";
    appendNumber(out, s.lockDistanceDeg);
    out += s.jump ? ",1\n" : ",0\n";
}

std::string summaryLine(const TraceRequest& request, const Recording& recording, const EulerTrack& track) {
    // Keys in the order docs/gimbal-convert.md lists them.
    using json = nlohmann::ordered_json;
    const TrackSummary& s = track.summary;
    json events = json::array();
    for (const LockEvent& event : s.lockEvents)
        events.push_back(
            {{"start_s", event.startS}, {"end_s", event.endS}, {"samples", event.lastSample - event.firstSample + 1}});
    json summary = json::object();
    summary["file"] = recording.source;
    summary["format"] = recording.format == RecordingFormat::Csv ? "csv" : "bvh";
    if (recording.format == RecordingFormat::Bvh) summary["joint"] = recording.joint;
    summary["seq"] = request.seq.name();
    summary["margin_deg"] = request.marginDeg;
    summary["jump_threshold_deg"] = request.jumpThresholdDeg;
    summary["samples"] = s.samples;
    summary["start_s"] = recording.samples.front().timeS;
    summary["end_s"] = recording.samples.back().timeS;
    summary["closest_lock_distance_deg"] = s.closestLockDistanceDeg;
    summary["lock_events"] = events;
    summary["jumps"] = s.jumps;
    summary["largest_jump"] = s.largestJump ? json{{"t", s.largestJump->timeS},
                                                   {"angle", s.largestJump->angle},
                                                   {"change_deg", s.largestJump->changeDeg}}
                                            : json(nullptr);
    const std::string text = json{{"summary", summary}}.dump(-1, ' ', false, json::error_handler_t::replace);
    return (request.format == TraceFormat::Csv ? "# summary " : "") + text + "\n";
}

}  // namespace

Result<TraceRequest> parseTraceArguments(const std::vector<std::string>& args, std::size_t next) {
    using R = Result<TraceRequest>;
    TraceRequest request;
    std::vector<std::string> seen;
    bool pathGiven = false;
    while (next < args.size()) {
        const std::string& arg = args[next++];
        const bool flag = arg.size() > 1 && arg[0] == '-';
        if (flag) {
            for (const std::string& earlier : seen)
                if (earlier == arg) return R::failure("trace: " + arg + " given twice");
            seen.push_back(arg);
        }
        if (arg == "--seq" || arg == "--euler") {
            const auto text = takeTraceValue(args, next, arg, "a sequence such as ZYX");
            if (!text) return R::failure(text.error());
            const auto seq = parseEulerSeq(text.value(), "trace: " + arg);
            if (!seq) return R::failure(seq.error());
            if (arg == "--seq")
                request.seq = seq.value();
            else
                request.recording.eulerSeq = seq.value();
        } else if (arg == "--margin") {
            const auto margin = takeDegrees(args, next, arg, 0.0, 90.0, "an angle in degrees from 0 to 90");
            if (!margin) return R::failure(margin.error());
            request.marginDeg = margin.value();
        } else if (arg == "--jump") {
            const auto jump = takeDegrees(args, next, arg, 0.0, 180.0, "an angle in degrees from 0 to 180");
            if (!jump) return R::failure(jump.error());
            request.jumpThresholdDeg = jump.value();
        } else if (arg == "--format") {
            const auto csv = takeChoice(args, next, arg, "jsonl", "csv");
            if (!csv) return R::failure(csv.error());
            request.format = csv.value() ? TraceFormat::Csv : TraceFormat::Jsonl;
        } else if (arg == "--summary-only") {
            request.summaryOnly = true;
        } else if (arg == "--joint") {
            const auto text = takeTraceValue(args, next, arg, "a joint name of the BVH file");
            if (!text) return R::failure(text.error());
            request.recording.joint = text.value();
        } else if (arg == "--quat-order") {
            const auto xyzw = takeChoice(args, next, arg, "wxyz", "xyzw");
            if (!xyzw) return R::failure(xyzw.error());
            request.recording.quatOrder = xyzw.value() ? QuatOrder::Xyzw : QuatOrder::Wxyz;
        } else if (arg == "--unit") {
            const auto rad = takeChoice(args, next, arg, "deg", "rad");
            if (!rad) return R::failure(rad.error());
            request.recording.eulerUnit = rad.value() ? AngleUnit::Rad : AngleUnit::Deg;
        } else if (flag) {
            return R::failure("trace: unknown flag " + quoteForMessage(arg));
        } else if (pathGiven) {
            return R::failure("trace: unexpected argument " + quoteForMessage(arg) + ": one recording at a time");
        } else {
            request.path = arg;
            pathGiven = true;
        }
    }
    if (!pathGiven) return R::failure("trace: no recording given: gimbal-convert trace FILE.csv|FILE.bvh");
    if (request.recording.eulerSeq.has_value() != request.recording.eulerUnit.has_value())
        return R::failure("trace: --euler SEQ and --unit deg|rad go together");
    return R::success(request);
}

Result<bool> runTrace(const TraceRequest& request) {
    const auto recording = readRecordingFile(request.path, request.recording);
    if (!recording) return Result<bool>::failure(recording.error());
    const EulerTrack track =
        analyseTrack(recording.value().samples, {request.seq, request.marginDeg, request.jumpThresholdDeg});
    // Written in pieces of about 1 MiB: a million samples make some 150 MB.
    constexpr std::size_t kPieceBytes = 1u << 20;
    std::string out;
    if (!request.summaryOnly) {
        if (request.format == TraceFormat::Csv)
            out +=
                "t,raw_deg_1,raw_deg_2,raw_deg_3,filtered_deg_1,filtered_deg_2,filtered_deg_3,lock,"
                "lock_distance_deg,jump\n";
        for (const TrackSample& sample : track.samples) {
            appendSample(out, sample, request.format);
            if (out.size() >= kPieceBytes) {
                if (!writeStandardOutput(out)) return Result<bool>::success(false);
                out.clear();
            }
        }
    }
    out += summaryLine(request, recording.value(), track);
    return Result<bool>::success(writeStandardOutput(out));
}

}  // namespace gimbal
