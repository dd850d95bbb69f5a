// test_conventions_reference.cpp — the three.js and scipy forms of
// core/conventions.h against those libraries' own numbers, committed in
// tests/data/conventions: threejs_reference.jsonl (written by three.js itself,
// tools/threejs/make-reference.mjs; ctest's
// core.threejs_reference_regenerates checks the file is what three
// writes) and scipy_reference.jsonl (make_scipy_reference.py; CI has no
// scipy). Both are in the library's own axes: three's numbers are mapped
// with fromToolAxes/toToolAxes, whose axis mapping test_conventions.cpp
// checks.
#include "core/conventions.h"

#include <nlohmann/json.hpp>

#include <fstream>

#include "test_support.h"

namespace {

using gimbal::Quat;
using gimbal::Tool;
using gimbal::ToolForm;
using gimbal_test::rotationDistance;
using Json = nlohmann::json;

std::vector<Json> readLines(const std::string& name) {
    const std::string path = std::string(GIMBAL_CONVENTIONS_DATA) + "/" + name;
    std::ifstream in(path);
    EXPECT_TRUE(in.good()) << path << " cannot be read";
    std::vector<Json> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(Json::parse(line));
    return lines;
}

Quat fromXyzw(const Json& xyzw) {
    return Quat(xyzw[3].get<double>(), xyzw[0].get<double>(), xyzw[1].get<double>(), xyzw[2].get<double>());
}

ToolForm eulerForm(Tool tool, const Quat& q, const std::string& variant) {
    for (const ToolForm& form : gimbal::toToolForms(tool, q, variant))
        if (!form.quaternion) return form;
    ADD_FAILURE() << "no Euler form";
    return {};
}

// Angles agree to round-off away from their ends; at ±π the same angle may
// come out as +π or −π, so compare them as angles.
double angleDifference(double a, double b) { return std::abs(gimbal::wrapAngleRad(a - b)); }

TEST(ConventionsThreeJs, MatchesThreeJsEulerAndQuaternion) {
    const auto lines = readLines("threejs_reference.jsonl");
    ASSERT_GE(lines.size(), 400u);
    int lockCases = 0;
    double worstAngle = 0.0, worstRotation = 0.0;
    for (const Json& line : lines) {
        SCOPED_TRACE(line["case"].get<std::string>());
        const std::string order = line["order"];
        const std::string kind = line["kind"];
        const Json& threeAngles = line["angles_rad"];
        // three's quaternion, in three's axes, as a rotation in ours.
        const Quat qThree = fromXyzw(line["quat_xyzw"]);
        const Quat ours = gimbal::fromToolAxes(Tool::ThreeJs, qThree);
        if (kind == "from_euler") {
            const auto read = gimbal::fromTool(Tool::ThreeJs, order, threeAngles.get<std::vector<double>>());
            ASSERT_TRUE(read.ok()) << read.error();
            EXPECT_LT(rotationDistance(read.value(), ours), 1e-15);
            worstRotation = std::max(worstRotation, rotationDistance(read.value(), ours));
            // Matrix4.makeRotationFromEuler: the same matrix, rows.
            const glm::dmat3 m = gimbal::quatToMatrix(gimbal::toToolAxes(Tool::ThreeJs, read.value()));
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 3; ++c) EXPECT_NEAR(m[c][r], line["matrix"][r][c].get<double>(), 1e-15);
            continue;
        }
        const ToolForm form = eulerForm(Tool::ThreeJs, ours, order);
        EXPECT_EQ(form.variant, order);
        for (std::size_t k = 0; k < 3; ++k) {
            // Off the lock three's angles and ours are the same to round-off;
            // in three's lock band both set the third angle to exactly 0.
            const double difference = angleDifference(form.values[k].value, threeAngles[k].get<double>());
            EXPECT_LT(difference, 1e-12) << form.values[k].name << " = " << form.values[k].value << ", three.js "
                                         << threeAngles[k];
            worstAngle = std::max(worstAngle, difference);
        }
        if (form.gimbalLock) ++lockCases;
    }
    std::printf("[ three.js ] worst angle difference %.3g rad, worst rotation from its Euler %.3g rad\n", worstAngle,
                worstRotation);
    // The near-lock cases 1e-4, 1e-6 and 0 rad from it fall in three's band.
    EXPECT_EQ(lockCases, 6 * 2 * 3);
}

TEST(ConventionsScipy, MatchesScipyAsEulerFromEulerAndAsQuat) {
    const auto lines = readLines("scipy_reference.jsonl");
    ASSERT_GE(lines.size(), 1000u);
    double worstAngle = 0.0, worstAtLock = 0.0;
    for (const Json& line : lines) {
        SCOPED_TRACE(line["case"].get<std::string>());
        const std::string seq = line["seq"];
        const std::string kind = line["kind"];
        const Json& scipyAngles = line["angles_rad"];
        const auto fromQuat = gimbal::fromTool(Tool::Scipy, "", line["quat_xyzw"].get<std::vector<double>>());
        ASSERT_TRUE(fromQuat.ok()) << fromQuat.error();
        if (kind == "from_euler") {
            const auto read = gimbal::fromTool(Tool::Scipy, seq, scipyAngles.get<std::vector<double>>());
            ASSERT_TRUE(read.ok()) << read.error();
            EXPECT_LT(rotationDistance(read.value(), fromQuat.value()), 1e-15);
            // as_quat, written (x, y, z, w): the same up to sign (scipy 1.10 does not make w ≥ 0).
            const auto forms = gimbal::toToolForms(Tool::Scipy, read.value(), seq);
            ASSERT_EQ(forms.size(), 2u);
            ASSERT_TRUE(forms[1].quaternion);
            const double sign = line["quat_xyzw"][3].get<double>() < 0 ? -1.0 : 1.0;
            for (std::size_t n = 0; n < 4; ++n)
                EXPECT_NEAR(forms[1].values[n].value, sign * line["quat_xyzw"][n].get<double>(), 1e-15);
            continue;
        }
        const ToolForm form = eulerForm(Tool::Scipy, fromQuat.value(), seq);
        const bool scipyLock = line["gimbal_lock"];
        // scipy reports the lock within about 1e-7 rad of it, we within 4e-9
        // (euler.h): in between, scipy's angles move the rotation by up to
        // 1e-7 while ours stay exact, so those compare as rotations. Where
        // both lock, both set the third angle to 0 and the angles agree.
        if (scipyLock != form.gimbalLock) {
            const auto scipyRotation = gimbal::fromTool(Tool::Scipy, seq, scipyAngles.get<std::vector<double>>());
            EXPECT_LT(rotationDistance(scipyRotation.value(), fromQuat.value()), 1e-6);
            continue;
        }
        // At the lock scipy 1.10 takes the middle angle from acos of a matrix
        // entry, which keeps only half the digits there (√(2·2.2e-16) ≈ 2e-8
        // rad); ours is snapped to the lock exactly.
        const double tolerance = scipyLock ? 1e-7 : 1e-9;
        for (std::size_t k = 0; k < 3; ++k) {
            const double difference = angleDifference(form.values[k].value, scipyAngles[k].get<double>());
            EXPECT_LT(difference, tolerance)
                << form.values[k].name << " = " << form.values[k].value << ", scipy " << scipyAngles[k];
            (scipyLock ? worstAtLock : worstAngle) = std::max(scipyLock ? worstAtLock : worstAngle, difference);
        }
    }
    std::printf("[ scipy ] worst angle difference %.3g rad off the lock, %.3g rad at it\n", worstAngle, worstAtLock);
}

}  // namespace
