// test_trace_binary.cpp — gimbal-convert trace, end to end on the sample
// recordings of assets/recordings: the lock events and filtered angles
// against the closed forms the recordings were made from (tools/
// make_recordings.cpp), the CSV form, and errors with their exit statuses.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>

namespace {

using Json = nlohmann::json;

struct Traced {
    int exitStatus = -1;
    std::vector<std::string> lines;
    std::string err;
};

std::string slurp(const std::string& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// The paths here are the build's, with no characters a shell would read.
Traced trace(const std::string& arguments) {
    // Named after the test: ctest runs the tests of this file side by side.
    const std::string base =
        testing::TempDir() + "trace_" + testing::UnitTest::GetInstance()->current_test_info()->name();
    const std::string out = base + ".out";
    const std::string err = base + ".err";
    const std::string command = std::string(GIMBAL_CONVERT_PATH) + " trace " + arguments + " >" + out + " 2>" + err;
    const int status = std::system(command.c_str());
    Traced result;
    result.exitStatus = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::stringstream lines(slurp(out));
    for (std::string line; std::getline(lines, line);) result.lines.push_back(line);
    result.err = slurp(err);
    return result;
}

std::string recording(const char* name) { return std::string(GIMBAL_RECORDINGS_DIR) + "/" + name; }

// The aircraft's pitch is −30°/s·t at t = n/50 s (n = 0..600); ZYX locks
// where the nose is within the margin of straight up (90°) or down (270°).
bool aircraftLocked(int n, double marginDeg) {
    const double climbDeg = 0.6 * n;
    return std::abs(climbDeg - 90.0) <= marginDeg || std::abs(climbDeg - 270.0) <= marginDeg;
}

}  // namespace

TEST(TraceBinary, AircraftLoopLocksWhereTheNosePassesVertical) {
    const Traced run = trace(recording("aircraft_loop.csv") + " --seq ZYX --summary-only");
    ASSERT_EQ(run.exitStatus, 0) << run.err;
    EXPECT_EQ(run.err, "");
    ASSERT_EQ(run.lines.size(), 1u);
    const Json summary = Json::parse(run.lines[0]).at("summary");
    // The runs of locked samples, found here from the closed form.
    std::vector<std::pair<double, double>> expected;
    for (int n = 0; n <= 600; ++n) {
        if (!aircraftLocked(n, 5.0)) continue;
        if (n > 0 && aircraftLocked(n - 1, 5.0))
            expected.back().second = n / 50.0;
        else
            expected.push_back({n / 50.0, n / 50.0});
    }
    ASSERT_EQ(expected.size(), 2u);
    ASSERT_EQ(summary.at("lock_events").size(), 2u);
    for (std::size_t k = 0; k < 2; ++k) {
        EXPECT_DOUBLE_EQ(summary["lock_events"][k]["start_s"].get<double>(), expected[k].first);
        EXPECT_DOUBLE_EQ(summary["lock_events"][k]["end_s"].get<double>(), expected[k].second);
    }
    EXPECT_EQ(summary["samples"], 601);
    EXPECT_EQ(summary["seq"], "ZYX");
    // Yaw and roll flip by about 180° as the nose passes vertical.
    EXPECT_GT(std::abs(summary["largest_jump"]["change_deg"].get<double>()), 170.0);
}

TEST(TraceBinary, FilteredPitchFollowsTheWholeLoopWhileRawPitchTurnsBack) {
    const Traced run = trace(recording("aircraft_loop.csv") + " --seq ZYX --margin 2");
    ASSERT_EQ(run.exitStatus, 0) << run.err;
    ASSERT_EQ(run.lines.size(), 602u);
    for (int n = 0; n <= 600; ++n) {
        const Json line = Json::parse(run.lines[static_cast<std::size_t>(n)]);
        EXPECT_DOUBLE_EQ(line["t"].get<double>(), n / 50.0);
        // Written with 9 decimals: the pitch to about 1e-6°.
        EXPECT_NEAR(line["filtered_deg"][1].get<double>(), -0.6 * n, 1e-5) << "n = " << n;
        if (n == 150 || n == 450) {
            // Exactly at the lock (t = 3 s, 9 s): a3 = 0 and a1 carries the
            // heading with the roll, 30° − 3° at the top (a1 + a3 is fixed at
            // pitch −90°) and 30° − 3° at the bottom (a1 − a3 at +90°).
            EXPECT_EQ(line["lock_distance_deg"].get<double>(), 0.0);
            EXPECT_NEAR(line["filtered_deg"][0].get<double>(), 27.0, 1e-4) << "n = " << n;
            EXPECT_EQ(line["filtered_deg"][2].get<double>(), 0.0);
        } else {
            EXPECT_NEAR(line["filtered_deg"][0].get<double>(), 30.0, 1e-4) << "n = " << n;
            EXPECT_NEAR(line["filtered_deg"][2].get<double>(), 3.0 * std::sin(2.0 * 3.14159265358979323846 * n / 200.0),
                        1e-4)
                << "n = " << n;
        }
        EXPECT_LE(std::abs(line["raw_deg"][1].get<double>()), 90.0);
        EXPECT_EQ(line["lock"].get<bool>(), aircraftLocked(n, 2.0)) << "n = " << n;
    }
    EXPECT_EQ(run.lines.back().rfind("{\"summary\":", 0), 0u);
}

TEST(TraceBinary, SpinningTopFilteredAnglesAreTheWrittenOnes) {
    const Traced run = trace(recording("spinning_top.csv") + " --seq ZXZ");
    ASSERT_EQ(run.exitStatus, 0) << run.err;
    ASSERT_EQ(run.lines.size(), 1002u);
    const double pi = 3.14159265358979323846;
    for (int n = 0; n <= 1000; ++n) {
        const double t = n / 100.0;
        const Json line = Json::parse(run.lines[static_cast<std::size_t>(n)]);
        EXPECT_NEAR(line["filtered_deg"][0].get<double>(), 36.0 * t, 1e-3) << "n = " << n;
        EXPECT_NEAR(line["filtered_deg"][1].get<double>(), 20.0 + 5.0 * std::sin(2.0 * pi * t / 1.5), 1e-3);
        EXPECT_NEAR(line["filtered_deg"][2].get<double>(), 720.0 * t, 1e-3) << "n = " << n;
    }
    const Json summary = Json::parse(run.lines.back()).at("summary");
    EXPECT_TRUE(summary["lock_events"].empty());
    EXPECT_NEAR(summary["closest_lock_distance_deg"].get<double>(), 15.0, 1e-2);
}

TEST(TraceBinary, CsvFormAndBvhJoints) {
    const Traced csv = trace(recording("arm.bvh") + " --joint Elbow --format csv");
    ASSERT_EQ(csv.exitStatus, 0) << csv.err;
    ASSERT_EQ(csv.lines.size(), 122u);
    EXPECT_EQ(
        csv.lines[0],
        "t,raw_deg_1,raw_deg_2,raw_deg_3,filtered_deg_1,filtered_deg_2,filtered_deg_3,lock,lock_distance_deg,jump");
    EXPECT_EQ(csv.lines[1], "0,0,0,0,0,0,0,0,90,0");
    EXPECT_EQ(csv.lines.back().rfind("# summary {\"summary\":", 0), 0u);
    EXPECT_EQ(Json::parse(csv.lines.back().substr(10))["summary"]["joint"], "Elbow");
}

TEST(TraceBinary, ErrorsAreOneLineWithTheirExitStatus) {
    const Traced missing = trace(recording("arm.bvh") + " --joint Hand");
    EXPECT_EQ(missing.exitStatus, 1);
    EXPECT_TRUE(missing.lines.empty());
    EXPECT_EQ(missing.err, "gimbal-convert: " + recording("arm.bvh") +
                               ": joint \"Hand\" is not in the hierarchy; its joints are Shoulder, Elbow, Wrist\n");
    const Traced format = trace(recording("arm.bvh") + " --format xml");
    EXPECT_EQ(format.exitStatus, 2);
    EXPECT_EQ(format.err, "gimbal-convert: trace: --format: \"xml\" is not jsonl or csv; see gimbal-convert --help\n");
    const Traced none = trace("");
    EXPECT_EQ(none.exitStatus, 2);
}
