// gimbal-lab end to end: the built binary, under Xvfb started here with
// xvfb-run, driven by scripted input (--script) and read back through its
// screenshot and its orientation dump (--dump-orientations).
//
// - the window starts and its screenshot matches tests/golden/app_*.png;
// - at the lock α and γ turn the left sword about one world axis while the
//   right sword turns about the axes the sliders name;
// - broken files, dropped or opened, leave the scene and the model as they
//   were, the program running, and an error banner on screen;
// - saving over an existing scene replaces it atomically, and a save that
//   fails half-way (a file size limit) leaves the old file and no temporary;
// - without a display it says so in one line and exits 1.
// When xvfb-run was not found at configure time, the tests that need it are
// reported as skipped, never as passed.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "core/angles.h"
#include "render/image.h"
#include "scene/scene_json.h"

namespace gimbal {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Large enough for every window the tests open, and the same on every run.
constexpr const char* kXvfbScreen = "-screen 0 1600x1000x24";
constexpr const char* kXvfbCleanUpRace = "xvfb-run: error: problem while cleaning up temporary directory\n";
constexpr const char* kWindowSize = "1280x720";
constexpr int kWindowWidth = 1280;

struct RunResult {
    int status = -1;
    std::string out;
    std::string err;
};

struct RunOptions {
    bool underXvfb = true;
    bool noDisplay = false;  // DISPLAY and WAYLAND_DISPLAY unset
    long fileSizeLimit = 0;  // RLIMIT_FSIZE in bytes, 0 for none
    std::string workingDirectory;  // "" for the test's own
    // Run between xvfb-run and gimbal-lab, given the program and its
    // arguments (a driver script that sends it keys and clicks).
    std::vector<std::string> wrapper;
};

std::string readWhole(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void writeWhole(const fs::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
}

RunOptions noDisplay() {
    RunOptions options;
    options.underXvfb = false;
    options.noDisplay = true;
    return options;
}

RunOptions sizeLimited(long bytes) {
    RunOptions options;
    options.fileSizeLimit = bytes;
    return options;
}

class AppWindow : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        folder_ = fs::path(GIMBAL_TEST_OUT_DIR) / info->name();
        fs::remove_all(folder_);
        fs::create_directories(folder_);
    }

    static bool haveXvfb() { return std::string(GIMBAL_XVFB_RUN).size() > 0; }

