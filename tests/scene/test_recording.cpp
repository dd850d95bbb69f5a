// Recordings (recording.h): CSV and BVH read into (time, quaternion)
// samples, checked against explicit products of basic rotations; every
// error as the one line it must be.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "core/basic_rotations.h"
#include "core/conventions.h"
#include "scene/recording.h"

using gimbal::Axis;
using gimbal::degToRad;
using gimbal::parseBvhRecording;
using gimbal::parseCsvRecording;
using gimbal::RecordingOptions;

namespace {

double maxDifference(const glm::dmat3& a, const glm::dmat3& b) {
    double most = 0.0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) most = std::fmax(most, std::abs(a[c][r] - b[c][r]));
    return most;
}

std::string csvError(const std::string& text, const RecordingOptions& options = {}) {
    const auto read = parseCsvRecording(text, "r.csv", options);
    return read.ok() ? "(read)" : read.error();
}

std::string bvhError(const std::string& text, const RecordingOptions& options = {}) {
    const auto read = parseBvhRecording(text, "r.bvh", options);
    return read.ok() ? "(read)" : read.error();
}

// A root with positions and Z, X, Y rotations, a child with X, Y, Z, and a
// grandchild with Y, Z, X; two frames.
constexpr const char* kArm = R"(HIERARCHY
ROOT Shoulder
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT Elbow
  {
    OFFSET 0 -30 0
    CHANNELS 3 Xrotation Yrotation Zrotation
    JOINT Wrist
    {
      OFFSET 0 -25 0
      CHANNELS 3 Yrotation Zrotation Xrotation
      End Site
      {
        OFFSET 0 -8 0
      }
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.04
1 2 3 10 20 30 40 50 60 70 80 90
0 0 0 -15 25 -35 45 -55 65 -75 85 -95
)";

}  // namespace

TEST(RecordingCsv, QuaternionColumnsInAnyOrderAreNormalised) {
    const auto read = parseCsvRecording("time, z, x, w, y\n0, 0, 0, 1, 0\n0.5, 0, 0, 0.7072, 0.7072\n", "r.csv", {});
    ASSERT_TRUE(read.ok()) << read.error();
    const auto& samples = read.value().samples;
    ASSERT_EQ(samples.size(), 2u);
    EXPECT_DOUBLE_EQ(samples[1].timeS, 0.5);
    EXPECT_NEAR(samples[1].q.w, std::sqrt(0.5), 1e-12);
    EXPECT_NEAR(samples[1].q.y, std::sqrt(0.5), 1e-12);
    EXPECT_NEAR(gimbal::norm(samples[1].q), 1.0, 1e-15);
}

TEST(RecordingCsv, Q0ToQ3AreWFirstUnlessToldXyzw) {
    const std::string text = "t,q0,q1,q2,q3\n0,0.6,0.8,0,0\n";
    const auto wxyz = parseCsvRecording(text, "r.csv", {});
    ASSERT_TRUE(wxyz.ok()) << wxyz.error();
    EXPECT_DOUBLE_EQ(wxyz.value().samples[0].q.w, 0.6);
    RecordingOptions xyzw;
    xyzw.quatOrder = gimbal::QuatOrder::Xyzw;
    const auto read = parseCsvRecording(text, "r.csv", xyzw);
    ASSERT_TRUE(read.ok()) << read.error();
    EXPECT_DOUBLE_EQ(read.value().samples[0].q.x, 0.6);
    EXPECT_DOUBLE_EQ(read.value().samples[0].q.y, 0.8);
    EXPECT_DOUBLE_EQ(read.value().samples[0].q.w, 0.0);
}

