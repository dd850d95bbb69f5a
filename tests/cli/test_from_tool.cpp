// test_from_tool.cpp — gimbal-convert's other tools' forms: --from-tool as a
// ROTATION (flags, operands, --batch's "from_tool"), --tools and its JSON and
// text, and the errors, each naming its field. The conventions themselves are
// tested in tests/core (test_conventions*.cpp); here, that a number typed in
// any tool's form converts to every other's and back.
#include "cli/batch.h"
#include "cli/command_line.h"
#include "cli/output.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>

namespace gimbal {
namespace {

Conversion convertArgs(const std::vector<std::string>& args) {
    const auto commandLine = parseCommandLine(args);
    EXPECT_TRUE(commandLine.ok()) << commandLine.error();
    if (!commandLine.ok()) return {};
    const auto conversion = convert(commandLine.value().request);
    EXPECT_TRUE(conversion.ok()) << conversion.error();
    return conversion.ok() ? conversion.value() : Conversion{};
}

std::string errorOf(const std::vector<std::string>& args) {
    const auto commandLine = parseCommandLine(args);
    if (!commandLine.ok()) return "usage: " + commandLine.error();
    const auto conversion = convert(commandLine.value().request);
    return conversion.ok() ? std::string("no error") : conversion.error();
}

std::string numberText(double value) {
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.17g", value);
    return buffer;
}

double quatDistance(const Quat& a, const Quat& b) { return 1.0 - std::abs(glm::dot(a, b)); }

TEST(FromTool, ParsesToolOrderAndNumbers) {
    const auto commandLine = parseCommandLine({"--from-tool", "threejs:ZYX", "0.1", "-0.2", "3e-1", "--tools"});
    ASSERT_TRUE(commandLine.ok()) << commandLine.error();
    const auto& input = std::get<ToolInput>(commandLine.value().request.input);
    EXPECT_EQ(input.tool, "threejs");
    EXPECT_EQ(input.order, "ZYX");
    EXPECT_EQ(input.values, (std::vector<double>{0.1, -0.2, 0.3}));
    EXPECT_TRUE(commandLine.value().request.tools);
    const auto quat = parseCommandLine({"--from-tool", "gltf", "0", "0", "0", "1"});
    ASSERT_TRUE(quat.ok()) << quat.error();
    EXPECT_EQ(std::get<ToolInput>(quat.value().request.input).order, "");
    EXPECT_EQ(std::get<ToolInput>(quat.value().request.input).values.size(), 4u);
}

// The same orientation typed in Unity and Unreal: Unity's yaw (about its up
// axis y, clockwise from above) and Unreal's (about z, also clockwise from
// above) are both −90° about our z for +90; the aerospace heading too.
TEST(FromTool, OneTurnInThreeToolsIsOneRotation) {
    const Quat unity = convertArgs({"--from-tool", "unity", "0", "90", "0"}).quat;
    const Quat unreal = convertArgs({"--from-tool", "unreal", "0", "90", "0"}).quat;
    const Quat aero = convertArgs({"--from-tool", "aerospace", "90", "0", "0"}).quat;
    const Quat ours = convertArgs({"--axis-angle", "0", "0", "1", "-90"}).quat;
    EXPECT_LT(quatDistance(unity, ours), 1e-15);
    EXPECT_LT(quatDistance(unreal, ours), 1e-15);
    EXPECT_LT(quatDistance(aero, ours), 1e-15);
}

// Every form --tools prints, typed back with --from-tool in its own order,
// gives the same rotation: a number in any tool's form converts to all the others.
TEST(FromTool, EveryToolsFormReadsBackThroughTheCommandLine) {
    for (const std::vector<std::string>& input : {std::vector<std::string>{"--euler", "XYZ", "10", "20", "30"},
                                                  {"--euler", "zyx", "-120", "45", "170"},
                                                  {"--quat", "0.5", "0.5", "-0.5", "0.5"}}) {
        std::vector<std::string> args = input;
        args.push_back("--tools");
        const Conversion conversion = convertArgs(args);
        ASSERT_EQ(conversion.tools.size(), 12u);  // 9 write angles, 3 a quaternion
        for (const ToolForm& form : conversion.tools) {
            std::string name = kToolNames.nameOf(form.tool);
            if (!form.variant.empty()) name += ":" + form.variant;
            std::vector<std::string> back = {"--from-tool", name};
            for (const ToolValue& value : form.values) back.push_back(numberText(value.value));
            SCOPED_TRACE(form.code);
            EXPECT_LT(quatDistance(convertArgs(back).quat, conversion.quat), 1e-15);
        }
    }
}

TEST(FromTool, TheTypedToolAnswersInTheTypedOrder) {
    const Conversion conversion = convertArgs({"--from-tool", "blender:ZXY", "0.1", "0.2", "0.3", "--tools"});
    for (const ToolForm& form : conversion.tools) {
        if (form.tool == Tool::Blender) {
            EXPECT_EQ(form.variant, "ZXY");
            EXPECT_NEAR(form.values[0].value, 0.1, 1e-15);
            EXPECT_NEAR(form.values[2].value, 0.3, 1e-15);
        }
        if (form.tool == Tool::ThreeJs) {
            EXPECT_EQ(form.variant, "XYZ");  // its default
        }
    }
}

TEST(FromTool, JsonHasEveryToolsForm) {
    const Conversion conversion = convertArgs({"--from-tool", "unity", "0", "90", "0", "--tools"});
    std::string out;
    appendConversionJson(conversion, out);
    const auto json = nlohmann::json::parse(out);
    ASSERT_TRUE(json.contains("euler"));
    ASSERT_EQ(json["tools"].size(), 12u);
    const auto& unity = json["tools"][1];
    EXPECT_EQ(unity["tool"], "unity");
    EXPECT_EQ(unity["form"], "euler");
    EXPECT_EQ(unity["unit"], "deg");
    EXPECT_EQ(unity["names"], (nlohmann::json{"x", "y", "z"}));
    EXPECT_NEAR(unity["values"][1].get<double>(), 90.0, 1e-12);
    EXPECT_EQ(unity["axes"], "x right, y up, z forward; left-handed");
    const auto& ros = json["tools"][4];
    EXPECT_EQ(ros["tool"], "ros");
    EXPECT_EQ(ros["form"], "quat");
    EXPECT_EQ(ros["names"], (nlohmann::json{"x", "y", "z", "w"}));
    EXPECT_FALSE(json["tools"][0].contains("source"));
    // Without --tools, no "tools" key: the batch answers keep their shape.
    std::string plain;
    appendConversionJson(convertArgs({"--from-tool", "unity", "0", "90", "0"}), plain);
    EXPECT_FALSE(nlohmann::json::parse(plain).contains("tools"));
}

TEST(FromTool, TextNamesEachToolItsNumbersAndItsAxes) {
    const std::string text = formatConversionText(convertArgs({"--from-tool", "unreal", "30", "90", "0", "--tools"}));
    for (const char* part : {"as other tools write it", "Unreal Engine            (Pitch, Yaw, Roll) = (30°, 90°, 0°)",
                             "FRotator(Pitch, Yaw, Roll)", "axes: x forward, y right, z up; left-handed",
                             "glTF 2.0                 (x, y, z, w) = (", "new THREE.Euler(x, y, z, 'XYZ')"})
        EXPECT_NE(text.find(part), std::string::npos) << part << "\n" << text;
}

TEST(FromTool, ErrorsNameTheField) {
    EXPECT_EQ(errorOf({"--from-tool", "unity", "1", "2"}),
              "usage: --from-tool: expected 4 or 5 values (TOOL[:ORDER] N1 N2 N3 [N4]), got 3");
    EXPECT_EQ(errorOf({"--from-tool", "unity", "1", "x", "3"}),
              "usage: from_tool.values[1]: \"x\" is not a decimal number");
    EXPECT_EQ(errorOf({"--from-tool", "maya", "1", "2", "3"})
                  .rfind("from_tool.tool: unknown tool \"maya\"; expected one of \"threejs\"", 0),
              0u);
    EXPECT_EQ(errorOf({"--from-tool", "threejs:XYX", "1", "2", "3"}),
              "from_tool.order: threejs: unknown order \"XYX\"; expected one of XYZ, YXZ, ZXY, ZYX, YZX, XZY");
    EXPECT_EQ(errorOf({"--from-tool", "unity", "1", "2", "3", "4"}),
              "from_tool: unity: expected 3 angles (x, y, z in deg), got 4 numbers");
    EXPECT_EQ(
        errorOf({"--from-tool", "unreal", "0", "2e9", "0"}).rfind("from_tool.values[1]: 2e+09° is beyond ±1e+09°", 0),
        0u);
    EXPECT_EQ(errorOf({"--from-tool", "ros", "0", "0", "0.5", "0.5"}),
              "from_tool.values: norm 0.707107 is not within 0.001 of 1; a rotation quaternion has norm 1");
    EXPECT_EQ(errorOf({"--from-tool", "gltf", "0", "0", "0", "0"}),
              "from_tool.values: (0, 0, 0, 0) has norm 0 and is not a rotation");
}

TEST(FromTool, AsAnOperandAndInBatchLines) {
    const auto compose = parseCommandLine(
        {"compose", "--from-tool", "unity", "0", "90", "0", "then", "--from-tool", "unreal", "0", "x", "0"});
    ASSERT_FALSE(compose.ok());
    EXPECT_EQ(compose.error(), "compose.b.from_tool.values[1]: \"x\" is not a decimal number");

    const auto line = parseBatchRequestJson(
        R"({"from_tool": {"tool": "threejs", "order": "ZYX", "values": [0.1, 0.2, 0.3]}, "tools": true})");
    ASSERT_TRUE(line.ok()) << line.error();
    const auto& request = std::get<ConversionRequest>(line.value());
    EXPECT_TRUE(request.tools);
    EXPECT_EQ(std::get<ToolInput>(request.input).order, "ZYX");
    // The fast scanner leaves these lines to the full parser.
    const auto scanned = parseBatchRequest(R"({"from_tool": {"tool": "gltf", "values": [0, 0, 0, 1]}})");
    ASSERT_TRUE(scanned.ok()) << scanned.error();
    EXPECT_EQ(std::get<ToolInput>(std::get<ConversionRequest>(scanned.value()).input).tool, "gltf");

    const auto bad = [](const char* text) {
        const auto parsed = parseBatchRequestJson(text);
        return parsed.ok() ? std::string("no error") : parsed.error();
    };
    EXPECT_EQ(bad(R"({"from_tool": {"tool": "unity"}})"),
              "from_tool: missing key \"values\"; expected an object with keys \"tool\" and \"values\", and "
              "optionally \"order\"");
    EXPECT_EQ(bad(R"({"from_tool": {"tool": "unity", "values": [1, "2", 3]}})"),
              "from_tool.values[1]: expected a number, got the string \"2\"");
    EXPECT_EQ(bad(R"({"quat": [1, 0, 0, 0], "tools": 1})"), "tools: expected true or false, got number");
    EXPECT_EQ(bad(R"({"apply": {"rotation": {"quat": [1, 0, 0, 0]}, "vector": [1, 0, 0]}, "tools": true})"),
              "tools: only a conversion answers in other tools' forms; apply does not");
}

}  // namespace
}  // namespace gimbal