    RunResult run(std::vector<std::string> args, const RunOptions& options = {}) {
        std::vector<std::string> argv;
        // Under xvfb-run a shell records the command's own exit status:
        // xvfb-run's clean-up after it sometimes loses a race with the X
        // server it stops, prints kXvfbCleanUpRace and exits 5 whatever the
        // lab did (seen in fresh-clone runs of the files tests).
        const fs::path statusFile = fs::path(folder_.string() + ".status");
        fs::remove(statusFile);
        if (options.underXvfb)
            argv = {GIMBAL_XVFB_RUN,
                    "-a",
                    "-s",
                    kXvfbScreen,
                    "/bin/sh",
                    "-c",
                    "\"$0\" \"$@\"; s=$?; echo $s > '" + statusFile.string() + "'; exit $s"};
        // Under Xvfb the limit is the program's alone: the X server writes
        // its compiled keymap, larger than the smallest limits used here.
        const bool limitThroughPrlimit = options.underXvfb && options.fileSizeLimit > 0;
        if (limitThroughPrlimit)
            argv.insert(argv.end(), {"/usr/bin/prlimit", "--fsize=" + std::to_string(options.fileSizeLimit)});
        argv.insert(argv.end(), options.wrapper.begin(), options.wrapper.end());
        argv.push_back(GIMBAL_LAB);
        argv.insert(argv.end(), args.begin(), args.end());
        const fs::path outFile = folder_ / "stdout.txt";
        const fs::path errFile = folder_ / "stderr.txt";
        const pid_t pid = ::fork();
        if (pid == 0) {
            const int out = ::open(outFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
            const int err = ::open(errFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
            ::dup2(out, 1);
            ::dup2(err, 2);
            if (!options.workingDirectory.empty() && ::chdir(options.workingDirectory.c_str()) != 0) ::_exit(126);
            if (options.noDisplay) {
                ::unsetenv("DISPLAY");
                ::unsetenv("WAYLAND_DISPLAY");
            }
            if (options.fileSizeLimit > 0) {
                // An ignored SIGXFSZ survives exec, so writes past the limit
                // fail with EFBIG instead of killing the program.
                std::signal(SIGXFSZ, SIG_IGN);
                rlimit limit{static_cast<rlim_t>(options.fileSizeLimit), static_cast<rlim_t>(options.fileSizeLimit)};
                if (!limitThroughPrlimit) ::setrlimit(RLIMIT_FSIZE, &limit);
            }
            std::vector<char*> raw;
            for (std::string& a : argv) raw.push_back(a.data());
            raw.push_back(nullptr);
            ::execv(raw[0], raw.data());
            ::_exit(127);
        }
        RunResult result;
        int status = 0;
        ::waitpid(pid, &status, 0);
        result.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        result.out = readWhole(outFile);
        result.err = readWhole(errFile);
        const std::string race = kXvfbCleanUpRace;
        if (options.underXvfb && result.status == 5 && fs::exists(statusFile) && result.err.size() >= race.size() &&
            result.err.compare(result.err.size() - race.size(), race.size(), race) == 0) {
            result.status = std::stoi(readWhole(statusFile));
            result.err.erase(result.err.size() - race.size());
        }
        fs::remove(statusFile);
        return result;
    }

    // Runs a script from a scene and returns the dump's steps.
    json runScript(const std::string& scene, const std::string& script, RunResult* result = nullptr,
                   const RunOptions& options = {}) {
        const fs::path scriptFile = folder_ / "moves.txt";
        const fs::path dumpFile = folder_ / "orientations.json";
        writeWhole(scriptFile, script);
        std::vector<std::string> args;
        if (!scene.empty()) args.push_back(scene);
        for (const char* a : {"--window-size", kWindowSize, "--frames", "1"}) args.emplace_back(a);
        args.insert(args.end(), {"--script", scriptFile.string(), "--dump-orientations", dumpFile.string()});
        const RunResult r = run(args, options);
        if (result != nullptr) *result = r;
        EXPECT_EQ(r.status, 0) << r.err;
        if (!fs::exists(dumpFile)) {
            ADD_FAILURE() << "no orientation dump written; stderr: " << r.err;
            return json::array();
        }
        return json::parse(readWhole(dumpFile))["steps"];
    }

    // Drives the window as a person does: gimbal-lab started plainly (not
    // automated, so the pointer and the keys reach ImGui), the xdotool
    // commands `moves` against its window ($wid; coordinates in the
    // window's pixels), then Ctrl+Q. The dump's last step, "(quit)", is the
    // state the window was left in.
    // `environment`: assignments for the window alone (sh syntax, e.g.
    // "GALLIUM_DRIVER=softpipe").
    json driveByHand(const std::vector<std::string>& args, const std::string& moves,
                     const std::string& environment = "", const std::string& settleSeconds = "0.5") {
        const fs::path driver = folder_ / "driver.sh";
        const fs::path dumpFile = folder_ / "orientations.json";
        writeWhole(driver, environment + (environment.empty() ? "" : " ") +
                               "\"$@\" & pid=$!\n"
                               "wid=$(" GIMBAL_XDOTOOL
                               " search --sync --onlyvisible --pid $pid | head -n 1)\n"
                               "xdotool() { " GIMBAL_XDOTOOL
                               " \"$@\"; }\n"
                               "sleep " +
                               settleSeconds + "\n" + moves +
                               "\nsleep 0.3\n"
                               "xdotool key ctrl+q\n"
                               "wait $pid\n");
        std::vector<std::string> all = {"--window-size", kWindowSize, "--dump-orientations", dumpFile.string()};
        all.insert(all.end(), args.begin(), args.end());
        RunOptions options;
        options.wrapper = {"/bin/sh", driver.string()};
        const RunResult r = run(all, options);
        EXPECT_EQ(r.status, 0) << r.err;
        if (!fs::exists(dumpFile)) {
            ADD_FAILURE() << "no orientation dump written; stderr: " << r.err;
            return json::object();
        }
        const json steps = json::parse(readWhole(dumpFile))["steps"];
        EXPECT_EQ(steps.back()["command"], "(quit)");
        return steps.back();
    }

    // Where the window lays out what a test clicks, for the same arguments:
    // the "layout" of an automated run's first step (orientation_dump.h).
    json layoutOf(const std::vector<std::string>& args) {
        const fs::path dumpFile = folder_ / "layout.json";
        std::vector<std::string> all = {"--window-size",       kWindowSize,      "--frames", "1",
                                        "--dump-orientations", dumpFile.string()};
        all.insert(all.end(), args.begin(), args.end());
        const RunResult r = run(all);
        EXPECT_EQ(r.status, 0) << r.err;
        if (!fs::exists(dumpFile)) return json::object();
        return json::parse(readWhole(dumpFile))["steps"][0]["layout"];
    }

    // "X Y": the middle of a rectangle [x0, y0, x1, y1] as xdotool takes it
    // (the window's pixels are its framebuffer's under Xvfb).
    static std::string middleOf(const json& rect) {
        const int x = static_cast<int>(std::lround(0.5 * (rect[0].get<double>() + rect[2].get<double>())));
        const int y = static_cast<int>(std::lround(0.5 * (rect[1].get<double>() + rect[3].get<double>())));
        return std::to_string(x) + " " + std::to_string(y);
    }

    // Ctrl+click each slider, type a value, Enter, then a nudge key, at a
    // typist's 12 ms a key.
    static std::string typeIntoEverySlider(const json& layout) {
        std::string moves;
        for (const auto& [slider, typed, after] :
             {std::tuple{"alpha", "42", "q"}, std::tuple{"beta", "12", "w"}, std::tuple{"gamma", "33", "e"}}) {
            moves += "xdotool mousemove --window $wid " + middleOf(layout[slider]) +
                     " keydown ctrl click 1 keyup ctrl\n" + "xdotool type --delay 12 " + typed + "\n" +
                     "xdotool key --delay 12 Return " + after + "\n";
        }
        return moves;
    }

    static glm::dvec3 axisOf(const json& side) {
        const json& a = side.at("turn").at("axis");
        return {a[0].get<double>(), a[1].get<double>(), a[2].get<double>()};
    }

    static std::string scenePath(const char* name) { return std::string(GIMBAL_SCENES_DIR) + "/" + name; }

    fs::path folder_;
};

#define REQUIRE_XVFB()                                                               \
    do {                                                                             \
        if (!haveXvfb()) GTEST_SKIP() << "xvfb-run was not found at configure time"; \
    } while (0)

#define REQUIRE_XDOTOOL()                                                                                   \
    do {                                                                                                    \
        REQUIRE_XVFB();                                                                                     \
        if (std::string(GIMBAL_XDOTOOL).empty()) GTEST_SKIP() << "xdotool was not found at configure time"; \
    } while (0)

TEST_F(AppWindow, WithoutADisplayItSaysSoInOneLine) {
    const RunResult r = run({scenePath("lock_xyz.json")}, noDisplay());
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err,
              "gimbal-lab: no display (DISPLAY is not set or cannot be opened); use gimbal-render for headless "
              "images\n");
}

TEST_F(AppWindow, ABadCommandLineOrScriptIsRefusedBeforeAnyWindow) {
    RunResult r = run({"--ui-scale", "12"}, noDisplay());
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, "gimbal-lab: --ui-scale: expected a number from 0.25 to 4, got \"12\" (see gimbal-lab --help)\n");
    writeWhole(folder_ / "bad.txt", "set beta 90\nspin twice\n");
    r = run({"--script", (folder_ / "bad.txt").string()}, noDisplay());
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, "gimbal-lab: " + (folder_ / "bad.txt").string() + ":2: unknown command \"spin\"\n");
}