TEST(RecordingCsv, EulerColumnsNamedByTheirConventionOrByOptions) {
    // ZYX_deg (10, 20, 30) is Rz(10°)·Ry(20°)·Rx(30°).
    const glm::dmat3 expected = gimbal::rotZ(degToRad(10)) * gimbal::rotY(degToRad(20)) * gimbal::rotX(degToRad(30));
    const auto named =
        parseCsvRecording("# a comment\nt,ZYX_deg_1,ZYX_deg_2,ZYX_deg_3,extra\n0,10,20,30,hello\n\n", "r.csv", {});
    ASSERT_TRUE(named.ok()) << named.error();
    EXPECT_LT(maxDifference(gimbal::quatToMatrix(named.value().samples[0].q), expected), 1e-12);
    RecordingOptions options;
    options.eulerSeq = gimbal::EulerSeq::parse("ZYX");
    options.eulerUnit = gimbal::AngleUnit::Rad;
    const auto byOption =
        parseCsvRecording("t,a1,a2,a3\r\n0," + std::to_string(degToRad(10)) + "," + std::to_string(degToRad(20)) + "," +
                              std::to_string(degToRad(30)) + "\r\n",
                          "r.csv", options);
    ASSERT_TRUE(byOption.ok()) << byOption.error();
    EXPECT_LT(maxDifference(gimbal::quatToMatrix(byOption.value().samples[0].q), expected), 1e-6);
    // Extrinsic: xyz (30, 20, 10) is the same rotation.
    const auto extrinsic = parseCsvRecording("t,xyz_deg_1,xyz_deg_2,xyz_deg_3\n0,30,20,10\n", "r.csv", {});
    ASSERT_TRUE(extrinsic.ok()) << extrinsic.error();
    EXPECT_LT(maxDifference(gimbal::quatToMatrix(extrinsic.value().samples[0].q), expected), 1e-12);
}

TEST(RecordingCsv, ErrorsNameFileLineAndColumn) {
    EXPECT_EQ(csvError("t,w,x,y,z\n0,1,0,0,0\n1,1,0,abc,0\n"),
              "r.csv:3:7: column \"y\": \"abc\" is not a decimal number");
    EXPECT_EQ(csvError("t,w,x,y,z\n0,1,0,nan,0\n"), "r.csv:2:7: column \"y\": \"nan\" is not a decimal number");
    EXPECT_EQ(csvError("t,w,x,y\n0,1,0,0\n"), "r.csv:1:8: column \"z\" is missing");
    EXPECT_EQ(csvError("t,w,x,y,z\n0,1,0,0,0\n1,0,0,0,0\n"), "r.csv:3:3: the quaternion is zero, not a rotation");
    EXPECT_EQ(csvError("t,w,x,y,z\n0,1.01,0,0,0\n"), "r.csv:2:3: the quaternion's norm is 1.01, not within 0.001 of 1");
    EXPECT_EQ(csvError("t,w,x,y,z\n1,1,0,0,0\n0.5,1,0,0,0\n"), "r.csv:3:1: time goes backwards: 0.5 s after 1 s");
    EXPECT_EQ(csvError("w,x,y,z\n1,0,0,0\n"), "r.csv:1:1: no time column: name one \"t\" or \"time\" (seconds)");
    EXPECT_EQ(csvError("t,w,x,y,z\n0,1,0,0\n"), "r.csv:2:8: 4 fields, the header has 5");
    EXPECT_EQ(csvError("t,w,x,y,z\n0,1,0,0,0\n\n1,1,0,0,0\n"), "r.csv:3:1: an empty line before the end of the table");
    EXPECT_EQ(csvError("t,a1,a2,a3\n0,1,2,3\n"),
              "r.csv:1:11: columns a1, a2, a3 need their convention: --euler SEQ --unit deg|rad (or name them like "
              "ZYX_deg_1, ZYX_deg_2, ZYX_deg_3)");
    EXPECT_EQ(csvError("t,w,x,y,z,XYZ_deg_1,XYZ_deg_2,XYZ_deg_3\n"),
              "r.csv:1:40: more than one orientation: give one quaternion (w,x,y,z / qw,qx,qy,qz / q0..q3) or one set "
              "of Euler angles (SEQ_UNIT_1..3 / a1,a2,a3)");
    EXPECT_EQ(csvError("t,XYZ_deg_1,XYZ_deg_2,XYZ_deg_3\n0,1e7,0,0\n"),
              "r.csv:2:3: column \"XYZ_deg_1\": 1e+07 is outside [-1e6, 1e6] degrees");
    EXPECT_EQ(csvError("t,zyx_rad_1,zyx_rad_3\n0,1,2\n"), "r.csv:1:22: column zyx_rad_2 is missing");
    EXPECT_EQ(csvError("t,XYZ_rad_1,XYZ_rad_2,XYZ_rad_3\n0,0,0,1e5\n"),
              "r.csv:2:7: column \"XYZ_rad_3\": 100000 rad (5.72958e+06 degrees) is outside [-1e6, 1e6] degrees");
    EXPECT_EQ(csvError(std::string("t,w,x,y,z\n0,1,0,0\0,0\n", 20)), "r.csv:2:8: a NUL byte");
    std::string wide = "t,w,x,y,z";
    for (int n = 0; n < 300; ++n) wide += ",c" + std::to_string(n);
    // At the 257th field, c251.
    EXPECT_EQ(csvError(wide + "\n"), "r.csv:1:1156: more than 256 columns");
    EXPECT_EQ(csvError("t,w,x,y,z\n"), "r.csv:1:1: no rows after the header");
    EXPECT_EQ(csvError(""), "r.csv:1:1: no header row (the file holds no table)");
    EXPECT_EQ(csvError("t,w,x,y,t\n"), "r.csv:1:9: column \"t\" named twice (columns 1 and 5)");
}

