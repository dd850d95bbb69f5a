// batch.h — gimbal-convert --batch: one JSON object per input line, one JSON
// object per output line, in order.
//
// Input keys: a rotation, exactly one of "euler" {"seq", "deg": [3]}, "quat"
// [w, x, y, z], "matrix" [[3], [3], [3]] (rows), "axis_angle" {"axis": [3],
// "deg"}, "rotvec" [3] (radians), and optionally "to_seq"; or an operation
// (operations.h), exactly one of
//   "compose": {"a": ROTATION, "b": ROTATION}, and optionally "to_seq";
//   "apply": {"rotation": ROTATION, "vector": [3]};
//   "interp": {"a": ROTATION, "b": ROTATION, "t": t, and optionally "shortest": bool};
// where ROTATION is an object with one rotation key, {"quat": [1, 0, 0, 0]}.
// Output keys: see output.h.
// The parser is strict: unknown keys, duplicate keys, missing keys, wrong
// types or counts and nesting deeper than the format needs are errors.
// A bad line becomes {"error": "line N: ..."} on its own output line and the
// rest goes on. Empty lines are errors too, so that output line N always
// answers input line N. A line longer than maxLineBytes is skipped unread
// (an error line) without ever being held in memory whole.
// Output is flushed whenever the reader would wait for more input, so a
// program that writes one line and waits for its answer gets it.
#pragma once

#include "cli/convert.h"
#include "cli/operations.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace gimbal {

// Longest accepted input line, without its newline. A conversion needs about
// 200 bytes; a megabyte leaves room for any formatting and still bounds memory.
inline constexpr std::size_t kMaxBatchLineBytes = std::size_t{1} << 20;
// Deepest nesting accepted; the format itself needs 5
// ({"compose": {"a": {"euler": {"deg": [...]}}}}).
inline constexpr int kMaxBatchJsonDepth = 8;

// The request (a conversion or an operation) in one line of batch input (no
// newline), or an error naming the field. The message carries no line number. Plain conversion lines are read
// by the fast scanner of batch_scan.h, everything else by
// parseBatchRequestJson().
Result<Request> parseBatchRequest(std::string_view line);

// The same through the full JSON reader alone (io/json_reader.h, on
// nlohmann's parser): the reference the fast scanner is tested against, and
// the source of every error message.
Result<Request> parseBatchRequestJson(std::string_view line);

// Answers one line of batch input and appends one line of output, ending in
// '\n': the conversion or operation, or {"error": "line N: ..."}. Returns false for an
// error line. Any bytes at all may be passed: this is the fuzzers' entry point.
bool convertBatchLine(std::string_view line, std::uint64_t lineNumber, std::string& out);

// Appends {"error": "line N: message"} and a newline.
void appendLineError(std::uint64_t lineNumber, std::string_view message, std::string& out);

struct BatchOptions {
    std::size_t maxLineBytes = kMaxBatchLineBytes;
};

struct BatchSummary {
    std::uint64_t lines = 0;
    std::uint64_t badLines = 0;
    std::string ioError;  // empty unless reading or writing failed
};

// Reads inputFd to its end and writes the answers to outputFd.
BatchSummary runBatch(int inputFd, int outputFd, const BatchOptions& options = {});

}  // namespace gimbal
