// recording.cpp — the CSV reader and the file front door (see recording.h);
// the BVH reader is recording_bvh.cpp.
#include "scene/recording.h"

#include "io/files.h"
#include "io/messages.h"
#include "io/numbers.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <utility>

namespace gimbal {

namespace {
namespace csv {

// A quoted excerpt of what the file holds, safe for a one-line message.
std::string inQuotes(std::string_view text) { return "\"" + printable(text, 40) + "\""; }

std::string lowered(std::string_view text) {
    std::string out(text);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

struct Field {
    std::string_view text;
    std::size_t column = 1;  // of its first byte after spaces, from 1
};

// The fields of one line, split at commas, spaces and tabs around each
// trimmed. At most maxFields + 1 are kept (one more says "too many").
std::vector<Field> splitFields(std::string_view line, std::size_t maxFields) {
    std::vector<Field> fields;
    std::size_t start = 0;
    while (fields.size() <= maxFields) {
        const std::size_t comma = line.find(',', start);
        const std::size_t end = comma == std::string_view::npos ? line.size() : comma;
        std::size_t first = start;
        std::size_t last = end;
        while (first < last && (line[first] == ' ' || line[first] == '\t')) ++first;
        while (last > first && (line[last - 1] == ' ' || line[last - 1] == '\t')) --last;
        fields.push_back({line.substr(first, last - first), first + 1});
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    return fields;
}

// Which columns hold what; npos for none.
constexpr std::size_t kNone = static_cast<std::size_t>(-1);

struct CsvLayout {
    std::size_t time = kNone;
    std::array<std::size_t, 4> quat{kNone, kNone, kNone, kNone};  // w, x, y, z
    std::array<std::size_t, 3> euler{kNone, kNone, kNone};
    EulerSeq seq;
    AngleUnit unit = AngleUnit::Deg;
    bool isQuat = false;
};

// "ZYX_deg_2" → (ZYX, deg, 2).
struct EulerColumnName {
    EulerSeq seq;
    AngleUnit unit = AngleUnit::Deg;
    int index = 1;
};
std::optional<EulerColumnName> eulerColumnName(std::string_view name) {
    if (name.size() < 9 || name[3] != '_' || name[name.size() - 2] != '_') return std::nullopt;
    const auto seq = EulerSeq::parse(name.substr(0, 3));
    if (!seq) return std::nullopt;
    const std::string unit = lowered(name.substr(4, name.size() - 6));
    const char index = name.back();
    if ((unit != "deg" && unit != "rad") || index < '1' || index > '3') return std::nullopt;
    return EulerColumnName{*seq, unit == "deg" ? AngleUnit::Deg : AngleUnit::Rad, index - '0'};
}

class CsvReader {
public:
    CsvReader(std::string_view text, const std::string& source, const RecordingOptions& options)
        : text_(text), source_(source), options_(options) {}

    Result<Recording> read() {
        Recording recording;
        recording.format = RecordingFormat::Csv;
        recording.source = source_;
        std::vector<Field> header;
        std::size_t lineStart = 0;
        bool blankSeen = false;
        std::size_t blankLine = 0;
        while (lineStart < text_.size()) {
            std::size_t lineEnd = text_.find('\n', lineStart);
            const std::size_t next = lineEnd == std::string_view::npos ? text_.size() : lineEnd + 1;
            if (lineEnd == std::string_view::npos) lineEnd = text_.size();
            std::string_view line = text_.substr(lineStart, lineEnd - lineStart);
            if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
            ++lineNumber_;
            lineStart = next;
            if (!line.empty() && line[0] == '#') continue;
            if (line.find_first_not_of(" \t") == std::string_view::npos) {
                if (!blankSeen) blankLine = lineNumber_;
                blankSeen = true;
                continue;
            }
            if (blankSeen) return failure(blankLine, 1, "an empty line before the end of the table");
            if (line.find('\0') != std::string_view::npos)
                return failure(lineNumber_, line.find('\0') + 1, "a NUL byte");
            std::vector<Field> fields = splitFields(line, kMaxCsvColumns);
            if (header.empty()) {
                if (fields.size() > kMaxCsvColumns)
                    return failure(lineNumber_, fields.back().column,
                                   "more than " + std::to_string(kMaxCsvColumns) + " columns");
                header = std::move(fields);
                if (auto layout = readHeader(header); !layout.ok()) return Result<Recording>::failure(layout.error());
                continue;
            }
            if (fields.size() != header.size())
                return failure(lineNumber_,
                               fields.size() > header.size() ? fields[header.size()].column : line.size() + 1,
                               std::to_string(fields.size() > kMaxCsvColumns ? kMaxCsvColumns + 1 : fields.size()) +
                                   (fields.size() > kMaxCsvColumns ? "+" : "") + " fields, the header has " +
                                   std::to_string(header.size()));
            if (recording.samples.size() == options_.maxSamples)
                return failure(lineNumber_, 1,
                               "more than " + std::to_string(options_.maxSamples) +
                                   " rows; recordings are limited to " + std::to_string(options_.maxSamples) +
                                   " samples");
            auto sample = readRow(fields, header, recording.samples);
            if (!sample.ok()) return Result<Recording>::failure(sample.error());
            recording.samples.push_back(sample.value());
        }
        if (header.empty())
            return failure(lineNumber_ == 0 ? 1 : lineNumber_, 1, "no header row (the file holds no table)");
        if (recording.samples.empty()) return failure(lineNumber_, 1, "no rows after the header");
        return Result<Recording>::success(std::move(recording));
    }

private:
    Result<Recording> failure(std::size_t line, std::size_t column, const std::string& problem) const {
        return Result<Recording>::failure(source_ + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " +
                                          problem);
    }

    Result<bool> headerFailure(std::size_t column, const std::string& problem) const {
        return Result<bool>::failure(failure(lineNumber_, column, problem).error());
    }

    Result<bool> readHeader(const std::vector<Field>& header) {
        std::array<std::size_t, 4> wxyz{kNone, kNone, kNone, kNone};
        std::array<std::size_t, 4> qwxyz{kNone, kNone, kNone, kNone};
        std::array<std::size_t, 4> q0123{kNone, kNone, kNone, kNone};
        std::array<std::size_t, 3> aNumbered{kNone, kNone, kNone};
        std::array<std::size_t, 3> named{kNone, kNone, kNone};
        std::optional<EulerColumnName> namedConvention;
        for (std::size_t n = 0; n < header.size(); ++n) {
            const Field& field = header[n];
            if (field.text.empty())
                return headerFailure(field.column, "column " + std::to_string(n + 1) + " has no name");
            for (std::size_t m = 0; m < n; ++m)
                if (header[m].text == field.text)
                    return headerFailure(field.column, "column " + inQuotes(std::string(field.text)) +
                                                           " named twice (columns " + std::to_string(m + 1) + " and " +
                                                           std::to_string(n + 1) + ")");
            const std::string name = lowered(field.text);
            const auto take = [&](std::size_t& slot) -> Result<bool> {
                if (slot != kNone)
                    return headerFailure(field.column, "column " + inQuotes(std::string(field.text)) +
                                                           " says the same as column " + std::to_string(slot + 1));
                slot = n;
                return Result<bool>::success(true);
            };
            Result<bool> taken = Result<bool>::success(true);
            static constexpr const char* kWxyz[] = {"w", "x", "y", "z"};
            static constexpr const char* kQwxyz[] = {"qw", "qx", "qy", "qz"};
            static constexpr const char* kQ0123[] = {"q0", "q1", "q2", "q3"};
            static constexpr const char* kA123[] = {"a1", "a2", "a3"};
            if (name == "t" || name == "time") taken = take(layout_.time);
            for (std::size_t k = 0; k < 4; ++k) {
                if (name == kWxyz[k]) taken = take(wxyz[k]);
                if (name == kQwxyz[k]) taken = take(qwxyz[k]);
                if (name == kQ0123[k]) taken = take(q0123[k]);
            }
            for (std::size_t k = 0; k < 3; ++k)
                if (name == kA123[k]) taken = take(aNumbered[k]);
            if (const auto euler = eulerColumnName(field.text)) {
                if (namedConvention && (namedConvention->seq != euler->seq || namedConvention->unit != euler->unit))
                    return headerFailure(field.column,
                                         "column " + inQuotes(std::string(field.text)) +
                                             " names another convention than the Euler columns before it");
                namedConvention = euler;
                taken = take(named[static_cast<std::size_t>(euler->index - 1)]);
            }
            if (!taken.ok()) return taken;
        }
        const std::size_t end = header.back().column + header.back().text.size();
        if (layout_.time == kNone) return headerFailure(1, "no time column: name one \"t\" or \"time\" (seconds)");

        // Exactly one orientation: a complete set of one kind.
        const auto count = [](const auto& slots) {
            return static_cast<std::size_t>(
                std::count_if(slots.begin(), slots.end(), [](std::size_t s) { return s != kNone; }));
        };
        const std::size_t forms =
            (count(wxyz) > 0) + (count(qwxyz) > 0) + (count(q0123) > 0) + (count(aNumbered) > 0) + (count(named) > 0);
        if (forms == 0)
            return headerFailure(end,
                                 "no orientation columns: expected w,x,y,z or qw,qx,qy,qz or q0..q3 (a quaternion), "
                                 "or SEQ_UNIT_1..3 or a1,a2,a3 (Euler angles)");
        if (forms > 1)
            return headerFailure(end,
                                 "more than one orientation: give one quaternion (w,x,y,z / qw,qx,qy,qz / q0..q3) "
                                 "or one set of Euler angles (SEQ_UNIT_1..3 / a1,a2,a3)");
        const auto missing = [&](const auto& slots, const char* const* names, std::size_t size) -> Result<bool> {
            for (std::size_t k = 0; k < size; ++k)
                if (slots[k] == kNone)
                    return headerFailure(end, std::string("column ") + inQuotes(names[k]) + " is missing");
            return Result<bool>::success(true);
        };
        static constexpr const char* kWxyzNames[] = {"w", "x", "y", "z"};
        static constexpr const char* kQwxyzNames[] = {"qw", "qx", "qy", "qz"};
        static constexpr const char* kQ0123Names[] = {"q0", "q1", "q2", "q3"};
        static constexpr const char* kANames[] = {"a1", "a2", "a3"};
        if (count(wxyz) > 0 || count(qwxyz) > 0 || count(q0123) > 0) {
            layout_.isQuat = true;
            const auto& slots = count(wxyz) > 0 ? wxyz : count(qwxyz) > 0 ? qwxyz : q0123;
            const char* const* names = count(wxyz) > 0 ? kWxyzNames : count(qwxyz) > 0 ? kQwxyzNames : kQ0123Names;
            if (auto ok = missing(slots, names, 4); !ok.ok()) return ok;
            layout_.quat = slots;
            if (count(q0123) > 0 && options_.quatOrder == QuatOrder::Xyzw)
                layout_.quat = {q0123[3], q0123[0], q0123[1], q0123[2]};
            if (options_.eulerSeq || options_.eulerUnit)
                return headerFailure(end,
                                     "--euler and --unit are for Euler angle columns; this table holds a quaternion");
            return Result<bool>::success(true);
        }
        if (options_.quatOrder == QuatOrder::Xyzw)
            return headerFailure(end, "--quat-order is for q0..q3 columns; this table holds Euler angles");
        if (count(named) > 0) {
            for (std::size_t k = 0; k < 3; ++k)
                if (named[k] == kNone)
                    return headerFailure(end, "column " + namedConvention->seq.name() +
                                                  (namedConvention->unit == AngleUnit::Deg ? "_deg_" : "_rad_") +
                                                  std::to_string(k + 1) + " is missing");
            if (options_.eulerSeq && *options_.eulerSeq != namedConvention->seq)
                return headerFailure(end, "--euler " + options_.eulerSeq->name() + " disagrees with the header's " +
                                              namedConvention->seq.name());
            if (options_.eulerUnit && *options_.eulerUnit != namedConvention->unit)
                return headerFailure(end, "--unit disagrees with the header's unit");
            layout_.euler = named;
            layout_.seq = namedConvention->seq;
            layout_.unit = namedConvention->unit;
            return Result<bool>::success(true);
        }
        if (auto ok = missing(aNumbered, kANames, 3); !ok.ok()) return ok;
        if (!options_.eulerSeq || !options_.eulerUnit)
            return headerFailure(end,
                                 "columns a1, a2, a3 need their convention: --euler SEQ --unit deg|rad "
                                 "(or name them like ZYX_deg_1, ZYX_deg_2, ZYX_deg_3)");
        layout_.euler = aNumbered;
        layout_.seq = *options_.eulerSeq;
        layout_.unit = *options_.eulerUnit;
        return Result<bool>::success(true);
    }

    Result<double> number(const std::vector<Field>& fields, const std::vector<Field>& header,
                          std::size_t column) const {
        const Field& field = fields[column];
        double value = 0.0;
        const NumberError error = parseDecimalNumber(field.text, value);
        if (error == NumberError::None) return Result<double>::success(value);
        const std::string name = inQuotes(std::string(header[column].text));
        const std::string quoted = inQuotes(std::string(field.text));
        const std::string problem = field.text.empty() ? "column " + name + " is empty"
                                    : error == NumberError::OutOfRange
                                        ? "column " + name + ": " + quoted + " overflows a double (not a finite number)"
                                        : "column " + name + ": " + quoted + " is not a decimal number";
        return Result<double>::failure(failure(lineNumber_, field.column, problem).error());
    }

    Result<TimedQuat> readRow(const std::vector<Field>& fields, const std::vector<Field>& header,
                              const std::vector<TimedQuat>& before) const {
        using R = Result<TimedQuat>;
        const auto fail = [&](std::size_t column, const std::string& problem) {
            return R::failure(failure(lineNumber_, fields[column].column, problem).error());
        };
        TimedQuat sample;
        const auto time = number(fields, header, layout_.time);
        if (!time.ok()) return R::failure(time.error());
        sample.timeS = time.value();
        if (!before.empty() && sample.timeS < before.back().timeS)
            return fail(layout_.time, "time goes backwards: " + formatNumber(sample.timeS) + " s after " +
                                          formatNumber(before.back().timeS) + " s");
        if (layout_.isQuat) {
            std::array<double, 4> wxyz{};
            for (std::size_t k = 0; k < 4; ++k) {
                const auto value = number(fields, header, layout_.quat[k]);
                if (!value.ok()) return R::failure(value.error());
                wxyz[k] = value.value();
            }
            const Quat q(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
            const std::size_t first = *std::min_element(layout_.quat.begin(), layout_.quat.end());
            const double length = norm(q);
            if (length == 0.0) return fail(first, "the quaternion is zero, not a rotation");
            if (!std::isfinite(length) || std::abs(length - 1.0) > kRecordingQuatNormTolerance)
                return fail(first, "the quaternion's norm is " + formatNumber(length) + ", not within " +
                                       formatNumber(kRecordingQuatNormTolerance) + " of 1");
            sample.q = q / length;
            return R::success(sample);
        }
        glm::dvec3 anglesRad(0.0);
        for (std::size_t k = 0; k < 3; ++k) {
            const auto value = number(fields, header, layout_.euler[k]);
            if (!value.ok()) return R::failure(value.error());
            const double deg = layout_.unit == AngleUnit::Deg ? value.value() : radToDeg(value.value());
            if (!(std::abs(deg) <= kMaxRecordingAngleDeg))
                return fail(
                    layout_.euler[k],
                    "column " + inQuotes(std::string(header[layout_.euler[k]].text)) + ": " +
                        formatNumber(value.value()) +
                        (layout_.unit == AngleUnit::Rad ? " rad (" + formatNumber(deg) + " degrees)" : std::string()) +
                        " is outside [-1e6, 1e6] degrees");
            anglesRad[static_cast<glm::length_t>(k)] = degToRad(deg);
        }
        sample.q = eulerToQuat(layout_.seq, anglesRad);
        return R::success(sample);
    }

    std::string_view text_;
    const std::string& source_;
    const RecordingOptions& options_;
    std::size_t lineNumber_ = 0;
    CsvLayout layout_;
};

bool endsWithNoCase(const std::string& text, std::string_view suffix) {
    return text.size() >= suffix.size() &&
           lowered(std::string_view(text).substr(text.size() - suffix.size())) == suffix;
}

}  // namespace csv
}  // namespace

std::string recordingSizeProblem(const std::string& size) {
    return "the file is " + size + " bytes; recordings are limited to " + std::to_string(kMaxRecordingBytes) +
           " bytes (1 GiB)";
}

Result<Recording> parseCsvRecording(std::string_view text, const std::string& source, const RecordingOptions& options) {
    if (text.size() > kMaxRecordingBytes)
        return Result<Recording>::failure(source + ": " + recordingSizeProblem(std::to_string(text.size())));
    return csv::CsvReader(text, source, options).read();
}

Result<Recording> readRecordingFile(const std::string& path, const RecordingOptions& options) {
    const bool isCsv = csv::endsWithNoCase(path, ".csv");
    const bool bvh = csv::endsWithNoCase(path, ".bvh");
    if (!isCsv && !bvh) return Result<Recording>::failure(path + ": not a recording: expected a .csv or .bvh file");
    const FileRead file = readRegularFile(path, kMaxRecordingBytes);
    if (file.tooLarge)
        return Result<Recording>::failure(
            path + ": " +
            recordingSizeProblem(file.size > 0 ? std::to_string(file.size)
                                               : "more than " + std::to_string(kMaxRecordingBytes)));
    if (!file.ok()) return Result<Recording>::failure(path + ": " + file.problem);
    return isCsv ? parseCsvRecording(file.bytes, path, options) : parseBvhRecording(file.bytes, path, options);
}

}  // namespace gimbal