TEST(RecordingCsv, RowsPastTheLimitAreAnError) {
    RecordingOptions options;
    options.maxSamples = 3;
    const std::string rows = "t,w,x,y,z\n0,1,0,0,0\n1,1,0,0,0\n2,1,0,0,0\n";
    EXPECT_EQ(csvError(rows, options), "(read)");
    EXPECT_EQ(csvError(rows + "3,1,0,0,0\n", options),
              "r.csv:5:1: more than 3 rows; recordings are limited to 3 samples");
    EXPECT_EQ(gimbal::kMaxRecordingSamples, RecordingOptions().maxSamples);
}

TEST(RecordingBvh, AxisMappingIsGltfs) {
    EXPECT_EQ(gimbal::kBvhFromOurs, gimbal::toolConvention(gimbal::Tool::Gltf).fromOurs);
    EXPECT_DOUBLE_EQ(glm::determinant(gimbal::kBvhFromOurs), 1.0);
    // Our up (z) is BVH's y; our forward (x) is BVH's z.
    EXPECT_EQ(gimbal::kBvhFromOurs * glm::dvec3(0, 0, 1), glm::dvec3(0, 1, 0));
    EXPECT_EQ(gimbal::kBvhFromOurs * glm::dvec3(1, 0, 0), glm::dvec3(0, 0, 1));
}

TEST(RecordingBvh, EachJointIsItsChainOfChannelProductsInOurAxes) {
    const auto r = [](Axis axis, double deg) { return gimbal::rotAbout(axis, degToRad(deg)); };
    const glm::dmat3 m = gimbal::kBvhFromOurs;
    // Frame 2's values, each joint in its own channel order.
    const glm::dmat3 shoulder = r(Axis::Z, -15) * r(Axis::X, 25) * r(Axis::Y, -35);
    const glm::dmat3 elbow = r(Axis::X, 45) * r(Axis::Y, -55) * r(Axis::Z, 65);
    const glm::dmat3 wrist = r(Axis::Y, -75) * r(Axis::Z, 85) * r(Axis::X, -95);
    const struct {
        const char* joint;
        glm::dmat3 bvh;
    } cases[] = {{"", shoulder}, {"Elbow", shoulder * elbow}, {"Wrist", shoulder * elbow * wrist}};
    for (const auto& c : cases) {
        RecordingOptions options;
        options.joint = c.joint;
        const auto read = parseBvhRecording(kArm, "arm.bvh", options);
        ASSERT_TRUE(read.ok()) << read.error();
        const auto& recording = read.value();
        ASSERT_EQ(recording.samples.size(), 2u);
        EXPECT_EQ(recording.joint, *c.joint ? c.joint : "Shoulder");
        EXPECT_EQ(recording.joints, (std::vector<std::string>{"Shoulder", "Elbow", "Wrist"}));
        EXPECT_DOUBLE_EQ(recording.samples[1].timeS, 0.04);
        EXPECT_LT(maxDifference(gimbal::quatToMatrix(recording.samples[1].q), glm::transpose(m) * c.bvh * m), 1e-12)
            << c.joint;
    }
}