TEST_F(AppWindow, StartsAndItsScreenshotMatchesTheGolden) {
    REQUIRE_XVFB();
    const fs::path actual = folder_ / "app_lock_xyz.png";
    // Started from the scenes' folder with a relative name, so the panel's
    // file field shows the same text wherever the sources are.
    RunOptions options;
    options.workingDirectory = GIMBAL_SCENES_DIR;
    const RunResult r =
        run({"lock_xyz.json", "--window-size", kWindowSize, "--frames", "3", "--screenshot", actual.string()}, options);
    ASSERT_EQ(r.status, 0) << r.err;
    const fs::path golden = fs::path(GIMBAL_GOLDEN_DIR) / "app_lock_xyz.png";
    // A test run never writes a golden (scripts/update-goldens copies this
    // test's actual image); the old update variable is an error, not a pass.
    ASSERT_EQ(std::getenv("GIMBAL_UPDATE_GOLDENS"), nullptr)
        << "GIMBAL_UPDATE_GOLDENS is set: update goldens with scripts/update-goldens";
    const auto expected = readPng(golden.string());
    ASSERT_TRUE(expected.ok()) << "golden missing: " << golden << " (scripts/update-goldens makes it)";
    const auto shot = readPng(actual.string());
    ASSERT_TRUE(shot.ok()) << shot.error();
    EXPECT_EQ(shot.value().width, 1280);
    EXPECT_EQ(shot.value().height, 720);
    // The golden rule of the render tests (GoldenRule, src/render/image.h).
    const GoldenRule rule;
    const auto comparison = compareImages(shot.value(), expected.value(), rule);
    ASSERT_TRUE(comparison.ok()) << comparison.error();
    if (!comparison.value().passes(rule)) {
        const fs::path diff = folder_ / "app_lock_xyz.diff.png";
        (void)writePngAtomic(comparison.value().diff, diff.string());
        FAIL() << comparison.value().summary(rule) << "\n  actual: " << actual << "\n  golden: " << golden
               << "\n  diff:   " << diff;
    }
}

TEST_F(AppWindow, AtTheLockAlphaAndGammaTurnTheLeftSwordAboutOneAxisButNotTheRightOne) {
    REQUIRE_XVFB();
    // From rest: β to the lock, then α and γ each by +10°.
    const json steps = runScript(scenePath("identity.json"), "set beta 90\nmove alpha 10\nmove gamma 10\n");
    ASSERT_EQ(steps.size(), 4u);
    EXPECT_EQ(steps[1]["euler"]["gimbal_lock"], true);
    const json& alpha = steps[2];
    const json& gamma = steps[3];
    EXPECT_EQ(alpha["command"], "move alpha 10");
    EXPECT_NEAR(alpha["euler"]["turn"]["deg"].get<double>(), 10.0, 1e-9);
    EXPECT_NEAR(gamma["euler"]["turn"]["deg"].get<double>(), 10.0, 1e-9);
    // Left: one and the same world axis (x) for both sliders.
    const glm::dvec3 leftAlpha = axisOf(alpha["euler"]);
    const glm::dvec3 leftGamma = axisOf(gamma["euler"]);
    EXPECT_NEAR(glm::dot(leftAlpha, leftGamma), 1.0, 1e-9);
    EXPECT_NEAR(leftAlpha.x, 1.0, 1e-9);
    // Right: x for α, z for γ: perpendicular.
    const glm::dvec3 rightAlpha = axisOf(alpha["quat"]);
    const glm::dvec3 rightGamma = axisOf(gamma["quat"]);
    EXPECT_NEAR(rightAlpha.x, 1.0, 1e-9);
    EXPECT_NEAR(rightGamma.z, 1.0, 1e-9);
    EXPECT_NEAR(glm::dot(rightAlpha, rightGamma), 0.0, 1e-9);
    // The right side's extracted angles jumped (0, 90, 80) → (−90, 80, 90)
    // after a 10° turn, and the panel showed it.
    EXPECT_EQ(gamma["history_jump"], true);
    EXPECT_EQ(gamma["jump_highlight_drawn"], true);
    EXPECT_EQ(alpha["history_jump"], false);
}

