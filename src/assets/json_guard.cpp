// json_guard.cpp — depth scan, path-aware parse errors, printable text.
#include "assets/json_guard.h"

#include <cstdint>
#include <cstring>
#include <vector>

#include "io/messages.h"

namespace gimbal {
namespace detail {

std::string checkJsonDepth(const char* text, std::size_t size, std::size_t maxDepth) {
    std::size_t depth = 0;
    bool inString = false;
    bool escaped = false;
    for (std::size_t i = 0; i < size; ++i) {
        const char c = text[i];
        if (inString) {
            // Brackets inside strings do not nest; a backslash hides the next
            // character, so "\"" does not end the string.
            if (escaped) {
                escaped = false;
            } else if (c == '\\') {
                escaped = true;
            } else if (c == '"') {
                inString = false;
            }
            continue;
        }
        if (c == '"') {
            inString = true;
        } else if (c == '[' || c == '{') {
            if (++depth > maxDepth) {
                return "JSON nests deeper than " + std::to_string(maxDepth) +
                       " levels (at byte " + std::to_string(i) + ")";
            }
        } else if ((c == ']' || c == '}') && depth > 0) {
            // Unbalanced closers are left for the parser to report.
            --depth;
        }
    }
    return {};
}

namespace {

using json = nlohmann::json;

// Follows the parser through the document only to say where it failed.
class PathTracker : public nlohmann::json_sax<json> {
public:
    bool null() override { return value(); }
    bool boolean(bool) override { return value(); }
    bool number_integer(number_integer_t) override { return value(); }
    bool number_unsigned(number_unsigned_t) override { return value(); }
    bool number_float(number_float_t, const string_t&) override { return value(); }
    bool string(string_t&) override { return value(); }
    bool binary(binary_t&) override { return value(); }
    bool start_object(std::size_t) override {
        frames_.push_back(Frame{false, 0, {}, false});
        return true;
    }
    bool key(string_t& name) override {
        frames_.back().key = name;
        frames_.back().hasKey = true;
        return true;
    }
    bool end_object() override { return close(); }
    bool start_array(std::size_t) override {
        frames_.push_back(Frame{true, 0, {}, false});
        return true;
    }
    bool end_array() override { return close(); }
    bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) override {
        message_ = e.what();
        return false;
    }

    std::string path() const {
        std::string p;
        for (const Frame& f : frames_) {
            if (f.array) {
                p += "[" + std::to_string(f.index) + "]";
            } else if (f.hasKey) {
                p += (p.empty() ? "" : ".") + printable(f.key, 40);
            }
        }
        return p;
    }
    const std::string& message() const { return message_; }

private:
    struct Frame {
        bool array;
        std::size_t index;  // the element being read, in an array
        std::string key;    // the member being read, in an object
        bool hasKey;
    };

    bool value() {
        if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
        return true;
    }
    bool close() {
        frames_.pop_back();
        return value();
    }

    std::vector<Frame> frames_;
    std::string message_;
};

// nlohmann's what() starts with "[json.exception.parse_error.101] ".
std::string withoutExceptionTag(const std::string& what) {
    if (!what.empty() && what[0] == '[') {
        const std::size_t end = what.find("] ");
        if (end != std::string::npos) return what.substr(end + 2);
    }
    return what;
}

}  // namespace

std::string parseJson(const char* text, std::size_t size, nlohmann::json& out) {
    // nlohmann's lexer takes a NUL byte for the end of the input and ignores
    // the rest; strict JSON means the whole text. The NUL is reported unless
    // an error comes before it.
    const void* nulAt = std::memchr(text, 0, size);
    const std::size_t nul = nulAt ? static_cast<std::size_t>(static_cast<const char*>(nulAt) - text) : size;
    const std::string nulProblem =
        "JSON error: byte " + std::to_string(nul) + " is a NUL byte, which JSON text may not hold";
    try {
        out = json::parse(text, text + size);
        if (nul < size) {
            out = nlohmann::json();
            return nulProblem;
        }
        return {};
    } catch (const json::exception& ex) {
        // ex.byte counts from 1 and points just past the offending character.
        const auto* parseError = dynamic_cast<const json::parse_error*>(&ex);
        if (nul < size && parseError != nullptr && parseError->byte >= nul + 1) return nulProblem;
        // Parse again, only to learn the path; the input is small enough
        // (capped) that this costs nothing worth saving.
        PathTracker tracker;
        json::sax_parse(text, text + size, &tracker);
        const std::string path = tracker.path();
        const std::string what = printable(withoutExceptionTag(tracker.message()), 160);
        return "JSON " + (path.empty() ? std::string("error: ") : "error at " + path + ": ") + what;
    }
}

std::string printable(const std::string& text, std::size_t maxChars) { return gimbal::printable(text, maxChars); }

std::string printableJson(const nlohmann::json& value) {
    return printable(value.dump(-1, ' ', false, json::error_handler_t::replace), 40);
}

}  // namespace detail
}  // namespace gimbal
