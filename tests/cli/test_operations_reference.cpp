// test_operations_reference.cpp — gimbal-convert's compose, apply and interp
// against scipy's Rotation, through the --batch line format: every line of
// tests/data/operations/reference.jsonl is an input line and the values
// scipy 1.10.1 gives for it (the file's generator, make_reference.py next to
// it, says how each was computed; CI has no scipy, so the values are
// committed). The file is found through GIMBAL_OPERATIONS_REFERENCE, never
// the working directory.
#include "cli/batch.h"

#include "core/euler.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

namespace gimbal {
namespace {

using Json = nlohmann::json;

// scipy and we compute the same doubles by different roads: a few ulps.
constexpr double kTolerance = 1e-12;
// Euler angles in degrees, and rotation vectors, go through atan2 and the
// angle's scale; away from the lock they agree to about 1e-13.
constexpr double kAngleToleranceDeg = 1e-9;

struct ReferenceCase {
    std::string name;
    Json input;
    Json scipy;
};

std::vector<ReferenceCase> readReference() {
    std::ifstream file(GIMBAL_OPERATIONS_REFERENCE);
    EXPECT_TRUE(file) << "cannot open " << GIMBAL_OPERATIONS_REFERENCE;
    std::vector<ReferenceCase> cases;
    for (std::string line; std::getline(file, line);) {
        const Json entry = Json::parse(line);
        cases.push_back({entry.at("case").get<std::string>(), entry.at("input"), entry.at("scipy")});
    }
    return cases;
}

// The cases whose input holds `operation`.
std::vector<ReferenceCase> casesOf(const char* operation) {
    static const std::vector<ReferenceCase> all = readReference();
    std::vector<ReferenceCase> chosen;
    for (const ReferenceCase& c : all)
        if (c.input.contains(operation)) chosen.push_back(c);
    return chosen;
}

Json answerOf(const ReferenceCase& c) {
    std::string out;
    EXPECT_TRUE(convertBatchLine(c.input.dump(), 1, out)) << c.name << ": " << out;
    return Json::parse(out);
}

// Every number of two JSON arrays (nested or not) within tolerance.
void expectNumbersNear(const Json& actual, const Json& expected, double tolerance, const std::string& what) {
    ASSERT_EQ(actual.is_array(), expected.is_array()) << what;
    if (!expected.is_array()) {
        EXPECT_NEAR(actual.get<double>(), expected.get<double>(), tolerance) << what;
        return;
    }
    ASSERT_EQ(actual.size(), expected.size()) << what;
    for (std::size_t n = 0; n < expected.size(); ++n)
        expectNumbersNear(actual[n], expected[n], tolerance, what + "[" + std::to_string(n) + "]");
}

Quat quatOf(const Json& wxyz) {
    return Quat(wxyz[0].get<double>(), wxyz[1].get<double>(), wxyz[2].get<double>(), wxyz[3].get<double>());
}

void expectConversionMatches(const Json& ours, const Json& scipy, const std::string& what) {
    expectNumbersNear(ours["quat"], scipy["quat"], kTolerance, what + ".quat");
    expectNumbersNear(ours["matrix"], scipy["matrix"], kTolerance, what + ".matrix");
    expectNumbersNear(ours["rotvec"], scipy["rotvec"], kTolerance, what + ".rotvec");
    const Json& euler = ours["euler"];
    ASSERT_EQ(euler["seq"], scipy["euler"]["seq"]) << what;
    EXPECT_EQ(euler["gimbal_lock"], scipy["euler"]["gimbal_lock"]) << what;
    // At the lock the angles are not unique; as a rotation they must still be it.
    if (!scipy["euler"]["gimbal_lock"].get<bool>())
        expectNumbersNear(euler["deg"], scipy["euler"]["deg"], kAngleToleranceDeg, what + ".euler.deg");
    const auto seq = EulerSeq::parse(euler["seq"].get<std::string>());
    ASSERT_TRUE(seq);
    const Json& deg = euler["deg"];
    const glm::dvec3 anglesRad(degToRad(deg[0].get<double>()), degToRad(deg[1].get<double>()),
                               degToRad(deg[2].get<double>()));
    EXPECT_LT(angleBetween(eulerToQuat(*seq, anglesRad), quatOf(scipy["quat"])), kTolerance) << what << ".euler";
}

TEST(OperationsReference, TheFileHoldsEveryOperation) {
    EXPECT_GE(casesOf("compose").size(), 20u);
    EXPECT_GE(casesOf("apply").size(), 20u);
    EXPECT_GE(casesOf("interp").size(), 20u);
}

TEST(OperationsReference, ComposeBothOrdersMatchScipy) {
    for (const ReferenceCase& c : casesOf("compose")) {
        const Json answer = answerOf(c);
        expectConversionMatches(answer["a_then_b"], c.scipy["a_then_b"], c.name + ": a_then_b");
        expectConversionMatches(answer["b_then_a"], c.scipy["b_then_a"], c.name + ": b_then_a");
        EXPECT_NEAR(answer["angle_between_deg"].get<double>(), c.scipy["angle_between_deg"].get<double>(),
                    kAngleToleranceDeg)
            << c.name;
    }
}

TEST(OperationsReference, ApplyMatchesScipyByMatrixAndBySandwich) {
    for (const ReferenceCase& c : casesOf("apply")) {
        const Json answer = answerOf(c);
        const Json& rotated = c.scipy["rotated"];
        double length = 0.0;
        for (const Json& component : rotated) length = std::hypot(length, component.get<double>());
        const double tolerance = kTolerance * std::fmax(1.0, length);
        expectNumbersNear(answer["matrix_times_vector"], rotated, tolerance, c.name + ": R·v");
        const Json& sandwich = answer["sandwich"];
        EXPECT_NEAR(sandwich[0].get<double>(), 0.0, tolerance) << c.name << ": the sandwich's w";
        expectNumbersNear(Json::array({sandwich[1], sandwich[2], sandwich[3]}), rotated, tolerance,
                          c.name + ": sandwich");
        EXPECT_LE(answer["largest_difference"].get<double>(), tolerance) << c.name;
    }
}

TEST(OperationsReference, InterpMatchesScipysSlerpOnEitherArc) {
    int negated = 0;
    int longWays = 0;
    for (const ReferenceCase& c : casesOf("interp")) {
        const Json answer = answerOf(c);
        const Json& scipy = c.scipy;
        EXPECT_NEAR(answer["dot"].get<double>(), scipy["dot"].get<double>(), kTolerance) << c.name;
        EXPECT_EQ(answer["negated"], scipy["negated"]) << c.name;
        negated += scipy["negated"].get<bool>() ? 1 : 0;
        longWays += scipy["arc_deg"]["path"].get<double>() > 180.0 ? 1 : 0;
        for (const char* arc : {"shorter", "longer", "path"})
            EXPECT_NEAR(answer["arc_deg"][arc].get<double>(), scipy["arc_deg"][arc].get<double>(), kAngleToleranceDeg)
                << c.name << ": arc_deg." << arc;
        expectNumbersNear(answer["lerp"]["quat"], scipy["lerp"]["quat"], kTolerance, c.name + ": lerp");
        EXPECT_NEAR(answer["lerp"]["norm"].get<double>(), scipy["lerp"]["norm"].get<double>(), kTolerance) << c.name;
        expectNumbersNear(answer["nlerp"]["quat"], scipy["nlerp"]["quat"], kTolerance, c.name + ": nlerp");
        EXPECT_NEAR(answer["nlerp"]["turned_deg"].get<double>(), scipy["nlerp"]["turned_deg"].get<double>(),
                    kAngleToleranceDeg)
            << c.name;
        // scipy's Slerp picks its own sign; ours is the path's: compare rotations.
        EXPECT_LT(angleBetween(quatOf(answer["slerp"]["quat"]), quatOf(scipy["slerp"]["rotation"])), kTolerance)
            << c.name << ": slerp";
        EXPECT_NEAR(answer["slerp"]["turned_deg"].get<double>(), scipy["slerp"]["turned_deg"].get<double>(),
                    kAngleToleranceDeg)
            << c.name;
    }
    EXPECT_GE(negated, 4) << "the file must test the sign flip";
    EXPECT_GE(longWays, 4) << "the file must test the long way round";
}

}  // namespace
}  // namespace gimbal
