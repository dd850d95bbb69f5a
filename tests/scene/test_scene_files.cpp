// Scene files on disk: reading (size cap, folders, missing files) and the
// atomic save (a failed save leaves the old file and no temporary behind).

#include "scene/scene_json.h"
#include "scene_test_support.h"

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <fstream>

namespace gimbal {
namespace {

namespace fs = std::filesystem;
using SceneFiles = test::ScratchFolder;

TEST_F(SceneFiles, ReadsAFile) {
    const fs::path file = folder_ / "lock.json";
    test::writeWholeFile(file, R"({"gimbal_lab_scene": 1, "euler": {"deg": [20, 90, 30]}, "extra": 1})");
    const auto load = readSceneFile(file.string());
    ASSERT_TRUE(load.ok()) << load.error();
    EXPECT_EQ(load.value().scene.eulerDeg, glm::dvec3(20, 90, 30));
    EXPECT_EQ(load.value().warnings, (std::vector<std::string>{file.string() + ": extra: unknown key, ignored"}));
}

TEST_F(SceneFiles, ErrorsStartWithThePath) {
    const fs::path file = folder_ / "bad.json";
    test::writeWholeFile(file, R"({"gimbal_lab_scene": 1, "euler": {"deg": [0, true, 0]}})");
    const auto load = readSceneFile(file.string());
    ASSERT_FALSE(load.ok());
    EXPECT_EQ(load.error(), file.string() + ": euler.deg[1]: expected a finite number in [-1e6, 1e6], got true");
}

TEST_F(SceneFiles, MissingFile) {
    const std::string path = (folder_ / "missing.json").string();
    const auto load = readSceneFile(path);
    ASSERT_FALSE(load.ok());
    EXPECT_EQ(load.error(), path + ": file not found");
}

TEST_F(SceneFiles, FolderIsNotAScene) {
    const auto load = readSceneFile(folder_.string());
    ASSERT_FALSE(load.ok());
    EXPECT_EQ(load.error(), folder_.string() + ": is a folder, not a file");
}

TEST_F(SceneFiles, TenMegabyteFileIsRefusedBeforeParsing) {
    const fs::path file = folder_ / "huge.json";
    const std::string text = R"({"gimbal_lab_scene": 1, "title": ")" + std::string(10u << 20, 'a') + "\"}";
    test::writeWholeFile(file, text);
    const auto load = readSceneFile(file.string());
    ASSERT_FALSE(load.ok());
    EXPECT_EQ(load.error(), file.string() + ": the file is " + std::to_string(text.size()) +
                                " bytes; scene files are limited to 4194304 bytes (4 MiB)");
}

TEST_F(SceneFiles, FileOfExactlyTheCapLoads) {
    const fs::path file = folder_ / "padded.json";
    std::string text = R"({"gimbal_lab_scene": 1})";
    text += std::string(kMaxSceneBytes - text.size(), ' ');
    test::writeWholeFile(file, text);
    const auto load = readSceneFile(file.string());
    EXPECT_TRUE(load.ok()) << load.error();
}

// Devices and FIFOs are refused before a byte is read: /dev/zero would be
// endless, a FIFO with no writer would block open() forever.
TEST_F(SceneFiles, DevicesAndFifosAreRefusedWithoutReading) {
    if (!fs::exists("/dev/zero")) GTEST_SKIP() << "no /dev/zero";
    const auto load = readSceneFile("/dev/zero");
    ASSERT_FALSE(load.ok());
    EXPECT_EQ(load.error(), "/dev/zero: is a character device, not a regular file");
    const fs::path fifo = folder_ / "fifo.json";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    const auto fromFifo = readSceneFile(fifo.string());
    ASSERT_FALSE(fromFifo.ok());
    EXPECT_EQ(fromFifo.error(), fifo.string() + ": is a FIFO (named pipe), not a regular file");
}

TEST_F(SceneFiles, SaveCreatesAFileThatLoadsBack) {
    const fs::path file = folder_ / "new.json";
    const Scene scene = test::nonDefaultScene();
    const auto saved = writeSceneFile(scene, file.string());
    ASSERT_TRUE(saved.ok()) << saved.error();
    EXPECT_EQ(names(), (std::vector<std::string>{"new.json"}));
    EXPECT_EQ(test::readWholeFile(file), sceneToJson(scene));
    const auto load = readSceneFile(file.string());
    ASSERT_TRUE(load.ok()) << load.error();
    test::expectSameScene(load.value().scene, scene);
}

TEST_F(SceneFiles, SaveReplacesAnExistingFileAndKeepsItsPermissions) {
    const fs::path file = folder_ / "scene.json";
    test::writeWholeFile(file, "old contents");
    fs::permissions(file, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    Scene scene;
    scene.title = "replaced";
    const auto saved = writeSceneFile(scene, file.string());
    ASSERT_TRUE(saved.ok()) << saved.error();
    EXPECT_EQ(test::readWholeFile(file), sceneToJson(scene));
    EXPECT_EQ(names(), (std::vector<std::string>{"scene.json"}));
    EXPECT_EQ(fs::status(file).permissions(), fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
}

TEST_F(SceneFiles, SaveWithoutAFolderPartUsesTheCurrentFolder) {
    // The only test that needs the working directory: it is the point.
    const fs::path before = fs::current_path();
    fs::current_path(folder_);
    const auto saved = writeSceneFile(Scene{}, "plain.json");
    fs::current_path(before);
    ASSERT_TRUE(saved.ok()) << saved.error();
    EXPECT_EQ(names(), (std::vector<std::string>{"plain.json"}));
}

TEST_F(SceneFiles, SaveOverAFolderFailsAndLeavesItAlone) {
    const fs::path target = folder_ / "scene.json";
    fs::create_directories(target);
    test::writeWholeFile(target / "inside.txt", "keep me");
    const auto saved = writeSceneFile(Scene{}, target.string());
    ASSERT_FALSE(saved.ok());
    EXPECT_EQ(saved.error(), target.string() + ": not saved: is a folder, not a file; it is not replaced");
    EXPECT_EQ(test::readWholeFile(target / "inside.txt"), "keep me");
    EXPECT_EQ(names(), (std::vector<std::string>{"scene.json"}));
}

TEST_F(SceneFiles, SaveIntoAMissingFolderFails) {
    const fs::path target = folder_ / "no such folder" / "scene.json";
    const auto saved = writeSceneFile(Scene{}, target.string());
    ASSERT_FALSE(saved.ok());
    EXPECT_EQ(saved.error(), target.string() + ": not saved: cannot create a temporary file in " +
                                 (folder_ / "no such folder").string() + ": No such file or directory");
    EXPECT_TRUE(names().empty());
}

// Root may write anywhere, and CI runs as root: then the save runs in a child
// that has given up root for the user nobody (65534), so the test runs
// everywhere instead of skipping where it matters most.
TEST_F(SceneFiles, SaveIntoAReadOnlyFolderFailsAndLeavesTheOldFile) {
    const fs::path file = folder_ / "scene.json";
    test::writeWholeFile(file, "old contents");
    fs::permissions(folder_, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                                 fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
    int pipeFds[2];
    ASSERT_EQ(::pipe(pipeFds), 0);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        ::close(pipeFds[0]);
        if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) ::_exit(3);
        if (::access(folder_.c_str(), W_OK) == 0) ::_exit(4);  // still allowed to write: the test cannot run
        const auto saved = writeSceneFile(Scene{}, file.string());
        const std::string message = saved.ok() ? "saved" : saved.error();
        (void)!::write(pipeFds[1], message.data(), message.size());
        ::_exit(0);
    }
    ::close(pipeFds[1]);
    std::string message;
    char buffer[512];
    for (ssize_t n; (n = ::read(pipeFds[0], buffer, sizeof buffer)) > 0;)
        message.append(buffer, static_cast<std::size_t>(n));
    ::close(pipeFds[0]);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    fs::permissions(folder_, fs::perms::owner_all);
    ASSERT_TRUE(WIFEXITED(status));
    ASSERT_EQ(WEXITSTATUS(status), 0) << (WEXITSTATUS(status) == 3 ? "could not become nobody"
                                                                   : "the folder is still writable");
    EXPECT_EQ(message, file.string() + ": not saved: cannot create a temporary file in " + folder_.string() +
                           ": Permission denied");
    EXPECT_EQ(test::readWholeFile(file), "old contents");
    EXPECT_EQ(names(), (std::vector<std::string>{"scene.json"}));
}

TEST_F(SceneFiles, FailureWhileWritingLeavesTheOldFileAndNoTemporary) {
    // A file-size limit makes write() fail part way, as a full disk would;
    // it binds root too, so this runs everywhere.
    const fs::path file = folder_ / "scene.json";
    test::writeWholeFile(file, "old contents");
    Scene scene;
    scene.caption = std::string(1000, 'c');

    rlimit saved{};
    ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
    rlimit small = saved;
    small.rlim_cur = 100;
    const auto oldHandler = std::signal(SIGXFSZ, SIG_IGN);
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
    const auto result = writeSceneFile(scene, file.string());
    ::setrlimit(RLIMIT_FSIZE, &saved);
    std::signal(SIGXFSZ, oldHandler);

    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.error(), file.string() + ": not saved: writing failed: File too large");
    EXPECT_EQ(test::readWholeFile(file), "old contents");
    EXPECT_EQ(names(), (std::vector<std::string>{"scene.json"}));
}

TEST_F(SceneFiles, SceneThatWouldNotLoadBackIsNotSaved) {
    const fs::path file = folder_ / "scene.json";
    test::writeWholeFile(file, "old contents");
    Scene scene;
    scene.camera.pitchDeg = 95.0;
    auto result = writeSceneFile(scene, file.string());
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.error(), file.string() +
                                  ": not saved: the scene would not load back: camera.pitch_deg: 95.0 is out of "
                                  "range: expected a number in [-89, 89]");
    scene = Scene{};
    scene.eulerDeg.y = std::nan("");
    result = writeSceneFile(scene, file.string());
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.error(), file.string() +
                                  ": not saved: the scene would not load back: euler.deg[1]: expected a finite "
                                  "number in [-1e6, 1e6], got null");
    EXPECT_EQ(test::readWholeFile(file), "old contents");
    EXPECT_EQ(names(), (std::vector<std::string>{"scene.json"}));
}

