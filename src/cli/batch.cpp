// batch.cpp — the --batch line format and its bounded line reader (see batch.h).
#include "cli/batch.h"

#include "io/json_reader.h"
#include "io/messages.h"

#include "cli/batch_scan.h"
#include "cli/output.h"

#include <nlohmann/json.hpp>

#include <array>
#include <cerrno>
#include <cstring>
#include <initializer_list>
#include <optional>
#include <vector>

#include <unistd.h>

namespace gimbal {

namespace {

using Json = nlohmann::json;

// Longest piece of nlohmann's own parse message kept: its "last read" part
// can hold a whole megabyte-long token.
constexpr std::size_t kMaxParserMessageBytes = 160;
constexpr std::size_t kReadChunkBytes = std::size_t{64} << 10;
// Output is written when it grows past this, even in the middle of a chunk.
constexpr std::size_t kFlushBytes = std::size_t{256} << 10;

constexpr const char* kInputKinds = "euler, quat, matrix, axis_angle, rotvec, from_tool";
constexpr const char* kOperations = "compose, apply, interp";

constexpr JsonLimits kBatchJsonLimits{static_cast<std::size_t>(kMaxBatchJsonDepth), kNoJsonLimit};

// How the one strict JSON reader (io/json_reader.h) words its problems here.
std::string batchJsonWording(const JsonError& error) {
    switch (error.problem) {
        case JsonProblem::Syntax: {
            // "parse error at line 1, column 7: ...": lines are split before
            // parsing, so "line 1" is noise here.
            std::string message = error.message;
            const std::string atLine = "parse error at line 1, column ";
            if (message.compare(0, atLine.size(), atLine) == 0) message.replace(0, atLine.size(), "at column ");
            return "malformed JSON " + cutForMessage(message, kMaxParserMessageBytes);
        }
        case JsonProblem::NumberTooLarge:
            return (error.path.empty() ? std::string("value") : error.path) + ": " + cutForMessage(error.token, 40) +
                   " overflows a double (not a finite number)";
        case JsonProblem::NulByte:
            return "malformed JSON at column " + std::to_string(error.byte + 1) +
                   ": a NUL byte, which JSON text may not hold";
        case JsonProblem::DuplicateKey:
            return (error.path.empty() ? std::string() : error.path + ": ") + "duplicate key " +
                   quoteForMessage(error.key);
        case JsonProblem::TooDeep: return "nesting deeper than " + std::to_string(kMaxBatchJsonDepth) + " levels";
        case JsonProblem::StringTooLong:
        case JsonProblem::KeyTooLong: break;  // no limit is set
    }
    return "malformed JSON";
}

std::string describe(const Json& value) {
    if (value.is_string()) return "the string " + quoteForMessage(value.get_ref<const std::string&>());
    if (value.is_array()) return "an array of " + std::to_string(value.size());
    if (value.is_object()) return "an object";
    if (value.is_boolean()) return value.get<bool>() ? "true" : "false";
    return value.type_name();
}

Result<double> readNumber(const Json& value, const std::string& field) {
    if (!value.is_number()) return Result<double>::failure(field + ": expected a number, got " + describe(value));
    return Result<double>::success(value.get<double>());
}

template <std::size_t N>
Result<std::array<double, N>> readNumbers(const Json& value, const std::string& field) {
    using R = Result<std::array<double, N>>;
    if (!value.is_array() || value.size() != N)
        return R::failure(field + ": expected an array of " + std::to_string(N) + " numbers, got " + describe(value));
    std::array<double, N> numbers{};
    for (std::size_t n = 0; n < N; ++n) {
        const auto number = readNumber(value[n], field + '[' + std::to_string(n) + ']');
        if (!number) return R::failure(number.error());
        numbers[n] = number.value();
    }
    return R::success(numbers);
}

// Any number of numbers: their count is the reader's to check (a tool takes
// three angles or four quaternion numbers).
Result<std::vector<double>> readNumberList(const Json& value, const std::string& field) {
    using R = Result<std::vector<double>>;
    if (!value.is_array()) return R::failure(field + ": expected an array of numbers, got " + describe(value));
    std::vector<double> numbers;
    for (std::size_t n = 0; n < value.size(); ++n) {
        const auto number = readNumber(value[n], field + '[' + std::to_string(n) + ']');
        if (!number) return R::failure(number.error());
        numbers.push_back(number.value());
    }
    return R::success(std::move(numbers));
}

Result<std::string> readString(const Json& value, const std::string& field, const char* example) {
    if (!value.is_string())
        return Result<std::string>::failure(field + ": expected a string such as " + example + ", got " +
                                            describe(value));
    return Result<std::string>::success(value.get<std::string>());
}

// "\"a\", \"b\" and \"t\"".
std::string keyList(std::initializer_list<const char*> keys) {
    std::string list;
    std::size_t n = 0;
    for (const char* key : keys) {
        if (n > 0) list += n + 1 == keys.size() ? " and " : ", ";
        list += std::string("\"") + key + "\"";
        ++n;
    }
    return list;
}

bool isOneOf(const std::string& key, std::initializer_list<const char*> keys) {
    for (const char* candidate : keys)
        if (key == candidate) return true;
    return false;
}

// An object with exactly the keys `required`, and perhaps some of `optional`;
// the value is always true.
Result<bool> checkObjectKeys(const Json& value, const std::string& field, std::initializer_list<const char*> required,
                             std::initializer_list<const char*> optional = {}) {
    using R = Result<bool>;
    std::string expected = "an object with keys " + keyList(required);
    if (optional.size() > 0) expected += ", and optionally " + keyList(optional);
    if (!value.is_object()) return R::failure(field + ": expected " + expected + ", got " + describe(value));
    for (const auto& item : value.items())
        if (!isOneOf(item.key(), required) && !isOneOf(item.key(), optional))
            return R::failure(field + ": unknown key " + quoteForMessage(item.key()) + "; expected " + expected);
    for (const char* key : required)
        if (!value.contains(key)) return R::failure(field + ": missing key \"" + key + "\"; expected " + expected);
    return R::success(true);
}

Result<RotationInput> readInput(const std::string& kind, const Json& value) {
    using R = Result<RotationInput>;
    if (kind == "euler") {
        if (const auto keys = checkObjectKeys(value, "euler", {"seq", "deg"}); !keys) return R::failure(keys.error());
        auto seq = readString(value["seq"], "euler.seq", "\"XYZ\"");
        if (!seq) return R::failure(seq.error());
        const auto deg = readNumbers<3>(value["deg"], "euler.deg");
        if (!deg) return R::failure(deg.error());
        return R::success(EulerInput{seq.take(), deg.value()});
    }
    if (kind == "quat") {
        const auto wxyz = readNumbers<4>(value, "quat");
        if (!wxyz) return R::failure(wxyz.error());
        return R::success(QuatInput{wxyz.value()});
    }
    if (kind == "matrix") {
        if (!value.is_array() || value.size() != 3)
            return R::failure("matrix: expected an array of 3 rows of 3 numbers, got " + describe(value));
        MatrixInput matrix;
        for (std::size_t r = 0; r < 3; ++r) {
            const auto row = readNumbers<3>(value[r], "matrix[" + std::to_string(r) + "]");
            if (!row) return R::failure(row.error());
            matrix.rows[r] = row.value();
        }
        return R::success(matrix);
    }
    if (kind == "axis_angle") {
        if (const auto keys = checkObjectKeys(value, "axis_angle", {"axis", "deg"}); !keys)
            return R::failure(keys.error());
        const auto axis = readNumbers<3>(value["axis"], "axis_angle.axis");
        if (!axis) return R::failure(axis.error());
        const auto deg = readNumber(value["deg"], "axis_angle.deg");
        if (!deg) return R::failure(deg.error());
        return R::success(AxisAngleInput{axis.value(), deg.value()});
    }
    if (kind == "from_tool") {
        if (const auto keys = checkObjectKeys(value, "from_tool", {"tool", "values"}, {"order"}); !keys)
            return R::failure(keys.error());
        auto tool = readString(value["tool"], "from_tool.tool", "\"unity\"");
        if (!tool) return R::failure(tool.error());
        std::string order;
        if (value.contains("order")) {
            auto named = readString(value["order"], "from_tool.order", "\"ZYX\"");
            if (!named) return R::failure(named.error());
            order = named.take();
        }
        auto values = readNumberList(value["values"], "from_tool.values");
        if (!values) return R::failure(values.error());
        return R::success(ToolInput{tool.take(), std::move(order), values.take()});
    }
    const auto rad = readNumbers<3>(value, "rotvec");
    if (!rad) return R::failure(rad.error());
    return R::success(RotvecInput{rad.value()});
}

bool isInputKind(const std::string& key) {
    return isOneOf(key, {"euler", "quat", "matrix", "axis_angle", "rotvec", "from_tool"});
}

bool isOperation(const std::string& key) { return isOneOf(key, {"compose", "apply", "interp"}); }

// An operand: an object with exactly one rotation key, {"quat": [...]}.
// Messages start with its path, "compose.a".
Result<RotationInput> readRotation(const Json& value, const std::string& path) {
    using R = Result<RotationInput>;
    if (!value.is_object())
        return R::failure(path + ": expected an object with one rotation such as {\"quat\": [1, 0, 0, 0]}, got " +
                          describe(value));
    std::string kind;
    for (const auto& item : value.items()) {
        if (!isInputKind(item.key()))
            return R::failure(path + ": unknown key " + quoteForMessage(item.key()) + "; expected one of " +
                              kInputKinds);
        if (!kind.empty())
            return R::failure(path + ": more than one rotation given (" + kind + " and " + item.key() +
                              "); expected exactly one of " + kInputKinds);
        kind = item.key();
    }
    if (kind.empty()) return R::failure(path + ": no rotation given; expected exactly one of " + kInputKinds);
    auto input = readInput(kind, value[kind]);
    if (!input) return R::failure(path + "." + input.error());
    return input;
}

// toSeq is the line's "to_seq", which only compose takes.
Result<Request> readOperation(const std::string& operation, const Json& value, std::optional<std::string> toSeq) {
    using R = Result<Request>;
    if (toSeq && operation != "compose")
        return R::failure("to_seq: only a conversion and compose answer with Euler angles; " + operation + " has none");
    if (operation == "apply") {
        if (const auto keys = checkObjectKeys(value, "apply", {"rotation", "vector"}); !keys)
            return R::failure(keys.error());
        auto rotation = readRotation(value["rotation"], "apply.rotation");
        if (!rotation) return R::failure(rotation.error());
        const auto vector = readNumbers<3>(value["vector"], "apply.vector");
        if (!vector) return R::failure(vector.error());
        return R::success(ApplyRequest{rotation.take(), vector.value()});
    }
    const bool interp = operation == "interp";
    const auto keys = interp ? checkObjectKeys(value, "interp", {"a", "b", "t"}, {"shortest"})
                             : checkObjectKeys(value, "compose", {"a", "b"});
    if (!keys) return R::failure(keys.error());
    auto a = readRotation(value["a"], operation + ".a");
    if (!a) return R::failure(a.error());
    auto b = readRotation(value["b"], operation + ".b");
    if (!b) return R::failure(b.error());
    if (!interp) return R::success(ComposeRequest{a.take(), b.take(), std::move(toSeq)});
    InterpRequest request{a.take(), b.take()};
    const auto t = readNumber(value["t"], "interp.t");
    if (!t) return R::failure(t.error());
    request.t = t.value();
    if (value.contains("shortest")) {
        const Json& shortest = value["shortest"];
        if (!shortest.is_boolean())
            return R::failure("interp.shortest: expected true or false, got " + describe(shortest));
        request.shortest = shortest.get<bool>();
    }
    return R::success(std::move(request));
}

bool isBlank(std::string_view line) { return line.find_first_not_of(" \t\r") == std::string_view::npos; }

bool writeAll(int fd, std::string& buffer, std::string& ioError) {
    std::size_t done = 0;
    while (done < buffer.size()) {
        const ssize_t written = ::write(fd, buffer.data() + done, buffer.size() - done);
        if (written < 0) {
            if (errno == EINTR) continue;
            ioError = std::string("cannot write the output: ") + std::strerror(errno);
            return false;
        }
        done += static_cast<std::size_t>(written);
    }
    buffer.clear();
    return true;
}

}  // namespace

Result<Request> parseBatchRequest(std::string_view line) {
    // nlohmann's lexer (and so the fast scanner, which agrees with it) would
    // stop at a NUL byte and ignore the rest of the line.
    if (const std::size_t nul = line.find('\0'); nul != std::string_view::npos)
        return Result<Request>::failure("malformed JSON at column " + std::to_string(nul + 1) +
                                        ": a NUL byte, which JSON text may not hold");
    ConversionRequest request;
    if (scanBatchRequest(line, request)) return Result<Request>::success(std::move(request));
    return parseBatchRequestJson(line);
}

Result<Request> parseBatchRequestJson(std::string_view line) {
    using R = Result<Request>;
    if (isBlank(line)) return R::failure("empty line; expected one JSON object such as {\"quat\": [1, 0, 0, 0]}");
    const auto document = readJson(line, kBatchJsonLimits, batchJsonWording);
    if (!document) return R::failure(document.error());
    const Json& root = document.value();
    if (!root.is_object())
        return R::failure("expected a JSON object such as {\"quat\": [1, 0, 0, 0]}, got " + describe(root));

    std::optional<std::string> toSeq;
    bool tools = false;
    std::string kind;
    std::string operation;
    for (const auto& item : root.items()) {
        const std::string& key = item.key();
        if (key == "to_seq") {
            auto seq = readString(item.value(), "to_seq", "\"ZYX\"");
            if (!seq) return R::failure(seq.error());
            toSeq = seq.take();
        } else if (key == "tools") {
            if (!item.value().is_boolean())
                return R::failure("tools: expected true or false, got " + describe(item.value()));
            tools = item.value().get<bool>();
        } else if (isInputKind(key)) {
            if (!kind.empty())
                return R::failure("more than one rotation given (" + kind + " and " + key +
                                  "); expected exactly one of " + kInputKinds);
            kind = key;
        } else if (isOperation(key)) {
            if (!operation.empty())
                return R::failure("more than one operation given (" + operation + " and " + key +
                                  "); expected exactly one of " + kOperations);
            operation = key;
        } else {
            return R::failure("unknown key " + quoteForMessage(key) + "; expected one of " + kInputKinds + ", " +
                              kOperations + ", and optionally to_seq and tools");
        }
    }
    if (!kind.empty() && !operation.empty())
        return R::failure("a rotation and an operation given (" + kind + " and " + operation +
                          "); a line holds one rotation to convert or one operation");
    if (tools && !operation.empty())
        return R::failure("tools: only a conversion answers in other tools' forms; " + operation + " does not");
    if (!operation.empty()) return readOperation(operation, root[operation], std::move(toSeq));
    if (kind.empty())
        return R::failure(std::string("no rotation given; expected exactly one of ") + kInputKinds +
                          ", or an operation: " + kOperations);
    auto input = readInput(kind, root[kind]);
    if (!input) return R::failure(input.error());
    return R::success(ConversionRequest{input.take(), std::move(toSeq), tools});
}

void appendLineError(std::uint64_t lineNumber, std::string_view message, std::string& out) {
    // One bounded line, whatever the input held (a 3 MB string, a number of
    // a million digits): io/messages.h.
    appendErrorJson(oneLine("line " + std::to_string(lineNumber) + ": " + std::string(message)), out);
    out += '\n';
}

bool convertBatchLine(std::string_view line, std::uint64_t lineNumber, std::string& out) {
    const auto request = parseBatchRequest(line);
    if (!request) {
        appendLineError(lineNumber, request.error(), out);
        return false;
    }
    const auto answered = appendAnswer(request.value(), AnswerForm::Json, out);
    if (!answered) {
        appendLineError(lineNumber, answered.error(), out);
        return false;
    }
    out += '\n';
    return true;
}

BatchSummary runBatch(int inputFd, int outputFd, const BatchOptions& options) {
    BatchSummary summary;
    std::vector<char> chunk(kReadChunkBytes);
    std::string pending;  // a line split across reads; never longer than maxLineBytes
    bool overlong = false;
    std::string out;
    out.reserve(kFlushBytes + 4096);

    auto endLine = [&](std::string_view line) {
        ++summary.lines;
        bool ok = false;
        if (overlong) {
            appendLineError(
                summary.lines,
                "longer than " + std::to_string(options.maxLineBytes) + " bytes, the limit for one line; skipped", out);
        } else {
            // A Windows line end leaves a '\r' that is not part of the JSON text.
            if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
            ok = convertBatchLine(line, summary.lines, out);
        }
        if (!ok) ++summary.badLines;
        overlong = false;
    };

    for (;;) {
        // Flush before every read: the read may wait for a writer that waits
        // for these answers.
        if (!writeAll(outputFd, out, summary.ioError)) return summary;
        const ssize_t got = ::read(inputFd, chunk.data(), chunk.size());
        if (got < 0) {
            if (errno == EINTR) continue;
            summary.ioError = std::string("cannot read the input: ") + std::strerror(errno);
            return summary;
        }
        if (got == 0) break;
        const char* p = chunk.data();
        const char* const end = p + got;
        while (p < end) {
            const char* newline = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
            const std::size_t length = static_cast<std::size_t>((newline ? newline : end) - p);
            if (!overlong && pending.size() + length > options.maxLineBytes) {
                overlong = true;
                pending.clear();
            }
            if (!newline) {
                if (!overlong) pending.append(p, length);
                break;
            }
            if (overlong || pending.empty()) {
                endLine(std::string_view(p, length));  // straight from the chunk: no copy
            } else {
                pending.append(p, length);
                endLine(pending);
                pending.clear();
            }
            p = newline + 1;
            if (out.size() >= kFlushBytes && !writeAll(outputFd, out, summary.ioError)) return summary;
        }
    }
    if (overlong || !pending.empty()) endLine(pending);  // a last line without its newline
    writeAll(outputFd, out, summary.ioError);
    return summary;
}

}  // namespace gimbal
