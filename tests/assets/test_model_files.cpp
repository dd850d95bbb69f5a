// test_model_files.cpp — URI rules, and confinement to the model's folder on
// disk: "..", symlinks out of the folder, shell syntax, the working directory.
#include "assets/model_files.h"

#include "gltf_builder.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace gimbal {
namespace {

using namespace test;
namespace fs = std::filesystem;

std::string resolved(const std::string& uri) {
    std::string rel;
    const std::string problem = detail::resolveRelativeUri(uri, rel);
    return problem.empty() ? rel : "error: " + problem;
}

TEST(ModelFilesUri, DecodesAndNormalises) {
    EXPECT_EQ(resolved("my%20buffer.bin"), "my buffer.bin");
    EXPECT_EQ(resolved("my buffer.bin"), "my buffer.bin");
    EXPECT_EQ(resolved("a+b.bin"), "a+b.bin");  // RFC 3986: '+' is not a space
    EXPECT_EQ(resolved("./a//b/./c.bin"), "a/b/c.bin");
    EXPECT_EQ(resolved("%C3%A9t%C3%A9.bin"), "\xC3\xA9t\xC3\xA9.bin");
}

TEST(ModelFilesUri, Refuses) {
    EXPECT_EQ(resolved(""), "error: is empty");
    EXPECT_EQ(resolved("./"), "error: names no file");
    EXPECT_EQ(resolved("a/../b.bin"), "error: leaves the model's folder");
    EXPECT_EQ(resolved("%2E%2E/b.bin"), "error: leaves the model's folder");
    EXPECT_EQ(resolved("//server/share/b.bin"), "error: is an absolute path");
    EXPECT_EQ(resolved("http://example.com/b.bin"),
              "error: has the URI scheme \"http:\"; only relative paths and data: URIs are allowed");
}

// A model at ROOT/model/sword.gltf whose buffer 0 has the given URI; ROOT
// holds secret.bin, exactly what a loader that follows ".." would find.
class DiskModel : public ::testing::Test {
protected:
    void SetUp() override {
        root_ = freshTempDir(::testing::UnitTest::GetInstance()->current_test_info()->name());
        document_ = triangle();
        writeFile(root_ + "/secret.bin", document_.bin);
        fs::create_directories(root_ + "/model");
    }
    void TearDown() override { fs::remove_all(root_); }

    std::string modelWithUri(const std::string& uri) {
        json doc = document_.doc;
        doc["buffers"][0]["uri"] = uri;
        const std::string path = root_ + "/model/sword.gltf";
        writeFile(path, bytesOf(doc.dump()));
        return path;
    }
    std::string errorFor(const std::string& uri) {
        const std::string path = modelWithUri(uri);
        const Result<Model> result = loadModel(path);
        EXPECT_FALSE(result.ok()) << uri << " was read";
        return result.ok() ? std::string() : result.error().substr(path.size());
    }

    std::string root_;
    Document document_;
};

TEST_F(DiskModel, ExternalBufferNextToTheModelLoads) {
    writeFile(root_ + "/model/sub dir/data+1.bin", document_.bin);
    const Result<Model> result = loadModel(modelWithUri("sub%20dir/data+1.bin"));
    ASSERT_TRUE(result.ok()) << result.error();
    EXPECT_EQ(result.value().triangleCount(), 1u);
}

TEST_F(DiskModel, DotDotIsRefusedEvenWhenTheFileExists) {
    // tinygltf 2.7.0 alone reads ROOT/secret.bin here.
    EXPECT_EQ(errorFor("../secret.bin"), ": buffer 0: uri \"../secret.bin\" leaves the model's folder");
    EXPECT_EQ(errorFor("%2e%2e%2fsecret.bin"), ": buffer 0: uri \"%2e%2e%2fsecret.bin\" leaves the model's folder");
    EXPECT_EQ(errorFor(root_ + "/secret.bin"), ": buffer 0: uri \"" + root_ + "/secret.bin\" is an absolute path");
}

TEST_F(DiskModel, SymlinkOutOfTheFolderIsRefused) {
    fs::create_symlink(root_ + "/secret.bin", root_ + "/model/link.bin");
    EXPECT_EQ(errorFor("link.bin"), ": buffer 0: uri \"link.bin\" leaves the model's folder");
    fs::create_directory_symlink(root_, root_ + "/model/up");
    EXPECT_EQ(errorFor("up/secret.bin"), ": buffer 0: uri \"up/secret.bin\" leaves the model's folder");
}

TEST_F(DiskModel, ShellSyntaxIsNeverRun) {
    for (const std::string name : {"$(touch pwned).bin", "`touch pwned`.bin", "x;touch pwned;.bin"}) {
        EXPECT_EQ(errorFor(name), ": buffer 0: uri \"" + name + "\": file not found");
    }
    EXPECT_FALSE(fs::exists(root_ + "/model/pwned"));
    EXPECT_FALSE(fs::exists(root_ + "/pwned"));
    EXPECT_FALSE(fs::exists("pwned"));
}

TEST_F(DiskModel, WorkingDirectoryIsNotSearched) {
    // tinygltf 2.7.0 alone looks for "./NAME" after the model's folder.
    writeFile(root_ + "/incwd.bin", document_.bin);
    const fs::path before = fs::current_path();
    fs::current_path(root_);
    const std::string message = errorFor("incwd.bin");
    fs::current_path(before);
    EXPECT_EQ(message, ": buffer 0: uri \"incwd.bin\": file not found");
}

TEST_F(DiskModel, DirectoryIsNotAFile) {
    fs::create_directories(root_ + "/model/folder.bin");
    EXPECT_EQ(errorFor("folder.bin"), ": buffer 0: uri \"folder.bin\" is not a regular file");
}

TEST_F(DiskModel, ModelFileProblems) {
    EXPECT_EQ(loadModel(root_ + "/nothing.glb").error(), root_ + "/nothing.glb: file not found");
    EXPECT_EQ(loadModel(root_ + "/model").error(), root_ + "/model: is a folder, not a file");
    writeFile(root_ + "/empty.glb", {});
    EXPECT_EQ(loadModel(root_ + "/empty.glb").error(), root_ + "/empty.glb: the file is empty");
    LoadLimits limits;
    limits.maxFileBytes = 10;
    EXPECT_EQ(loadModel(root_ + "/secret.bin", limits).error(),
              root_ + "/secret.bin: file is 80 bytes, over the limit of 10 bytes");
}

}  // namespace
}  // namespace gimbal
