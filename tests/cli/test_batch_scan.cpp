// test_batch_scan.cpp — the fast batch scanner (cli/batch_scan.h) against the
// full nlohmann parser: whatever the scanner accepts, the full parser must
// accept with the very same request (numbers bit for bit), on valid lines in
// many spellings and on thousands of mutations of them. And the scanner must
// actually take the plain lines, or the speed requirement silently fails.
#include "cli/batch_scan.h"

#include "cli/batch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

namespace gimbal {
namespace {

template <std::size_t N>
bool sameBits(const std::array<double, N>& a, const std::array<double, N>& b) {
    return std::memcmp(a.data(), b.data(), sizeof(double) * N) == 0;
}

bool sameInput(const RotationInput& a, const RotationInput& b) {
    if (a.index() != b.index()) return false;
    if (const auto* e = std::get_if<EulerInput>(&a)) {
        const auto& f = std::get<EulerInput>(b);
        return e->seq == f.seq && sameBits(e->deg, f.deg);
    }
    if (const auto* q = std::get_if<QuatInput>(&a)) return sameBits(q->wxyz, std::get<QuatInput>(b).wxyz);
    if (const auto* m = std::get_if<MatrixInput>(&a)) {
        const auto& n = std::get<MatrixInput>(b);
        return sameBits(m->rows[0], n.rows[0]) && sameBits(m->rows[1], n.rows[1]) && sameBits(m->rows[2], n.rows[2]);
    }
    if (const auto* x = std::get_if<AxisAngleInput>(&a)) {
        const auto& y = std::get<AxisAngleInput>(b);
        return sameBits(x->axis, y.axis) && std::memcmp(&x->deg, &y.deg, sizeof(double)) == 0;
    }
    return sameBits(std::get<RotvecInput>(a).rad, std::get<RotvecInput>(b).rad);
}

// Checks the one rule; returns whether the scanner took the line.
bool checkAgainstFullParser(const std::string& line) {
    ConversionRequest scanned;
    const bool taken = scanBatchRequest(line, scanned);
    if (!taken) return false;
    const auto full = parseBatchRequestJson(line);
    EXPECT_TRUE(full.ok()) << "the scanner accepted a line the full parser refuses: " << line << "\n  " << full.error();
    if (!full.ok()) return true;
    const auto* conversion = std::get_if<ConversionRequest>(&full.value());
    EXPECT_TRUE(conversion) << "the full parser read an operation: " << line;
    if (!conversion) return true;
    EXPECT_TRUE(sameInput(scanned.input, conversion->input)) << "different input for " << line;
    EXPECT_EQ(scanned.toSeq, conversion->toSeq) << line;
    return true;
}

// Numbers in the spellings JSON allows.
std::string numberText(std::mt19937_64& random) {
    std::uniform_int_distribution<int> pick(0, 9);
    std::uniform_real_distribution<double> value(-2.0, 2.0);
    char buffer[64];
    switch (pick(random)) {
        case 0: return "0";
        case 1: return "-0";
        case 2: return std::to_string(static_cast<int>(value(random) * 100));
        case 3: std::snprintf(buffer, sizeof buffer, "%.17g", value(random)); return buffer;
        case 4: std::snprintf(buffer, sizeof buffer, "%.3e", value(random)); return buffer;
        case 5: std::snprintf(buffer, sizeof buffer, "%.6E", value(random)); return buffer;
        case 6: return "12345678901234567890123";  // beyond 64-bit integers
        case 7: return "-0.0";
        case 8: return "1e-310";  // subnormal
        default: std::snprintf(buffer, sizeof buffer, "%.4f", value(random)); return buffer;
    }
}

std::string numbers(std::mt19937_64& random, int count, const std::string& space) {
    std::string text = "[" + space;
    for (int n = 0; n < count; ++n) text += (n ? "," + space : "") + numberText(random) + space;
    return text + "]";
}

std::string validLine(std::mt19937_64& random) {
    static const char* kSpaces[] = {"", " ", "  ", "\t", " \r "};
    const std::string sp = kSpaces[random() % 5];
    static const char* kSeqs[] = {"XYZ", "zxz", "ZYX", "yxz", "XYW", ""};
    const std::string seq = std::string("\"") + kSeqs[random() % 6] + "\"";
    std::string value;
    std::string key;
    switch (random() % 5) {
        case 0:
            key = "euler";
            value = random() % 2 ? "{" + sp + "\"seq\"" + sp + ":" + sp + seq + "," + sp +
                                       "\"deg\":" + numbers(random, 3, sp) + "}"
                                 : "{\"deg\":" + sp + numbers(random, 3, sp) + sp + ",\"seq\":" + seq + sp + "}";
            break;
        case 1:
            key = "quat";
            value = numbers(random, 4, sp);
            break;
        case 2:
            key = "matrix";
            value =
                "[" + numbers(random, 3, sp) + "," + sp + numbers(random, 3, sp) + "," + numbers(random, 3, "") + "]";
            break;
        case 3:
            key = "axis_angle";
            value = random() % 2
                        ? "{\"axis\":" + numbers(random, 3, sp) + ",\"deg\":" + sp + numberText(random) + "}"
                        : "{\"deg\":" + numberText(random) + "," + sp + "\"axis\":" + numbers(random, 3, sp) + "}";
            break;
        default:
            key = "rotvec";
            value = numbers(random, 3, sp);
            break;
    }
    std::string line = sp + "{" + sp + "\"" + key + "\"" + sp + ":" + sp + value;
    const auto toSeqChoice = random() % 3;
    if (toSeqChoice == 1) line += "," + sp + "\"to_seq\":" + sp + seq;
    line += sp + "}" + sp;
    if (toSeqChoice == 2) line = sp + "{\"to_seq\":" + seq + ",\"" + key + "\":" + value + "}";
    return line;
}

std::string mutated(std::string line, std::mt19937_64& random) {
    static const char kAlphabet[] = "{}[]\",:0123456789.eE+- \tnulltrfa\\xXYZ\x01\x7f\xc3\xa9";
    const std::size_t at = line.empty() ? 0 : random() % line.size();
    const char letter = kAlphabet[random() % (sizeof kAlphabet - 1)];
    switch (random() % 4) {
        case 0:
            if (!line.empty()) line.erase(at, 1);
            break;
        case 1: line.insert(at, 1, letter); break;
        case 2:
            if (!line.empty()) line[at] = letter;
            break;
        default: line = line.substr(0, at) + line.substr(at) + line.substr(0, at); break;
    }
    return line;
}

TEST(BatchScan, TakesEveryPlainValidLine) {
    std::mt19937_64 random(11);
    for (int n = 0; n < 5000; ++n) {
        const std::string line = validLine(random);
        const bool taken = checkAgainstFullParser(line);
        // Only an out-of-range number (here the subnormal) may send a valid
        // line to the full parser.
        if (line.find("1e-310") == std::string::npos) {
            EXPECT_TRUE(taken) << line;
        }
    }
}

TEST(BatchScan, AgreesWithTheFullParserOnMutations) {
    std::mt19937_64 random(12);
    int taken = 0;
    for (int n = 0; n < 40000; ++n) {
        std::string line = validLine(random);
        for (int k = static_cast<int>(random() % 3); k >= 0; --k) line = mutated(line, random);
        taken += checkAgainstFullParser(line) ? 1 : 0;
    }
    // Some mutations stay valid (a digit for a digit, a space): the rule was
    // exercised on accepted lines, not only on refusals.
    EXPECT_GT(taken, 1000);
}

TEST(BatchScan, LeavesUnusualLinesToTheFullParser) {
    for (const char* line : {
             "{\"qu\\u0061t\": [1, 0, 0, 0]}",  // an escape: valid, for the full parser
             "{\"euler\": {\"seq\": \"XY\\u005a\", \"deg\": [1, 2, 3]}}",
             "{\"quat\": [1, 0, 0, 0], \"to_seq\": \"\xc3\xa9\"}",  // non-ASCII
             "{\"quat\": [1, 0, 0, 1e999]}",  // overflow
             "{\"quat\": [1, 0, 0, 01]}",  // leading zero
             "{\"quat\": [1, 0, 0, .5]}",
             "{\"quat\": [1, 0, 0, 1.]}",
             "{\"quat\": [1, 0, 0, +1]}",
             "{\"quat\": [1, 0, 0, 1e]}",
             "{\"quat\": [1, 0, 0, NaN]}",
             "{\"quat\": [1, 0, 0, 0]} x",
             "{\"quat\": [1, 0, 0, 0], \"quat\": [1, 0, 0, 0]}",
             "{\"quat\": [1, 0, 0, 0], \"rotvec\": [0, 0, 0]}",
             "{\"quat\": [1, 0, 0, 0], \"to_seq\": \"XYZ\", \"to_seq\": \"XYZ\"}",
             "{\"euler\": {\"seq\": \"XYZ\", \"seq\": \"XYZ\", \"deg\": [1, 2, 3]}}",
             "{\"to_seq\": \"XYZ\"}",
             "{}",
             "",
             "{\"quat\": [1, 0, 0, 0]\f}",  // form feed is not JSON whitespace
         }) {
        ConversionRequest request;
        EXPECT_FALSE(scanBatchRequest(line, request)) << line;
    }
    // The escaped lines are still good lines, read by the full parser.
    EXPECT_TRUE(parseBatchRequest("{\"qu\\u0061t\": [1, 0, 0, 0]}").ok());
}

TEST(BatchScan, MinusZeroIntegerIsPlusZeroAsInNlohmann) {
    ConversionRequest request;
    ASSERT_TRUE(scanBatchRequest("{\"rotvec\": [-0, -0.0, 0]}", request));
    const auto& rad = std::get<RotvecInput>(request.input).rad;
    EXPECT_FALSE(std::signbit(rad[0]));  // the integer −0 is 0
    EXPECT_TRUE(std::signbit(rad[1]));  // the float −0.0 keeps its sign
    EXPECT_TRUE(checkAgainstFullParser("{\"rotvec\": [-0, -0.0, 0]}"));
}

}  // namespace
}  // namespace gimbal
