// test_gimbal_convert_binary.cpp — the built gimbal-convert, end to end: exit
// statuses, stdout and stderr in both modes and for the operations (compose,
// apply, interp), the 1 MiB line limit on a 5 MB line, and answers arriving
// while the input is still open.
// The binary's path comes from the build (GIMBAL_CONVERT_PATH), never from the
// working directory.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

namespace gimbal {
namespace {

using Json = nlohmann::json;

struct ToolRun {
    int exitStatus = -1;
    std::string out;
    std::string err;
};

std::string readAll(int fd) {
    std::string text;
    char buffer[65536];
    for (ssize_t got; (got = ::read(fd, buffer, sizeof buffer)) != 0;) {
        if (got < 0) {
            if (errno == EINTR) continue;
            break;
        }
        text.append(buffer, static_cast<std::size_t>(got));
    }
    return text;
}

// A temporary file holding text, open for reading at its start.
int fileWith(const std::string& text) {
    std::FILE* file = std::tmpfile();
    std::fwrite(text.data(), 1, text.size(), file);
    std::fflush(file);
    const int fd = ::dup(fileno(file));
    std::fclose(file);
    ::lseek(fd, 0, SEEK_SET);
    return fd;
}

[[noreturn]] void execTool(const std::vector<std::string>& args) {
    std::vector<char*> argv;
    std::string path = GIMBAL_CONVERT_PATH;
    argv.push_back(path.data());
    std::vector<std::string> copies = args;
    for (std::string& arg : copies) argv.push_back(arg.data());
    argv.push_back(nullptr);
    ::execv(path.c_str(), argv.data());
    std::_Exit(127);
}

// Runs the tool with stdin from a file, stdout and stderr into files (no pipe
// can fill up and stall either side).
ToolRun runTool(const std::vector<std::string>& args, const std::string& input = "") {
    const int in = fileWith(input);
    const int out = fileWith("");
    const int err = fileWith("");
    const pid_t child = ::fork();
    if (child == 0) {
        ::dup2(in, 0);
        ::dup2(out, 1);
        ::dup2(err, 2);
        execTool(args);
    }
    ToolRun run;
    int status = 0;
    ::waitpid(child, &status, 0);
    run.exitStatus = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    ::lseek(out, 0, SEEK_SET);
    ::lseek(err, 0, SEEK_SET);
    run.out = readAll(out);
    run.err = readAll(err);
    ::close(in);
    ::close(out);
    ::close(err);
    return run;
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> result;
    std::size_t start = 0;
    for (std::size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1)
        result.push_back(text.substr(start, end - start));
    EXPECT_EQ(start, text.size()) << "output must end in a newline";
    return result;
}

// --batch on the lines, each given its newline.
ToolRun runBatch(const std::vector<std::string>& input) {
    std::string text;
    for (const std::string& line : input) text += line + "\n";
    return runTool({"--batch"}, text);
}

void expectOneErrorLine(const ToolRun& run, const std::string& part) {
    EXPECT_TRUE(run.out.empty()) << run.out;
    ASSERT_EQ(lines(run.err).size(), 1u) << run.err;
    EXPECT_NE(run.err.find(part), std::string::npos) << run.err;
    EXPECT_EQ(run.err.rfind("gimbal-convert: ", 0), 0u) << run.err;
}

TEST(GimbalConvertBinary, HelpExitsZeroWithExamples) {
    const ToolRun run = runTool({"--help"});
    EXPECT_EQ(run.exitStatus, 0);
    EXPECT_TRUE(run.err.empty());
    for (const char* part : {"--batch", "gimbal-convert --euler XYZ 10 90 30", "gimbal-convert --axis-angle 0 1 0 90",
                             "gimbal-convert --quat 0.683013 -0.183013 0.683013 -0.183013", "\"axis_angle\""})
        EXPECT_NE(run.out.find(part), std::string::npos) << part;
}

TEST(GimbalConvertBinary, TextModePrintsTheLock) {
    const ToolRun run = runTool({"--euler", "XYZ", "10", "90", "30"});
    EXPECT_EQ(run.exitStatus, 0) << run.err;
    EXPECT_NE(run.out.find("(40°, 90°, 0°)"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("gimbal lock              yes: a2 = 90° puts the axes of a1 and a3 in line"),
              std::string::npos)
        << run.out;
}

TEST(GimbalConvertBinary, JsonFlagPrintsOneObject) {
    const ToolRun run = runTool({"--quat", "0.7071", "0", "0.7071", "0", "--to-seq", "ZYX", "--json"});
    EXPECT_EQ(run.exitStatus, 0) << run.err;
    ASSERT_EQ(lines(run.out).size(), 1u);
    const Json answer = Json::parse(run.out);
    EXPECT_EQ(answer["euler"]["seq"], "ZYX");
    EXPECT_EQ(answer["euler"]["gimbal_lock"], true);
    EXPECT_NEAR(answer["quat"][2].get<double>(), std::sqrt(0.5), 1e-12);
}

TEST(GimbalConvertBinary, FromToolWithToolsAsTextAndJson) {
    const ToolRun help = runTool({"--help"});
    for (const char* part : {"--from-tool TOOL[:ORDER] N1 N2 N3 [N4]", "--tools", "FRotator(Pitch, Yaw, Roll)",
                             "gimbal-convert --from-tool unity 0 90 0 --tools", "\"from_tool\""})
        EXPECT_NE(help.out.find(part), std::string::npos) << part;
    const ToolRun text = runTool({"--from-tool", "unity", "0", "90", "0", "--tools"});
    EXPECT_EQ(text.exitStatus, 0) << text.err;
    EXPECT_NE(text.out.find("Unreal Engine            (Pitch, Yaw, Roll) = (0°, 90°, 0°)"), std::string::npos)
        << text.out;
    const ToolRun json = runTool({"--from-tool", "unity", "0", "90", "0", "--tools", "--json"});
    EXPECT_EQ(json.exitStatus, 0) << json.err;
    ASSERT_EQ(lines(json.out).size(), 1u);
    const Json answer = Json::parse(json.out);
    EXPECT_EQ(answer["tools"].size(), 12u);
    EXPECT_EQ(answer["tools"][5]["tool"], "aerospace");
    EXPECT_NEAR(answer["tools"][5]["values"][0].get<double>(), 90.0, 1e-12);  // heading 90°: east
    ToolRun run = runTool({"--from-tool", "unity", "0", "90"});
    EXPECT_EQ(run.exitStatus, 2);
    expectOneErrorLine(run, "--from-tool: expected 4 or 5 values");
    run = runTool({"--from-tool", "maya", "0", "90", "0"});
    EXPECT_EQ(run.exitStatus, 1);
    expectOneErrorLine(run, "from_tool.tool: unknown tool \"maya\"");
}

TEST(GimbalConvertBinary, UsageErrorsExitTwo) {
    ToolRun run = runTool({"--frobnicate"});
    EXPECT_EQ(run.exitStatus, 2);
    expectOneErrorLine(run, "unknown flag \"--frobnicate\"");
    run = runTool({"--quat", "1", "0"});
    EXPECT_EQ(run.exitStatus, 2);
    expectOneErrorLine(run, "--quat: expected 4 values");
    run = runTool({"--euler", "XYZ", "nan", "0", "0"});
    EXPECT_EQ(run.exitStatus, 2);
    expectOneErrorLine(run, "euler.deg[0]: \"nan\" is not a decimal number");
    run = runTool({});
    EXPECT_EQ(run.exitStatus, 2);
    expectOneErrorLine(run, "no rotation given");
}

TEST(GimbalConvertBinary, BadRotationsExitOne) {
    ToolRun run = runTool({"--quat", "2", "0", "0", "0"});
    EXPECT_EQ(run.exitStatus, 1);
    expectOneErrorLine(run, "quat: norm 2 is not within 0.001 of 1");
    run = runTool({"--euler", "XYW", "0", "0", "0"});
    EXPECT_EQ(run.exitStatus, 1);
    expectOneErrorLine(run, "euler.seq: unknown Euler sequence \"XYW\"");
    run = runTool({"--matrix", "1", "0", "0", "0", "1", "0", "0", "0", "-1"});
    EXPECT_EQ(run.exitStatus, 1);
    expectOneErrorLine(run, "matrix is a reflection");
}

TEST(GimbalConvertBinary, BatchInterleavesAnswersAndErrorsInOrder) {
    const std::vector<std::string> input = {
        R"({"euler": {"seq": "XYZ", "deg": [10, 90, 30]}})",
        R"({"quat": [1, 0, 0]})",
        R"({"quat": [0.7071, 0, 0.7071, 0], "to_seq": "ZYX"})",
        R"({"matrix": [[1, 0, 0], [0, 1, 0], [0, 0, -1]]})",
        "",
        R"({"axis_angle": {"axis": [0, 2, 0], "deg": 90}})",
        R"({"rotvec": [0, 0, 1e999]})",
        R"({"rotvec": [0, 0, 1]})",
    };
    const ToolRun run = runBatch(input);
    EXPECT_EQ(run.exitStatus, 1);
    EXPECT_TRUE(run.err.empty()) << run.err;
    const auto output = lines(run.out);
    ASSERT_EQ(output.size(), input.size());
    const std::vector<std::string> errorStarts = {
        "", "line 2: quat: expected an array of 4 numbers", "", "line 4: matrix is a reflection", "line 5: empty line",
        "", "line 7: rotvec[2]: 1e999 overflows",           ""};
    for (std::size_t n = 0; n < output.size(); ++n) {
        const Json answer = Json::parse(output[n]);
        if (errorStarts[n].empty()) {
            EXPECT_TRUE(answer.contains("quat")) << output[n];
        } else {
            ASSERT_TRUE(answer.contains("error")) << output[n];
            EXPECT_EQ(answer["error"].get<std::string>().rfind(errorStarts[n], 0), 0u) << output[n];
        }
    }
    EXPECT_EQ(Json::parse(output[0])["euler"]["deg"][0].get<double>(), 40.0);
    EXPECT_NEAR(Json::parse(output[5])["quat"][2].get<double>(), std::sqrt(0.5), 1e-15);
}

TEST(GimbalConvertBinary, BatchOfGoodLinesExitsZero) {
    const ToolRun run = runTool({"--batch"}, "{\"quat\": [1, 0, 0, 0]}\n{\"rotvec\": [0, 1, 0]}\n");
    EXPECT_EQ(run.exitStatus, 0);
    EXPECT_EQ(lines(run.out).size(), 2u);
}

TEST(GimbalConvertBinary, ComposeTheLecturesSwordAsTextAndJson) {
    const std::vector<std::string> args = {"compose", "--axis-angle", "0", "1", "0", "90",
                                           "then",    "--axis-angle", "1", "0", "0", "-30"};
    ToolRun run = runTool(args);
    EXPECT_EQ(run.exitStatus, 0) << run.err;
    EXPECT_TRUE(run.err.empty());
    EXPECT_NE(run.out.find("A then B = qB·qA\nquaternion (w, x, y, z)  (0.683013, -0.183013, 0.683013, -0.183013)"),
              std::string::npos)
        << run.out;
    EXPECT_NE(run.out.find("42.1812° apart: the order matters"), std::string::npos) << run.out;
    std::vector<std::string> json = args;
    json.push_back("--json");
    run = runTool(json);
    EXPECT_EQ(run.exitStatus, 0) << run.err;
    ASSERT_EQ(lines(run.out).size(), 1u);
    const Json answer = Json::parse(run.out);
    EXPECT_NEAR(answer["a_then_b"]["quat"][3].get<double>(), -0.183013, 1e-6);
    EXPECT_NEAR(answer["b_then_a"]["quat"][3].get<double>(), 0.183013, 1e-6);
}

TEST(GimbalConvertBinary, ApplyAndInterpPrintWhatTheyCompute) {
    ToolRun run = runTool({"apply", "--axis-angle", "0", "1", "0", "90", "--vector", "1", "0", "0"});
    EXPECT_EQ(run.exitStatus, 0) << run.err;
    EXPECT_NE(run.out.find("R·v                      (0, 0, -1)\n"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("q·(0, v)·q⁻¹             (0, 0, 0, -1)"), std::string::npos) << run.out;
    const std::vector<std::string> keyframes = {
        "interp", "--axis-angle", "0", "0", "1", "170", "to", "--axis-angle", "0", "0", "1", "-169", "--t", "0.5"};
    run = runTool(keyframes);
    EXPECT_EQ(run.exitStatus, 0) << run.err;
    EXPECT_NE(run.out.find("qB is negated to take the shorter arc"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("this path turns 21°"), std::string::npos) << run.out;
    std::vector<std::string> longWay = keyframes;
    longWay.push_back("--no-shortest");
    run = runTool(longWay);
    EXPECT_EQ(run.exitStatus, 0) << run.err;
    EXPECT_NE(run.out.find("this path turns 339°"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("turned 169.5° of 339°"), std::string::npos) << run.out;
}

TEST(GimbalConvertBinary, OperationErrorsAreOneLineAndExitOneOrTwo) {
    ToolRun run = runTool({"compose", "--quat", "1", "0", "0", "0"});
    EXPECT_EQ(run.exitStatus, 2);
    expectOneErrorLine(run, "compose: expected then and a second rotation");
    run = runTool({"apply", "--quat", "1", "0", "0", "0", "--vector", "1", "nan", "0"});
    EXPECT_EQ(run.exitStatus, 2);
    expectOneErrorLine(run, "apply.vector[1]: \"nan\" is not a decimal number");
    run = runTool({"compose", "--quat", "1", "0", "0", "0", "then", "--quat", "0", "0", "0", "3"});
    EXPECT_EQ(run.exitStatus, 1);
    expectOneErrorLine(run, "compose.b.quat: norm 3 is not within 0.001 of 1");
    run = runTool({"interp", "--quat", "1", "0", "0", "0", "to", "--quat", "1", "0", "0", "0", "--t", "2"});
    EXPECT_EQ(run.exitStatus, 1);
    expectOneErrorLine(run, "interp.t: 2 is outside [0, 1]");
    run = runTool(
        {"interp", "--quat", "1", "0", "0", "0", "to", "--quat", "-1", "0", "0", "0", "--t", "0.5", "--no-shortest"});
    EXPECT_EQ(run.exitStatus, 1);
    expectOneErrorLine(run, "interp.b: −qA");
}

TEST(GimbalConvertBinary, BatchAnswersOperationsLineByLine) {
    const std::vector<std::string> input = {
        R"({"compose": {"a": {"quat": [1, 0, 0, 0]}, "b": {"rotvec": [0, 0, 1]}}, "to_seq": "ZXZ"})",
        R"({"apply": {"rotation": {"euler": {"seq": "XYZ", "deg": [0, 90, 0]}}, "vector": [1, 0, 0]}})",
        R"({"interp": {"a": {"quat": [1, 0, 0, 0]}, "b": {"quat": [0, 0, 0, 1]}, "t": 0.5}})",
        R"({"compose": {"a": {"quat": [1, 0, 0, 0]}}})",
        R"({"apply": {"rotation": {"quat": [1, 0, 0, 0]}, "vector": [1, 0, 0]}, "to_seq": "XYZ"})",
        R"({"quat": [1, 0, 0, 0]})",
    };
    const ToolRun run = runBatch(input);
    EXPECT_EQ(run.exitStatus, 1);
    EXPECT_TRUE(run.err.empty()) << run.err;
    const auto output = lines(run.out);
    ASSERT_EQ(output.size(), input.size());
    EXPECT_EQ(Json::parse(output[0])["a_then_b"]["euler"]["seq"], "ZXZ");
    EXPECT_NEAR(Json::parse(output[1])["matrix_times_vector"][2].get<double>(), -1.0, 1e-15);
    EXPECT_NEAR(Json::parse(output[2])["slerp"]["quat"][3].get<double>(), std::sqrt(0.5), 1e-15);
    EXPECT_EQ(Json::parse(output[3])["error"],
              "line 4: compose: missing key \"b\"; expected an object with keys \"a\" and \"b\"");
    EXPECT_EQ(Json::parse(output[4])["error"].get<std::string>().rfind("line 5: to_seq: only a conversion", 0), 0u);
    EXPECT_EQ(Json::parse(output[5])["quat"][0].get<double>(), 1.0);
}

TEST(GimbalConvertBinary, FiveMegabyteLineIsRejectedAndTheNextConverts) {
    const std::string huge = "{\"quat\": [" + std::string(5'000'000, '1') + "]}";
    const ToolRun run = runTool({"--batch"}, huge + "\n{\"quat\": [1, 0, 0, 0]}\n");
    EXPECT_EQ(run.exitStatus, 1);
    const auto output = lines(run.out);
    ASSERT_EQ(output.size(), 2u);
    EXPECT_EQ(Json::parse(output[0])["error"], "line 1: longer than 1048576 bytes, the limit for one line; skipped");
    EXPECT_EQ(Json::parse(output[1])["quat"][0].get<double>(), 1.0);
}

TEST(GimbalConvertBinary, AnswersWhileTheInputIsStillOpen) {
    // A program that writes one line and waits for its answer must get it:
    // the tool may not sit on its output until stdin ends.
    int toTool[2];
    int fromTool[2];
    ASSERT_EQ(::pipe(toTool), 0);
    ASSERT_EQ(::pipe(fromTool), 0);
    const pid_t child = ::fork();
    if (child == 0) {
        ::dup2(toTool[0], 0);
        ::dup2(fromTool[1], 1);
        ::close(toTool[1]);
        ::close(fromTool[0]);
        execTool({"--batch"});
    }
    ::close(toTool[0]);
    ::close(fromTool[1]);
    const std::string line = "{\"quat\": [1, 0, 0, 0]}\n";
    ASSERT_EQ(::write(toTool[1], line.data(), line.size()), static_cast<ssize_t>(line.size()));
    std::string answer;
    while (answer.find('\n') == std::string::npos) {
        pollfd ready{fromTool[0], POLLIN, 0};
        if (::poll(&ready, 1, 10000) <= 0) break;  // 10 s: the answer did not come
        char buffer[4096];
        const ssize_t got = ::read(fromTool[0], buffer, sizeof buffer);
        if (got <= 0) break;
        answer.append(buffer, static_cast<std::size_t>(got));
    }
    ::close(toTool[1]);
    readAll(fromTool[0]);
    ::close(fromTool[0]);
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_NE(answer.find('\n'), std::string::npos) << "no answer before the input was closed";
    EXPECT_EQ(Json::parse(answer.substr(0, answer.find('\n')))["quat"][0].get<double>(), 1.0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
}

}  // namespace
}  // namespace gimbal