TEST(RecordingBvh, ErrorsNameTheLineOrTheJointAndFrame) {
    std::string arm = kArm;
    const auto edited = [&arm](const std::string& from, const std::string& to) {
        std::string copy = arm;
        copy.replace(copy.find(from), from.size(), to);
        return copy;
    };
    EXPECT_EQ(bvhError(edited("Yrotation Zrotation Xrotation", "Yrotation Wrotation Xrotation")),
              "r.bvh:13:28: unknown channel \"Wrotation\"; expected Xposition, Yposition, Zposition, Xrotation, "
              "Yrotation or Zrotation");
    RecordingOptions hand;
    hand.joint = "Hand";
    EXPECT_EQ(bvhError(kArm, hand),
              "r.bvh: joint \"Hand\" is not in the hierarchy; its joints are Shoulder, Elbow, Wrist");
    EXPECT_EQ(bvhError(edited("Frames: 2", "Frames: 3")),
              "r.bvh: joint Shoulder, frame 3: the MOTION section ends here (no Xposition); Frames: says 3");
    EXPECT_EQ(bvhError(edited("Frames: 2", "Frames: 99999999999")),
              "r.bvh:22:9: Frames: \"99999999999\" is more than the limit of 10000000 frames");
    RecordingOptions oneFrame;
    oneFrame.maxSamples = 1;
    EXPECT_EQ(bvhError(kArm, oneFrame), "r.bvh:22:9: Frames: \"2\" is more than the limit of 1 frames");
    EXPECT_EQ(bvhError(edited("-55 65", "-55 x65")),
              "r.bvh:25:25: joint Elbow, frame 2, Zrotation: \"x65\" is not a decimal number");
    EXPECT_EQ(bvhError(edited("Frame Time: 0.04", "Frame Time: 0")),
              "r.bvh:23:13: Frame Time: \"0\" is not a positive number of seconds up to 86400");
    EXPECT_EQ(bvhError(edited("Frame Time: 0.04", "Frame Time: 1e308")),
              "r.bvh:23:13: Frame Time: \"1e308\" is not a positive number of seconds up to 86400");
    EXPECT_EQ(bvhError(arm + "7\n"), "r.bvh:26:1: a value after the last frame: Frames: says 2");
    EXPECT_EQ(bvhError("HIERARCHY\nROOT A\n{\n"), "r.bvh:4:1: expected OFFSET, got the end of the file");
    EXPECT_EQ(bvhError(""), "r.bvh:1:1: expected HIERARCHY, got the end of the file");
}

TEST(RecordingBvh, DeepNestingIsAnErrorNotAStackOverflow) {
    std::string text = "HIERARCHY\nROOT j0\n{\nOFFSET 0 0 0\nCHANNELS 0\n";
    for (int n = 1; n < 2000; ++n) text += "JOINT j" + std::to_string(n) + " { OFFSET 0 0 0 CHANNELS 0\n";
    const auto read = parseBvhRecording(text, "r.bvh", {});
    ASSERT_FALSE(read.ok());
    EXPECT_EQ(read.error(), "r.bvh:261:7: joints nested deeper than 256 levels");
}

TEST(RecordingFiles, TheExtensionChoosesTheReader) {
    const auto read = gimbal::readRecordingFile("motion.txt", {});
    ASSERT_FALSE(read.ok());
    EXPECT_EQ(read.error(), "motion.txt: not a recording: expected a .csv or .bvh file");
}

TEST(RecordingFiles, EverySampleRecordingLoads) {
    const struct {
        const char* name;
        std::size_t samples;
        double endS;
    } samples[] = {
        {"aircraft_loop.csv", 601, 12.0}, {"spinning_top.csv", 1001, 10.0}, {"arm.bvh", 120, 119 * 0.033333}};
    for (const auto& sample : samples) {
        for (const char* joint : {"", "Wrist"}) {
            RecordingOptions options;
            const bool bvh = std::string(sample.name) == "arm.bvh";
            if (bvh) options.joint = joint;
            const auto read =
                gimbal::readRecordingFile(std::string(GIMBAL_RECORDINGS_DIR) + "/" + sample.name, options);
            ASSERT_TRUE(read.ok()) << read.error();
            EXPECT_EQ(read.value().samples.size(), sample.samples) << sample.name;
            EXPECT_DOUBLE_EQ(read.value().samples.back().timeS, sample.endS) << sample.name;
            if (!bvh) break;
        }
    }
}