// How many pixels of `image` are within `tolerance` of `rgb` in every channel.
std::size_t pixelsNear(const Image& image, int r, int g, int b, int tolerance) {
    std::size_t count = 0;
    for (std::size_t p = 0; p < image.rgba.size(); p += 4) {
        if (std::abs(image.rgba[p] - r) <= tolerance && std::abs(image.rgba[p + 1] - g) <= tolerance &&
            std::abs(image.rgba[p + 2] - b) <= tolerance)
            ++count;
    }
    return count;
}

// What the dump says was drawn is in the pixels: the jump highlight's red
// (150, 30, 22), on the Numbers tab while the panel shows another, and the
// error banner's dark red (0.45, 0.08, 0.07) until Escape dismisses it.
TEST_F(AppWindow, TheJumpHighlightAndTheErrorBannerAreInTheScreenshot) {
    REQUIRE_XVFB();
    const json steps = runScript(scenePath("identity.json"),
                                 "set beta 90\nmove alpha 10\nscreenshot calm.png\nmove gamma 10\n"
                                 "screenshot jump.png\nopen missing.json\nscreenshot error.png\nkey Escape\n"
                                 "screenshot dismissed.png\n");
    ASSERT_EQ(steps.size(), 10u);
    const auto shot = [&](const char* name) {
        auto image = readPng((folder_ / name).string());
        EXPECT_TRUE(image.ok()) << image.error();
        return image.ok() ? image.value() : Image{};
    };
    const Image calm = shot("calm.png");
    const Image jump = shot("jump.png");
    const Image error = shot("error.png");
    const Image dismissed = shot("dismissed.png");
    EXPECT_EQ(steps[5]["jump_highlight_drawn"], true);
    EXPECT_EQ(pixelsNear(calm, 150, 30, 22, 6), 0u) << "a highlight with no jump";
    EXPECT_GT(pixelsNear(jump, 150, 30, 22, 6), 400u) << "the jump highlight is not in the picture";
    EXPECT_EQ(steps[7]["error_banner_drawn"], true);
    EXPECT_GT(pixelsNear(error, 112, 20, 18, 10), 5000u) << "the error banner is not in the picture";
    // The lit Numbers tab's rounded edges blend its red with the panel
    // through the banner's colour: a few hundred pixels, against the
    // banner's thousands.
    EXPECT_LT(pixelsNear(jump, 112, 20, 18, 10), 500u);
    EXPECT_LT(pixelsNear(dismissed, 112, 20, 18, 10), 500u) << "the banner stayed after Escape";
}

TEST_F(AppWindow, APathIsBuiltFromKeyframesAndFollowedInBothViews) {
    REQUIRE_XVFB();
    const json steps = runScript(scenePath("identity.json"),
                                 "set alpha 30\n"
                                 "path follow on\n"  // A = B = the sliders' angles: nothing jumps
                                 "path b 90 45 90\n"
                                 "path t 0.5\n"
                                 "path capture a\n"  // A ← the Euler-LERP point at t = 0.5
                                 "path interpolation matrix_lerp\n"
                                 "path follow off\n");
    ASSERT_EQ(steps.size(), 8u);
    const auto angles = [](const json& a) {
        return glm::dvec3(a[0].get<double>(), a[1].get<double>(), a[2].get<double>());
    };
    const json& on = steps[2];
    EXPECT_EQ(on["path_enabled"], true);
    EXPECT_EQ(angles(on["path"]["a_deg"]), glm::dvec3(30, 0, 0));
    EXPECT_EQ(angles(on["path"]["b_deg"]), glm::dvec3(30, 0, 0));
    EXPECT_EQ(on["euler"]["matrix"], steps[1]["euler"]["matrix"]);
    // Halfway from (30, 0, 0) to (90, 45, 90): the left view shows (60, 22.5, 45).
    const json& half = steps[4];
    EXPECT_EQ(half["path"]["t"], 0.5);
    const glm::dvec3 extracted = angles(half["euler"]["extracted_deg"]);
    EXPECT_NEAR(extracted.x, 60.0, 1e-9);
    EXPECT_NEAR(extracted.y, 22.5, 1e-9);
    EXPECT_NEAR(extracted.z, 45.0, 1e-9);
    const glm::dvec3 captured = angles(steps[5]["path"]["a_deg"]);
    EXPECT_NEAR(captured.x, 60.0, 1e-12);
    EXPECT_NEAR(captured.y, 22.5, 1e-12);
    EXPECT_NEAR(captured.z, 45.0, 1e-12);
    // Matrix LERP on the right: not a rotation halfway between A and B.
    EXPECT_EQ(steps[6]["path"]["interpolation"], "matrix_lerp");
    EXPECT_EQ(steps[6]["quat"]["not_a_rotation"], true);
    // Off again: the sliders' orientation is back on the left.
    EXPECT_EQ(steps[7]["path_enabled"], false);
    EXPECT_EQ(steps[7]["euler"]["matrix"], steps[1]["euler"]["matrix"]);
}

