// batch_scan.cpp — the fast path of the --batch line parser (see batch_scan.h).
#include "cli/batch_scan.h"

#include <charconv>
#include <cstring>

namespace gimbal {

namespace {

bool isDigit(char letter) { return letter >= '0' && letter <= '9'; }

// Every method returns false as soon as the text leaves the plain form.
class Scanner {
public:
    explicit Scanner(std::string_view text) : p_(text.data()), end_(text.data() + text.size()) {}

    bool consume(char expected) {
        skipSpace();
        if (p_ == end_ || *p_ != expected) return false;
        ++p_;
        return true;
    }

    bool atEnd() {
        skipSpace();
        return p_ == end_;
    }

    // A string of printable ASCII without escapes.
    bool string(std::string_view& out) {
        if (!consume('"')) return false;
        const char* const start = p_;
        for (; p_ != end_; ++p_) {
            const auto letter = static_cast<unsigned char>(*p_);
            if (letter == '"') {
                out = std::string_view(start, static_cast<std::size_t>(p_ - start));
                ++p_;
                return true;
            }
            if (letter < 0x20 || letter >= 0x7F || letter == '\\') return false;
        }
        return false;
    }

    // A number in exactly the JSON grammar, read as nlohmann reads it.
    bool number(double& out) {
        skipSpace();
        const char* const start = p_;
        bool integral = true;
        if (p_ != end_ && *p_ == '-') ++p_;
        if (p_ == end_) return false;
        if (*p_ == '0') {
            ++p_;  // JSON allows no leading zeros: "01" fails at the next delimiter
        } else if (!digits()) {
            return false;
        }
        if (p_ != end_ && *p_ == '.') {
            integral = false;
            ++p_;
            if (!digits()) return false;
        }
        if (p_ != end_ && (*p_ == 'e' || *p_ == 'E')) {
            integral = false;
            ++p_;
            if (p_ != end_ && (*p_ == '+' || *p_ == '-')) ++p_;
            if (!digits()) return false;
        }
        // Correctly rounded, like the strtod behind nlohmann; overflow and
        // underflow are left to the full parser and its messages.
        const auto [end, error] = std::from_chars(start, p_, out);
        if (error != std::errc() || end != p_) return false;
        // nlohmann reads "-0" as the integer 0, so +0.0: the sign of a zero
        // can decide between −180° and 180° in an atan2.
        if (integral && out == 0.0) out = 0.0;
        return true;
    }

    template <std::size_t N>
    bool numbers(std::array<double, N>& out) {
        if (!consume('[')) return false;
        for (std::size_t n = 0; n < N; ++n) {
            if (n > 0 && !consume(',')) return false;
            if (!number(out[n])) return false;
        }
        return consume(']');
    }

    bool key(std::string_view& out) { return string(out) && consume(':'); }

private:
    void skipSpace() {
        while (p_ != end_ && (*p_ == ' ' || *p_ == '\t' || *p_ == '\r' || *p_ == '\n')) ++p_;
    }

    bool digits() {
        const char* const start = p_;
        while (p_ != end_ && isDigit(*p_)) ++p_;
        return p_ != start;
    }

