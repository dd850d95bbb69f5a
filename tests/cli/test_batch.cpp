// test_batch.cpp — the --batch line format (cli/batch.h): every malformed or
// misshapen line gives an error naming its field, good lines give every
// output key, and the line reader keeps order, numbering and its memory bound.
#include "cli/batch.h"

#include "cli/output.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <unistd.h>

namespace gimbal {
namespace {

using Json = nlohmann::json;

std::string errorOf(const std::string& line) {
    const auto result = parseBatchRequest(line);
    EXPECT_FALSE(result.ok()) << "expected an error for " << line;
    return result.ok() ? std::string() : result.error();
}

void expectError(const std::string& line, const std::string& part) {
    const std::string message = errorOf(line);
    EXPECT_NE(message.find(part), std::string::npos)
        << "for " << line << "\n  got \"" << message << "\"\n  expected it to contain \"" << part << "\"";
}

// The conversion of one line, parsed back; fails the test on an error line.
Json convertedLine(const std::string& line) {
    std::string out;
    EXPECT_TRUE(convertBatchLine(line, 1, out)) << out;
    EXPECT_EQ(out.back(), '\n');
    EXPECT_EQ(out.find('\n'), out.size() - 1);
    return Json::parse(out);
}

std::vector<std::string> splitLines(const std::string& text) {
    std::vector<std::string> lines;
    std::size_t start = 0;
    while (start < text.size()) {
        const std::size_t end = text.find('\n', start);
        EXPECT_NE(end, std::string::npos) << "output must end in a newline";
        if (end == std::string::npos) break;
        lines.push_back(text.substr(start, end - start));
        start = end + 1;
    }
    return lines;
}

struct BatchRun {
    BatchSummary summary;
    std::vector<std::string> lines;
};

BatchRun runOn(const std::string& input, BatchOptions options = {}) {
    std::FILE* in = std::tmpfile();
    std::FILE* out = std::tmpfile();
    EXPECT_TRUE(in && out);
    std::fwrite(input.data(), 1, input.size(), in);
    std::fflush(in);
    ::lseek(fileno(in), 0, SEEK_SET);
    BatchRun run;
    run.summary = runBatch(fileno(in), fileno(out), options);
    std::string text;
    ::lseek(fileno(out), 0, SEEK_SET);
    char buffer[65536];
    for (ssize_t got; (got = ::read(fileno(out), buffer, sizeof buffer)) > 0;)
        text.append(buffer, static_cast<std::size_t>(got));
    std::fclose(in);
    std::fclose(out);
    run.lines = splitLines(text);
    return run;
}

TEST(BatchParse, MalformedJson) {
    expectError("{\"quat\": [1, 0, 0", "malformed JSON at column");
    expectError("{quat: [1, 0, 0, 0]}", "malformed JSON");
    expectError("{\"quat\": [1, 0, 0, 0]} x", "malformed JSON");
    expectError("{\"quat\": [1, 0, 0, 0]}{}", "malformed JSON");
    expectError("{\"quat\": [nan, 0, 0, 0]}", "malformed JSON");
    expectError("{\"quat\": [1, 0, 0, 0],}", "malformed JSON");
}

TEST(BatchParse, MalformedJsonMessageStaysShort) {
    const std::string message = errorOf("{\"quat\": \"" + std::string(100000, 'a'));
    EXPECT_LT(message.size(), 300u);
}

TEST(BatchParse, EmptyAndNonObjectLines) {
    expectError("", "empty line");
    expectError("  \t ", "empty line");
    expectError("[1, 0, 0, 0]", "expected a JSON object");
    expectError("\"quat\"", "expected a JSON object");
    expectError("42", "expected a JSON object");
}

TEST(BatchParse, KeysAreStrict) {
    expectError("{}", "no rotation given");
    expectError("{\"to_seq\": \"XYZ\"}", "no rotation given");
    expectError("{\"quat\": [1, 0, 0, 0], \"colour\": 1}", "unknown key \"colour\"");
    expectError("{\"Quat\": [1, 0, 0, 0]}", "unknown key \"Quat\"");
    expectError("{\"quat\": [1, 0, 0, 0], \"matrix\": [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}",
                "more than one rotation given (matrix and quat)");
    expectError("{\"quat\": [1, 0, 0, 0], \"quat\": [1, 0, 0, 0]}", "duplicate key \"quat\"");
    expectError("{\"euler\": {\"seq\": \"XYZ\", \"deg\": [1, 2, 3], \"deg\": [1, 2, 3]}}",
                "euler: duplicate key \"deg\"");
    expectError("{\"euler\": {\"seq\": \"XYZ\", \"deg\": [1, 2, 3], \"unit\": \"deg\"}}",
                "euler: unknown key \"unit\"");
    expectError("{\"euler\": {\"seq\": \"XYZ\"}}", "euler: missing key \"deg\"");
    expectError("{\"axis_angle\": {\"axis\": [0, 0, 1]}}", "axis_angle: missing key \"deg\"");
    expectError("{\"axis_angle\": {\"axis\": [0, 0, 1], \"rad\": 1}}", "axis_angle: unknown key \"rad\"");
}

TEST(BatchParse, WrongShapesAndTypes) {
    expectError("{\"quat\": [1, 0, 0]}", "quat: expected an array of 4 numbers, got an array of 3");
    expectError("{\"quat\": [1, 0, 0, 0, 0]}", "quat: expected an array of 4 numbers, got an array of 5");
    expectError("{\"quat\": {\"w\": 1}}", "quat: expected an array of 4 numbers, got an object");
    expectError("{\"quat\": [1, \"0\", 0, 0]}", "quat[1]: expected a number, got the string \"0\"");
    expectError("{\"quat\": [1, 0, true, 0]}", "quat[2]: expected a number, got true");
    expectError("{\"quat\": [1, 0, 0, null]}", "quat[3]: expected a number, got null");
    expectError("{\"rotvec\": [1, \"nan\", 0]}", "rotvec[1]: expected a number, got the string \"nan\"");
    expectError("{\"rotvec\": [1, 2]}", "rotvec: expected an array of 3 numbers");
    expectError("{\"matrix\": [[1, 0, 0], [0, 1, 0]]}", "matrix: expected an array of 3 rows");
    expectError("{\"matrix\": [1, 0, 0, 0, 1, 0, 0, 0, 1]}", "matrix: expected an array of 3 rows");
    expectError("{\"matrix\": [[1, 0, 0], [0, 1], [0, 0, 1]]}", "matrix[1]: expected an array of 3 numbers");
    expectError("{\"matrix\": [[1, 0, 0], [0, 1, 0], [0, 0, \"1\"]]}", "matrix[2][2]: expected a number");
    expectError("{\"euler\": [1, 2, 3]}", "euler: expected an object with keys \"seq\" and \"deg\"");
    expectError("{\"euler\": {\"seq\": 123, \"deg\": [1, 2, 3]}}", "euler.seq: expected a string");
    expectError("{\"euler\": {\"seq\": \"XYZ\", \"deg\": [1, 2]}}", "euler.deg: expected an array of 3 numbers");
    expectError("{\"axis_angle\": {\"axis\": [0, 1], \"deg\": 5}}", "axis_angle.axis: expected an array of 3");
    expectError("{\"axis_angle\": {\"axis\": [0, 0, 1], \"deg\": [5]}}", "axis_angle.deg: expected a number");
    expectError("{\"quat\": [1, 0, 0, 0], \"to_seq\": 3}", "to_seq: expected a string");
}

TEST(BatchParse, OverflowingNumbersNameTheirField) {
    // nlohmann stops at 1e999 with a message that names no field.
    expectError("{\"quat\": [1, 0, 1e999, 0]}", "quat[2]: 1e999 overflows a double");
    expectError("{\"euler\": {\"seq\": \"XYZ\", \"deg\": [10, -1e999, 30]}}", "euler.deg[1]: -1e999 overflows");
    expectError("{\"matrix\": [[1, 0, 0], [0, 1, 1e400], [0, 0, 1]]}", "matrix[1][2]: 1e400 overflows");
    expectError("{\"axis_angle\": {\"axis\": [0, 0, 1], \"deg\": 1e999}}", "axis_angle.deg: 1e999 overflows");
    expectError("{\"rotvec\": [1e999, 0, 0]}", "rotvec[0]: 1e999 overflows");
}

TEST(BatchParse, UnderflowingNumbersAreZero) {
    const auto request = parseBatchRequest("{\"rotvec\": [1e-400, 0, 0]}");
    ASSERT_TRUE(request.ok()) << request.error();
    EXPECT_EQ(std::get<RotvecInput>(std::get<ConversionRequest>(request.value()).input).rad[0], 0.0);
}

TEST(BatchParse, NestingIsBounded) {
    expectError(std::string(100000, '[') + std::string(100000, ']'), "nesting deeper than 8 levels");
    expectError("{\"quat\": [[[[[[[[[[1]]]]]]]]]]}", "nesting deeper");
}

TEST(BatchParse, FieldPathsThroughNestedContainers) {
    // The index of an open row is that of the row, not the next one.
    expectError("{\"matrix\": [[1, 0, 0], [0, 1, 0], [0, 1e999, 1]]}", "matrix[2][1]: 1e999");
    expectError("{\"matrix\": [[1e999, 0, 0], [0, 1, 0], [0, 0, 1]]}", "matrix[0][0]: 1e999");
    expectError("{\"matrix\": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], \"x\": [{\"a\": 1, \"a\": 2}]}",
                "x[0]: duplicate key \"a\"");
    expectError("{\"quat\": [1, 0, 0, 0], \"x\": {\"y\": {\"z\": 1, \"z\": 1}}}", "x.y: duplicate key \"z\"");
    expectError("1e999", "value: 1e999 overflows");
}

TEST(BatchParse, SemanticErrorsComeFromConvert) {
    std::string out;
    EXPECT_FALSE(convertBatchLine("{\"quat\": [0, 0, 0, 0]}", 3, out));
    EXPECT_EQ(Json::parse(out)["error"], "line 3: quat: (0, 0, 0, 0) has norm 0 and is not a rotation");
    out.clear();
    EXPECT_FALSE(convertBatchLine("{\"euler\": {\"seq\": \"XYX\", \"deg\": [1e300, 0, 0]}}", 4, out));
    EXPECT_NE(out.find("line 4: euler.deg[0]: 1e+300° is beyond"), std::string::npos) << out;
    out.clear();
    EXPECT_FALSE(convertBatchLine("{\"matrix\": [[-1, 0, 0], [0, 1, 0], [0, 0, 1]]}", 5, out));
    EXPECT_NE(out.find("line 5: matrix is a reflection"), std::string::npos) << out;
}

TEST(BatchLine, GoodLineHasEveryOutputKey) {
    const Json answer = convertedLine("{\"euler\": {\"seq\": \"XYZ\", \"deg\": [10, 90, 30]}}");
    ASSERT_TRUE(answer.is_object());
    std::vector<std::string> keys;
    for (const auto& item : answer.items()) keys.push_back(item.key());
    EXPECT_EQ(keys, (std::vector<std::string>{"axis_angle", "euler", "matrix", "quat", "rotvec"}));
    EXPECT_EQ(answer["quat"].size(), 4u);
    EXPECT_EQ(answer["matrix"].size(), 3u);
    EXPECT_EQ(answer["matrix"][2].size(), 3u);
    EXPECT_EQ(answer["axis_angle"]["axis"].size(), 3u);
    EXPECT_TRUE(answer["axis_angle"]["deg"].is_number());
    EXPECT_EQ(answer["rotvec"].size(), 3u);
    EXPECT_EQ(answer["euler"]["seq"], "XYZ");
    EXPECT_NEAR(answer["euler"]["deg"][0].get<double>(), 40.0, 1e-9);
    EXPECT_NEAR(answer["euler"]["deg"][1].get<double>(), 90.0, 1e-9);
    EXPECT_EQ(answer["euler"]["deg"][2].get<double>(), 0.0);
    EXPECT_EQ(answer["euler"]["gimbal_lock"], true);
}

TEST(BatchLine, MatrixIsWrittenByRows) {
    // Rz(90°): row 0 is (0, −1, 0).
    const Json answer = convertedLine("{\"axis_angle\": {\"axis\": [0, 0, 1], \"deg\": 90}}");
    EXPECT_NEAR(answer["matrix"][0][1].get<double>(), -1.0, 1e-15);
    EXPECT_NEAR(answer["matrix"][1][0].get<double>(), 1.0, 1e-15);
}

TEST(BatchLine, NumbersRoundTripExactly) {
    // Full precision: the shortest text that reads back to the same double.
    Conversion conversion;
    conversion.quat = Quat(0.1, 0.2, 1.0 / 3.0, -2.0 / 3.0);
    conversion.rotationVectorRad = glm::dvec3(1e-300, -0.0, 123456789.123456789);
    std::string out;
    appendConversionJson(conversion, out);
    const Json written = Json::parse(out);
    EXPECT_EQ(written["quat"][0].get<double>(), 0.1);
    EXPECT_EQ(written["quat"][2].get<double>(), 1.0 / 3.0);
    EXPECT_EQ(written["quat"][3].get<double>(), -2.0 / 3.0);
    EXPECT_EQ(written["rotvec"][0].get<double>(), 1e-300);
    EXPECT_EQ(written["rotvec"][2].get<double>(), 123456789.123456789);
    // −0 is written as 0.
    EXPECT_NE(out.find("\"rotvec\":[1e-300,0,123456789.12345679]"), std::string::npos) << out;
}

TEST(BatchLine, ToSeqChangesTheEulerSequence) {
    const Json answer = convertedLine("{\"quat\": [0.943714, 0.127679, 0.144878, 0.268536], \"to_seq\": \"zyx\"}");
    EXPECT_EQ(answer["euler"]["seq"], "zyx");
    EXPECT_NEAR(answer["euler"]["deg"][0].get<double>(), 30.0, 1e-4);
    EXPECT_NEAR(answer["euler"]["deg"][2].get<double>(), 10.0, 1e-4);
}

TEST(BatchLine, ErrorLineIsValidJsonWhateverTheInput) {
    std::string out;
    EXPECT_FALSE(convertBatchLine("{\"\xff\xfe\": 1}", 9, out));
    const Json answer = Json::parse(out);  // throws if the line were not valid JSON
    EXPECT_EQ(answer["error"].get<std::string>().rfind("line 9: malformed JSON", 0), 0u) << out;
    out.clear();
    EXPECT_FALSE(
        convertBatchLine("{\"euler\": {\"seq\": \"\\u0000\\u00e9\\ud83d\\ude00\", \"deg\": [1, 2, 3]}}", 2, out));
    EXPECT_TRUE(Json::accept(out)) << out;
}

TEST(BatchRun, KeepsOrderAndNumbersErrorLines) {
    const std::string input =
        "{\"quat\": [1, 0, 0, 0]}\n"
        "not json\n"
        "{\"euler\": {\"seq\": \"ZXZ\", \"deg\": [10, 180, 30]}}\n"
        "\n"
        "{\"quat\": [2, 0, 0, 0]}\n"
        "{\"rotvec\": [0, 0, 1]}\n";
    const BatchRun run = runOn(input);
    EXPECT_EQ(run.summary.lines, 6u);
    EXPECT_EQ(run.summary.badLines, 3u);
    EXPECT_TRUE(run.summary.ioError.empty());
    ASSERT_EQ(run.lines.size(), 6u);
    const std::vector<bool> isError = {false, true, false, true, true, false};
    for (std::size_t n = 0; n < 6; ++n) {
        const Json answer = Json::parse(run.lines[n]);
        EXPECT_EQ(answer.contains("error"), isError[n]) << run.lines[n];
        if (isError[n]) {
            EXPECT_EQ(answer["error"].get<std::string>().rfind("line " + std::to_string(n + 1) + ": ", 0), 0u);
        }
    }
    EXPECT_EQ(Json::parse(run.lines[2])["euler"]["deg"][0].get<double>(), -20.0);
    EXPECT_NEAR(Json::parse(run.lines[5])["rotvec"][2].get<double>(), 1.0, 1e-15);
}

TEST(BatchRun, LastLineWithoutNewlineAndWindowsLineEnds) {
    const BatchRun run = runOn("{\"quat\": [1, 0, 0, 0]}\r\n{\"rotvec\": [0, 0, 1]}");
    EXPECT_EQ(run.summary.badLines, 0u);
    ASSERT_EQ(run.lines.size(), 2u);
    EXPECT_NEAR(Json::parse(run.lines[1])["rotvec"][2].get<double>(), 1.0, 1e-15);
}

TEST(BatchRun, EmptyInputGivesNoOutput) {
    const BatchRun run = runOn("");
    EXPECT_EQ(run.summary.lines, 0u);
    EXPECT_TRUE(run.lines.empty());
}

TEST(BatchRun, OverlongLineIsSkippedAndTheNextOneConverts) {
    BatchOptions options;
    options.maxLineBytes = 100;
    const std::string fits = "{\"quat\": [1, 0, 0, 0]" + std::string(100 - 22, ' ') + "}";
    ASSERT_EQ(fits.size(), 100u);
    const std::string tooLong = "{\"quat\": [1, 0, 0, 0]" + std::string(101 - 22, ' ') + "}";
    const BatchRun run = runOn(fits + "\n" + tooLong + "\n" + fits + "\n" + tooLong, options);
    ASSERT_EQ(run.lines.size(), 4u);
    EXPECT_FALSE(Json::parse(run.lines[0]).contains("error"));
    EXPECT_EQ(Json::parse(run.lines[1])["error"], "line 2: longer than 100 bytes, the limit for one line; skipped");
    EXPECT_FALSE(Json::parse(run.lines[2]).contains("error"));
    EXPECT_EQ(Json::parse(run.lines[3])["error"], "line 4: longer than 100 bytes, the limit for one line; skipped");
    EXPECT_EQ(run.summary.badLines, 2u);
}

TEST(BatchRun, LinesLongerThanOneReadAreJoined) {
    // 200 kB of JSON whitespace: the line spans several 64 kB reads, and is
    // still under the 1 MiB limit.
    const std::string wide = "{\"quat\": [1, 0," + std::string(200000, ' ') + "0, 0]}";
    const std::string huge = "{\"quat\": [1, 0, 0, 0]}" + std::string(3 * kMaxBatchLineBytes, ' ');
    const BatchRun run = runOn(wide + "\n" + huge + "\n" + wide + "\n");
    ASSERT_EQ(run.lines.size(), 3u);
    EXPECT_FALSE(Json::parse(run.lines[0]).contains("error")) << run.lines[0];
    EXPECT_NE(run.lines[1].find("line 2: longer than 1048576 bytes"), std::string::npos);
    EXPECT_FALSE(Json::parse(run.lines[2]).contains("error")) << run.lines[2];
}

TEST(BatchRun, ReportsAnOutputThatCannotBeWritten) {
    std::FILE* in = std::tmpfile();
    const std::string line = "{\"quat\": [1, 0, 0, 0]}\n";
    std::fwrite(line.data(), 1, line.size(), in);
    std::fflush(in);
    ::lseek(fileno(in), 0, SEEK_SET);
    std::FILE* readOnly = std::fopen("/dev/null", "r");
    const BatchSummary summary = runBatch(fileno(in), fileno(readOnly));
    EXPECT_NE(summary.ioError.find("cannot write the output"), std::string::npos);
    std::fclose(in);
    std::fclose(readOnly);
}

}  // namespace
}  // namespace gimbal