TEST_F(SceneFiles, SaveNeedsAFileName) {
    const auto saved = writeSceneFile(Scene{}, folder_.string() + "/");
    ASSERT_FALSE(saved.ok());
    EXPECT_EQ(saved.error(), folder_.string() + "/: not saved: does not name a file");
}

TEST_F(SceneFiles, LeftoverTemporaryFilesDoNotBlockASave) {
    const fs::path file = folder_ / "scene.json";
    const std::string leftover = ".scene.json." + std::to_string(::getpid()) + "-0.tmp";
    test::writeWholeFile(folder_ / leftover, "from a crash");
    const auto saved = writeSceneFile(Scene{}, file.string());
    ASSERT_TRUE(saved.ok()) << saved.error();
    EXPECT_EQ(test::readWholeFile(folder_ / leftover), "from a crash");
    EXPECT_EQ(names(), (std::vector<std::string>{leftover, "scene.json"}));
}

// Both programs choose the model to show the same way (modelToShow).
TEST_F(SceneFiles, TheModelShownIsTheChosenOneElseTheScenesOwnElseTheSword) {
    fs::create_directories(folder_ / "models");
    test::writeWholeFile(folder_ / "models" / "duck.glb", "x");
    const std::string scenePath = (folder_ / "duck.json").string();
    Scene scene;
    scene.model = "models/duck.glb";
    const auto own = modelToShow("", scenePath, scene);
    ASSERT_TRUE(own.ok()) << own.error();
    EXPECT_EQ(fs::path(own.value().path), fs::canonical(folder_ / "models" / "duck.glb"));
    // --model wins, wherever it lies: the user's own choice.
    EXPECT_EQ(modelToShow("/elsewhere/sword.glb", scenePath, scene).value().path, "/elsewhere/sword.glb");
    // No model named: the built-in sword.
    const auto none = modelToShow("", scenePath, Scene{});
    EXPECT_FALSE(none.value().isFile());
    EXPECT_EQ(none.value().builtin, BuiltinModel::Sword);
    // A scene's own model may not leave its folder, and the error says whose it is.
    scene.model = "../secret.glb";
    const auto outside = modelToShow("", scenePath, scene);
    ASSERT_FALSE(outside.ok());
    EXPECT_EQ(outside.error().rfind(scenePath + ": model: \"../secret.glb\" ", 0), 0u) << outside.error();
}