    const char* p_;
    const char* end_;
};

// {"seq": "...", "deg": [3]} or {"axis": [3], "deg": d}: two keys, each once,
// in any order.
bool scanEuler(Scanner& s, EulerInput& euler) {
    if (!s.consume('{')) return false;
    bool haveSeq = false;
    bool haveDeg = false;
    do {
        std::string_view key;
        if (!s.key(key)) return false;
        std::string_view seq;
        if (key == "seq" && !haveSeq && s.string(seq)) {
            euler.seq = std::string(seq);
            haveSeq = true;
        } else if (key == "deg" && !haveDeg && s.numbers(euler.deg)) {
            haveDeg = true;
        } else {
            return false;
        }
    } while (s.consume(','));
    return s.consume('}') && haveSeq && haveDeg;
}

bool scanAxisAngle(Scanner& s, AxisAngleInput& axisAngle) {
    if (!s.consume('{')) return false;
    bool haveAxis = false;
    bool haveDeg = false;
    do {
        std::string_view key;
        if (!s.key(key)) return false;
        if (key == "axis" && !haveAxis && s.numbers(axisAngle.axis)) {
            haveAxis = true;
        } else if (key == "deg" && !haveDeg && s.number(axisAngle.deg)) {
            haveDeg = true;
        } else {
            return false;
        }
    } while (s.consume(','));
    return s.consume('}') && haveAxis && haveDeg;
}

bool scanInput(Scanner& s, std::string_view kind, RotationInput& out) {
    if (kind == "euler") {
        EulerInput euler;
        if (!scanEuler(s, euler)) return false;
        out = std::move(euler);
    } else if (kind == "quat") {
        QuatInput quat;
        if (!s.numbers(quat.wxyz)) return false;
        out = quat;
    } else if (kind == "matrix") {
        MatrixInput matrix;
        if (!s.consume('[')) return false;
        for (std::size_t r = 0; r < 3; ++r) {
            if (r > 0 && !s.consume(',')) return false;
            if (!s.numbers(matrix.rows[r])) return false;
        }
        if (!s.consume(']')) return false;
        out = matrix;
    } else if (kind == "axis_angle") {
        AxisAngleInput axisAngle;
        if (!scanAxisAngle(s, axisAngle)) return false;
        out = axisAngle;
    } else if (kind == "rotvec") {
        RotvecInput rotvec;
        if (!s.numbers(rotvec.rad)) return false;
        out = rotvec;
    } else {
        return false;
    }
    return true;
}

}  // namespace

bool scanBatchRequest(std::string_view line, ConversionRequest& request) {
    request = ConversionRequest{};
    Scanner s(line);
    if (!s.consume('{')) return false;
    bool haveInput = false;
    bool haveToSeq = false;
    do {
        std::string_view key;
        if (!s.key(key)) return false;
        if (key == "to_seq") {
            std::string_view seq;
            if (haveToSeq || !s.string(seq)) return false;
            request.toSeq = std::string(seq);
            haveToSeq = true;
        } else {
            if (haveInput || !scanInput(s, key, request.input)) return false;
            haveInput = true;
        }
    } while (s.consume(','));
    return s.consume('}') && s.atEnd() && haveInput;
}

namespace {

template <std::size_t N>
bool sameBits(const std::array<double, N>& a, const std::array<double, N>& b) {
    return std::memcmp(a.data(), b.data(), sizeof(double) * N) == 0;
}

}  // namespace

bool sameRequestBits(const ConversionRequest& a, const ConversionRequest& b) {
    if (a.toSeq != b.toSeq || a.tools != b.tools || a.input.index() != b.input.index()) return false;
    if (const auto* e = std::get_if<EulerInput>(&a.input)) {
        const auto& f = std::get<EulerInput>(b.input);
        return e->seq == f.seq && sameBits(e->deg, f.deg);
    }
    if (const auto* q = std::get_if<QuatInput>(&a.input)) return sameBits(q->wxyz, std::get<QuatInput>(b.input).wxyz);
    if (const auto* m = std::get_if<MatrixInput>(&a.input)) {
        const auto& n = std::get<MatrixInput>(b.input);
        return sameBits(m->rows[0], n.rows[0]) && sameBits(m->rows[1], n.rows[1]) && sameBits(m->rows[2], n.rows[2]);
    }
    if (const auto* x = std::get_if<AxisAngleInput>(&a.input)) {
        const auto& y = std::get<AxisAngleInput>(b.input);
        return sameBits(x->axis, y.axis) && std::memcmp(&x->deg, &y.deg, sizeof(double)) == 0;
    }
    if (const auto* t = std::get_if<ToolInput>(&a.input)) {
        const auto& u = std::get<ToolInput>(b.input);
        return t->tool == u.tool && t->order == u.order && t->values.size() == u.values.size() &&
               std::memcmp(t->values.data(), u.values.data(), sizeof(double) * t->values.size()) == 0;
    }
    return sameBits(std::get<RotvecInput>(a.input).rad, std::get<RotvecInput>(b.input).rad);
}

}  // namespace gimbal