TEST_F(AppWindow, BodyAxesTurnTheRightSwordAboutItsOwnAxes) {
    REQUIRE_XVFB();
    const json steps = runScript(scenePath("identity.json"), "set beta 90\naxes body\nmove gamma 10\nmove alpha 10\n");
    ASSERT_EQ(steps.size(), 5u);
    EXPECT_EQ(steps[3]["slider_axes"], "body");
    // After Ry(90°) the body's z lies along world x.
    const glm::dvec3 gamma = axisOf(steps[3]["quat"]);
    EXPECT_NEAR(gamma.x, 1.0, 1e-9);
    // Then α turns about the body's x as it lies now: the first column of
    // the right sword's matrix before the move.
    const json& rows = steps[3]["quat"]["matrix"];
    const glm::dvec3 bodyX(rows[0][0].get<double>(), rows[1][0].get<double>(), rows[2][0].get<double>());
    const glm::dvec3 alphaAxis = axisOf(steps[4]["quat"]);
    EXPECT_NEAR(glm::dot(alphaAxis, bodyX), 1.0, 1e-9);
    EXPECT_NEAR(bodyX.z, -std::cos(degToRad(10.0)), 1e-9);
}

TEST_F(AppWindow, BrokenFilesKeepTheSceneAndTheModelAndShowAnError) {
    REQUIRE_XVFB();
    writeWhole(folder_ / "broken.json", R"({"gimbal_lab_scene": 1, "euler": {"deg": [0, "x", 0]}})");
    writeWhole(folder_ / "truncated.json", R"({"gimbal_lab_scene": 1, "euler": )");
    writeWhole(folder_ / "broken.glb", std::string("glTF\x02\x00\x00\x00\x40\x00\x00\x00garbage", 19));
    writeWhole(folder_ / "notes.txt", "not a scene");
    writeWhole(folder_ / "bad_model.json",
               R"({"gimbal_lab_scene": 1, "euler": {"deg": [1, 2, 3]}, "model": "broken.glb"})");
    const std::string script = "drop " + std::string(GIMBAL_SWORD_GLB) +
                               "\n"
                               "drop broken.json\n"
                               "drop broken.glb\n"
                               "open truncated.json\n"
                               "open missing.json\n"
                               "drop notes.txt\n"
                               "open bad_model.json\n"
                               "key Escape\n"
                               "move alpha 5\n";
    const json steps = runScript(scenePath("lock_xyz.json"), script);
    ASSERT_EQ(steps.size(), 10u);
    const json& start = steps[1];  // the good model is shown
    EXPECT_EQ(start["model"], fs::absolute(GIMBAL_SWORD_GLB).string());
    EXPECT_EQ(start["message_kind"], "note");
    for (std::size_t i = 2; i <= 7; ++i) {
        const json& step = steps[i];
        SCOPED_TRACE(step["command"].get<std::string>());
        EXPECT_EQ(step["message_kind"], "error");
        EXPECT_EQ(step["error_banner_drawn"], true);
        EXPECT_EQ(step["euler_deg"], start["euler_deg"]);
        EXPECT_EQ(step["quat_state"], start["quat_state"]);
        EXPECT_EQ(step["title"], "Gimbal lock in XYZ");
        EXPECT_EQ(step["model"], start["model"]);
    }
    EXPECT_NE(steps[2]["message"].get<std::string>().find("broken.json: euler.deg[1]"), std::string::npos);
    EXPECT_NE(steps[3]["message"].get<std::string>().find("broken.glb"), std::string::npos);
    EXPECT_NE(steps[5]["message"].get<std::string>().find("missing.json"), std::string::npos);
    EXPECT_NE(steps[6]["message"].get<std::string>().find("not a scene (.json) or a model"), std::string::npos);
    EXPECT_NE(steps[7]["message"].get<std::string>().find("bad_model.json: model: "), std::string::npos);
    // Escape dismisses the banner; the program still answers the sliders.
    EXPECT_EQ(steps[8]["message_kind"], "none");
    EXPECT_EQ(steps[8]["error_banner_drawn"], false);
    EXPECT_EQ(steps[9]["euler_deg"][0], 25.0);
}

TEST_F(AppWindow, ABrokenSceneOnTheCommandLineFailsWithOneLine) {
    REQUIRE_XVFB();
    writeWhole(folder_ / "broken.json", R"({"gimbal_lab_scene": 7})");
    const RunResult r = run({(folder_ / "broken.json").string(), "--frames", "1"});
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("gimbal-lab: " + (folder_ / "broken.json").string() + ": "), std::string::npos) << r.err;
}

TEST_F(AppWindow, SavingOverAnExistingSceneReplacesItAtomically) {
    REQUIRE_XVFB();
    const fs::path saves = folder_ / "saves";
    fs::create_directories(saves);
    const fs::path target = saves / "lecture.json";
    fs::copy_file(scenePath("lock_xyz.json"), target);
    const json steps = runScript(target.string(), "set alpha 33\nsequence zxz\nsave " + target.string() + "\n");
    ASSERT_EQ(steps.size(), 4u);
    EXPECT_EQ(steps[3]["message_kind"], "note");
    const auto saved = readSceneFile(target.string());
    ASSERT_TRUE(saved.ok()) << saved.error();
    EXPECT_EQ(saved.value().scene.eulerDeg.x, 33.0);
    EXPECT_EQ(saved.value().scene.sequence.name(), "zxz");
    // The new sequence left the set-up the preset's title described (Lab::leaveSetUp).
    EXPECT_EQ(saved.value().scene.title, "");
    EXPECT_EQ(saved.value().scene.caption, "");
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(saves)) names.push_back(entry.path().filename().string());
    EXPECT_EQ(names, std::vector<std::string>{"lecture.json"}) << "a temporary file was left behind";
}