// "builtin:NAME" names a built-in model, in a scene and on the command line,
// and never a file; a file of such a name is reached through "./".
TEST_F(SceneFiles, ABuiltinModelsNameIsNotAFile) {
    const std::string scenePath = (folder_ / "aircraft.json").string();
    Scene scene;
    scene.model = "builtin:aircraft";
    EXPECT_EQ(modelToShow("", scenePath, scene).value(), (ModelSource{"", BuiltinModel::Aircraft}));
    EXPECT_EQ(sceneModelPath(scenePath, scene).value(), "") << "no file to read";
    EXPECT_EQ(modelToShow("builtin:sword", scenePath, scene).value(), (ModelSource{"", BuiltinModel::Sword}));
    EXPECT_EQ(modelToShow("builtin:aircraft", scenePath, Scene{}).value(), (ModelSource{"", BuiltinModel::Aircraft}));
    const auto unknown = modelToShow("builtin:zeppelin", scenePath, scene);
    ASSERT_FALSE(unknown.ok());
    EXPECT_EQ(unknown.error(),
              "--model: unknown built-in model \"builtin:zeppelin\" (expected one of \"builtin:sword\", "
              "\"builtin:aircraft\"; a file of that name is \"./builtin:zeppelin\")");
    test::writeWholeFile(folder_ / "builtin:aircraft", "x");
    scene.model = "./builtin:aircraft";
    const auto file = modelToShow("", scenePath, scene);
    ASSERT_TRUE(file.ok()) << file.error();
    EXPECT_EQ(fs::path(file.value().path), fs::canonical(folder_ / "builtin:aircraft"));
    EXPECT_EQ(builtinModelFile(BuiltinModel::Aircraft), "aircraft.glb");
    EXPECT_EQ(sceneModelName({"", BuiltinModel::Aircraft}), "builtin:aircraft");
    EXPECT_EQ(sceneModelName({"", BuiltinModel::Sword}), "") << "the sword is the scene format's default";
}

}  // namespace
}  // namespace gimbal
