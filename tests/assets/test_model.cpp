// test_model.cpp — updateBounds and fitTransform.
#include "assets/model.h"

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace gimbal {
namespace {

Model modelWith(std::vector<std::vector<glm::vec3>> positionsPerPrimitive) {
    Model model;
    for (auto& positions : positionsPerPrimitive) {
        Primitive p;
        p.positions = std::move(positions);
        model.primitives.push_back(std::move(p));
    }
    return model;
}

glm::vec3 apply(const glm::mat4& m, const glm::vec3& p) { return glm::vec3(m * glm::vec4(p, 1.0f)); }

TEST(ModelBounds, CoverEveryPrimitive) {
    Model model = modelWith({{{1, 2, 3}, {-1, 5, 0}}, {{4, -2, 1}}});
    updateBounds(model);
    EXPECT_EQ(model.boundsMin, glm::vec3(-1, -2, 0));
    EXPECT_EQ(model.boundsMax, glm::vec3(4, 5, 3));
}

TEST(ModelBounds, EmptyModelIsAPointAtTheOrigin) {
    Model model = modelWith({{}});
    model.boundsMin = glm::vec3(7);
    updateBounds(model);
    EXPECT_EQ(model.boundsMin, glm::vec3(0));
    EXPECT_EQ(model.boundsMax, glm::vec3(0));
}

TEST(ModelFit, CentresAndScalesTheBoundingSphere) {
    Model model = modelWith({{{0, 0, 0}, {2, 4, 6}}});
    updateBounds(model);
    const glm::mat4 fit = fitTransform(model, 3.0f);
    // The box centre goes to the origin, its corners onto the sphere of radius 3.
    const glm::vec3 centre = apply(fit, {1, 2, 3});
    EXPECT_NEAR(glm::length(centre), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::length(apply(fit, {0, 0, 0})), 3.0f, 1e-5f);
    EXPECT_NEAR(glm::length(apply(fit, {2, 4, 6})), 3.0f, 1e-5f);
    EXPECT_NEAR(glm::length(apply(fit, {2, 0, 6})), 3.0f, 1e-5f);
    // Uniform: one scale on every axis.
    EXPECT_NEAR(fit[0][0], fit[1][1], 1e-7f);
    EXPECT_NEAR(fit[1][1], fit[2][2], 1e-7f);
    EXPECT_NEAR(fit[0][0], 3.0f / std::sqrt(14.0f), 1e-6f);
}

TEST(ModelFit, SinglePointIsOnlyCentred) {
    Model model = modelWith({{{5, -1, 2}}});
    updateBounds(model);
    const glm::mat4 fit = fitTransform(model, 2.0f);
    EXPECT_EQ(apply(fit, {5, -1, 2}), glm::vec3(0));
    EXPECT_EQ(apply(fit, {6, -1, 2}), glm::vec3(1, 0, 0));
}

}  // namespace
}  // namespace gimbal