TEST_F(AppWindow, ASaveThatFailsLeavesTheOldFileAndNoTemporary) {
    REQUIRE_XVFB();
    const fs::path saves = folder_ / "saves";
    fs::create_directories(saves);
    const fs::path target = saves / "lecture.json";
    fs::copy_file(scenePath("lock_xyz.json"), target);
    const std::string before = readWhole(target);
    // The program runs under a file size limit smaller than the scene it
    // saves (about 1,000 bytes: scene text is bounded, so the limit is
    // small): the write of the temporary file fails midway. No dump: it
    // would not fit either.
    const fs::path script = folder_ / "moves.txt";
    writeWhole(script, "set gamma 9\nsave " + target.string() + "\nset gamma 10\n");
    const RunResult r =
        run({target.string(), "--window-size", kWindowSize, "--frames", "1", "--script", script.string()},
            sizeLimited(600));
    EXPECT_EQ(r.status, 0) << "the window goes on after a failed save: " << r.err;
    EXPECT_NE(r.err.find("gimbal-lab: error: " + target.string() + ": not saved: writing failed: File too large"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(readWhole(target), before);
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(saves)) names.push_back(entry.path().filename().string());
    EXPECT_EQ(names, std::vector<std::string>{"lecture.json"}) << "a temporary file was left behind";
}

TEST_F(AppWindow, KeysPresetsAndCamera) {
    REQUIRE_XVFB();
    const json steps = runScript("",
                                 "key 2\n"  // preset 2: the lock
                                 "key PageDown\n"  // preset 3: the sword
                                 "key Backspace\n"  // both to the identity
                                 "key W\nkey W\n"  // β + 10°
                                 "key Space\n"  // q ← Euler
                                 "key B\n"  // body axes
                                 "key I\n"  // extrinsic
                                 "key Tab\n"  // panel hidden
                                 "orbit 100 0\nzoom 2\nkey C\n"
                                 "key F1\n"
                                 "key H\n");  // caption hidden
    ASSERT_EQ(steps.size(), 15u);
    EXPECT_EQ(steps[1]["title"], "Gimbal lock in XYZ");
    EXPECT_EQ(steps[2]["title"], "The lecture's sword");
    EXPECT_EQ(steps[3]["euler_deg"], json::array({0.0, 0.0, 0.0}));
    EXPECT_EQ(steps[5]["euler_deg"], json::array({0.0, 10.0, 0.0}));
    EXPECT_EQ(steps[6]["quat"]["quaternion"], steps[6]["euler"]["quaternion"]);
    EXPECT_EQ(steps[7]["slider_axes"], "body");
    EXPECT_EQ(steps[8]["sequence"], "xyz");
    EXPECT_EQ(steps[9]["panel_shown"], false);
    EXPECT_NEAR(steps[10]["camera"]["yaw_deg"].get<double>(), 35.0 - 35.0, 1e-9);
    EXPECT_NEAR(steps[11]["camera"]["distance"].get<double>(), 8.0 * 0.81, 1e-9);
    EXPECT_EQ(steps[12]["camera"], steps[1]["camera"]);
    EXPECT_EQ(steps[13]["help_drawn"], true);
    EXPECT_EQ(steps[13]["caption_shown"], true);
    EXPECT_EQ(steps[14]["caption_shown"], false);
}

// --palette is the lecturer's choice for the whole run: it outlives the tour's
// steps and is saved with the scene; V changes it.
TEST_F(AppWindow, ThePaletteFromTheCommandLineStaysThroughTheTourAndIsSaved) {
    REQUIRE_XVFB();
    const fs::path scriptFile = folder_ / "palette.txt";
    const fs::path safe = folder_ / "safe.json";
    const fs::path standard = folder_ / "standard.json";
    writeWhole(scriptFile, "key PageDown\nsave " + safe.string() + "\nkey V\nsave " + standard.string() + "\n");
    const RunResult r = run({"--tour", "4", "--palette", "safe", "--window-size", kWindowSize, "--frames", "1",
                             "--script", scriptFile.string()});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto first = readSceneFile(safe.string());
    ASSERT_TRUE(first.ok()) << first.error();
    EXPECT_EQ(first.value().scene.view.palette, Palette::Safe);
    // Step 5, the one PageDown went on to.
    const auto step = readSceneFile(std::string(GIMBAL_SCENES_DIR) + "/../lecture/05_gimbal_lock.json");
    ASSERT_TRUE(step.ok()) << step.error();
    EXPECT_EQ(first.value().scene.title, step.value().scene.title);
    const auto second = readSceneFile(standard.string());
    ASSERT_TRUE(second.ok()) << second.error();
    EXPECT_EQ(second.value().scene.view.palette, Palette::Standard);
}

// Typed values closed by Enter, with the keys 12 ms apart (xdotool's
// default): ImGui 1.86 lost a press and release inside one frame, so Enter
// was lost about half the time, the entry stayed open and the next key went
// into it. Three sliders in turn: each ends at its typed value plus the nudge
// of the key after Enter, only if every Enter closed its entry.
TEST_F(AppWindow, EnterClosesATypedValueAndTheNextKeyActsHoweverFastTheyCome) {
    REQUIRE_XDOTOOL();
    const json end = driveByHand({}, typeIntoEverySlider(layoutOf({})));
    EXPECT_EQ(end["euler_deg"], json::array({47.0, 17.0, 38.0}));
}

// The same typing into a window whose frames take 100 ms and more (Mesa's
// softpipe, as slow as a sanitizer build): the queue falls behind the
// pointer, and a click shown late must still land where it happened. ImGui
// 1.86's backend took the live pointer, already on γ, for β's Ctrl+click:
// β kept 5° (the nudge) and its 12 went to γ.
TEST_F(AppWindow, AClickShownLateIsTakenWhereItHappened) {
    REQUIRE_XDOTOOL();
    const json end = driveByHand({}, typeIntoEverySlider(layoutOf({})), "GALLIUM_DRIVER=softpipe");
    EXPECT_EQ(end["euler_deg"], json::array({47.0, 17.0, 38.0}));
}

// The File field takes quick keys as typed: Ctrl+A selects what was there,
// two Backspaces 12 ms apart remove two letters, Enter opens the name (both
// were dropped when a press and its release fell into one frame).
TEST_F(AppWindow, TheFileFieldTakesCtrlAAndQuickBackspaces) {
    REQUIRE_XDOTOOL();
    const json end = driveByHand({}, "xdotool mousemove --window $wid " + middleOf(layoutOf({})["file"]) +
                                         " click 1\n"
                                         "xdotool type --delay 12 zz\n"
                                         "xdotool key --delay 12 ctrl+a\n"
                                         "xdotool type --delay 12 abcd\n"
                                         "xdotool key --delay 12 BackSpace BackSpace\n"
                                         "xdotool type --delay 12 .json\n"
                                         "xdotool key --delay 12 Return");
    EXPECT_EQ(end["message_kind"], "error");
    EXPECT_EQ(end["message"], "ab.json: file not found");
}

// A person quicker than the first frame: the click on the File field comes
// as soon as the window is mapped, before a frame under softpipe has laid out
// any widget. It waits for that frame (it focused nothing, and the keys
// after it went to the shortcuts: under a loaded machine the test above
// failed 4 times in 5 that way).
TEST_F(AppWindow, InputBeforeTheFirstFrameWaitsForIt) {
    REQUIRE_XDOTOOL();
    // The font atlas, larger at --ui-scale 1.5, is what the window builds
    // between being mapped and its first frame: the click comes in between.
    const std::vector<std::string> args = {"--ui-scale", "1.5"};
    const json end = driveByHand(args,
                                 "xdotool mousemove --window $wid " + middleOf(layoutOf(args)["file"]) +
                                     " click 1\n"
                                     "xdotool type --delay 12 ab.json\n"
                                     "xdotool key --delay 12 Return",
                                 "GALLIUM_DRIVER=softpipe", "0");
    EXPECT_EQ(end["message_kind"], "error");
    EXPECT_EQ(end["message"], "ab.json: file not found");
}

// Step 1: a drag that starts on the R² plane turns θ and leaves the camera.
// The window draws nothing while the pointer moves over the views, so at the
// press ImGui's last frame had not seen the pointer over the plane; the press
// was taken for a drag on the view and orbited the camera as well.
TEST_F(AppWindow, ADragOnTheRotationPlaneTurnsThetaAndNotTheCamera) {
    REQUIRE_XDOTOOL();
    // From the right view straight onto the plane, right of its middle (the
    // origin: the middle of the square that takes the pointer, the dump's
    // lesson area), then up and round to the left of straight up, within a
    // fifth of the square's side of the middle.
    const json view = layoutOf({"--tour", "1"})["lesson_area"];
    ASSERT_GT(view[3].get<int>(), 0) << "step 1 takes no pointer";
    const auto at = [&](double right, double up) {
        const double unit = 0.2 * view[3].get<double>();
        const double x = view[0].get<double>() + 0.5 * view[2].get<double>() + right * unit;
        const double y = view[1].get<double>() + 0.5 * view[3].get<double>() - up * unit;
        return std::to_string(std::lround(x)) + " " + std::to_string(std::lround(y));
    };
    std::string moves = "xdotool mousemove --window $wid " + std::to_string(kWindowWidth - 100) + " 300\n" +
                        "sleep 0.3\n" + "xdotool mousemove --window $wid " + at(0.9, 0.0) + "\n" +
                        "sleep 0.3\nxdotool mousedown 1\n";
    for (const auto& [right, up] : {std::pair{0.75, 0.45}, {0.45, 0.75}, {0.0, 0.9}, {-0.3, 0.85}})
        moves += "xdotool mousemove --window $wid " + at(right, up) + "; sleep 0.05\n";
    const json end = driveByHand({"--tour", "1"}, moves + "xdotool mouseup 1");
    EXPECT_EQ(end["tour_step"], 1);
    const auto step = readSceneFile(std::string(GIMBAL_SCENES_DIR) + "/../lecture/01_rotation_2d.json");
    ASSERT_TRUE(step.ok()) << step.error();
    const Camera& camera = step.value().scene.camera;
    EXPECT_EQ(end["camera"],
              json({{"yaw_deg", camera.yawDeg}, {"pitch_deg", camera.pitchDeg}, {"distance", camera.distance}}))
        << "the drag orbited the camera";
    // The right sword shows Rz(θ): θ followed the pointer, from 30° to the
    // angle from v (26.6° above x) to the last point (about 110° above x).
    const double thetaDeg = radToDeg(2.0 * std::acos(end["quat"]["quaternion"][0].get<double>()));
    EXPECT_GT(thetaDeg, 60.0) << "θ did not follow the drag";
}

// A note fades 4 s after it appears even when nothing else happens: the idle
// window wakes for it. Ctrl+Q ends the run before its own wake counts the
// time down, so the (quit) step shows what the idle window did.
// --bench-frames reports its frames beside the floor measured in the same
// run, a bare clear and swap of the window (docs/performance.md compares
// them); no figure is judged here.
TEST_F(AppWindow, TheBenchReportsItsFramesBesideABareClearAndSwap) {
    REQUIRE_XVFB();
    const RunResult r = run({"--bench-frames", "5", "--window-size", kWindowSize});
    ASSERT_EQ(r.status, 0) << r.err;
    const json report = json::parse(r.out);
    EXPECT_EQ(report.at("frames"), 5);
    for (const char* key : {"ms_median", "ms_p95", "baseline_clear_swap_ms_median", "baseline_clear_swap_ms_p95"})
        EXPECT_GT(report.at(key).get<double>(), 0.0) << key;
}

TEST_F(AppWindow, ANoteFadesInAnIdleWindow) {
    REQUIRE_XDOTOOL();
    const json end = driveByHand({}, "xdotool key --delay 100 t t\nsleep 5");
    EXPECT_EQ(end["tour_step"], 0);
    EXPECT_EQ(end["message"], "");
    EXPECT_EQ(end["message_kind"], "none");
}

TEST_F(AppWindow, TheTourStartsAtItsStepAndTheClickerKeysWalkThroughIt) {
    REQUIRE_XVFB();
    const fs::path scriptFile = folder_ / "clicker.txt";
    const fs::path dumpFile = folder_ / "orientations.json";
    const auto runTour = [&](const std::string& step, const std::string& script) {
        writeWhole(scriptFile, script);
        const RunResult r = run({"--tour", step, "--window-size", kWindowSize, "--frames", "1", "--script",
                                 scriptFile.string(), "--dump-orientations", dumpFile.string()});
        EXPECT_EQ(r.status, 0) << r.err;
        return json::parse(readWhole(dumpFile))["steps"];
    };
    const json steps = runTour("2",
                               "key PageUp\n"  // 1
                               "key Left\n"  // stays at the first step
                               "key PageDown\n"  // 2
                               "key Right\n"  // 3
                               "key Space\n"  // 4: Space is "next" in the tour
                               "key Shift+Space\n"  // 3
                               "key E\n"  // γ + 5°: the sliders still work
                               "key T\n"  // tour off
                               "key PageDown\n"  // now the next preset
                               "key T\n");  // back to step 3
    ASSERT_EQ(steps.size(), 11u);
    const int expected[] = {2, 1, 1, 2, 3, 4, 3, 3, 0, 0, 3};
    for (std::size_t i = 0; i < steps.size(); ++i)
        EXPECT_EQ(steps[i]["tour_step"], expected[i]) << "after " << steps[i]["command"];
    EXPECT_EQ(steps[0]["title"], "2 · The basic rotations");
    EXPECT_EQ(steps[1]["title"], "1 · Rotation in R²");
    EXPECT_EQ(steps[4]["title"], "3 · Matrix drift");
    EXPECT_EQ(steps[5]["title"], "4 · Matrix LERP is not a rotation");
    EXPECT_EQ(steps[7]["title"], steps[6]["title"]);
    // Outside the tour PageDown is the next preset again (from none: the first).
    EXPECT_EQ(steps[9]["title"], "Identity");
    EXPECT_EQ(steps[10]["title"], "3 · Matrix drift");

    // At the last step the clicker stays there.
    const int count = steps[0]["tour_steps"].get<int>();
    EXPECT_GE(count, 10);
    const json last = runTour(std::to_string(count), "key PageDown\nkey Space\n");
    ASSERT_EQ(last.size(), 3u);
    for (const json& step : last) EXPECT_EQ(step["tour_step"], count);
}

TEST_F(AppWindow, ABadTourStepIsOneLineAndExit2) {
    const RunResult r = run({"--tour", "999"}, noDisplay());
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err.rfind("gimbal-lab: --tour: expected a step from 1 to ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(", got \"999\" (see gimbal-lab --help)\n"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
}

TEST_F(AppWindow, TheLessonStepsShowTheirStepNumberAndLesson) {
    REQUIRE_XVFB();
    const fs::path scriptFile = folder_ / "steps.txt";
    const fs::path dumpFile = folder_ / "orientations.json";
    const fs::path shot = folder_ / "drift.png";
    writeWhole(scriptFile, "key PageDown\nkey PageDown\n");
    const RunResult r = run({"--tour", "--window-size", kWindowSize, "--frames", "2", "--script", scriptFile.string(),
                             "--dump-orientations", dumpFile.string(), "--screenshot", shot.string()});
    ASSERT_EQ(r.status, 0) << r.err;
    const json steps = json::parse(readWhole(dumpFile))["steps"];
    ASSERT_EQ(steps.size(), 3u);
    EXPECT_EQ(steps[0]["lesson"], "rotation_2d");
    EXPECT_EQ(steps[1]["lesson"], "none");
    EXPECT_EQ(steps[2]["lesson"], "drift");
    // The right sword of the R² step is Rz(θ), θ = 30°, whatever the file's quaternion.
    EXPECT_NEAR(steps[0]["quat"]["quaternion"][3].get<double>(), std::sin(degToRad(15.0)), 1e-9);
    auto image = readPng(shot.string());
    ASSERT_TRUE(image.ok()) << image.error();
    EXPECT_EQ(image.value().width, 1280);
}

}  // namespace
}  // namespace gimbal
