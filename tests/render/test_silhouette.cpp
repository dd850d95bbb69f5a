// The CPU half of edge anti-aliasing (src/render/silhouette.h): which edges
// are silhouettes from an eye point, and the strips emitted for them.
#include "render/silhouette.h"

#include "assets/procedural.h"

#include <gtest/gtest.h>

#include <cmath>

namespace gimbal {
namespace {

// A unit cube centred on the origin with four vertices per face (flat
// normals, as glTF exporters split them), counter-clockwise from outside.
Primitive splitCube() {
    Primitive cube;
    const glm::vec3 normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (const glm::vec3& n : normals) {
        // Two axes spanning the face, with u × v = n.
        const glm::vec3 u = std::abs(n.x) > 0.5f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
        const glm::vec3 v = glm::cross(n, u);
        const auto base = static_cast<std::uint32_t>(cube.positions.size());
        for (const glm::vec2 c : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
            cube.positions.push_back(0.5f * (n + c.x * u + c.y * v));
            cube.normals.push_back(n);
        }
        cube.indices.insert(cube.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
    return cube;
}

Primitive triangles(std::vector<glm::vec3> positions, std::vector<std::uint32_t> indices) {
    Primitive p;
    p.positions = std::move(positions);
    p.normals.assign(p.positions.size(), glm::vec3(0, 0, 1));
    p.indices = std::move(indices);
    return p;
}

TEST(Silhouette, SplitCubeVerticesAreWeldedIntoTwelveSharedEdges) {
    const Primitive cube = splitCube();
    const EdgeList edges = buildEdgeList(cube);
    ASSERT_EQ(edges.edges.size(), 18u);  // 12 cube edges and 6 face diagonals
    for (const MeshEdge& edge : edges.edges) EXPECT_EQ(edge.sideCount, 2);
}

TEST(Silhouette, CubeSeenHeadOnHasTheFrontFaceOutline) {
    const Primitive cube = splitCube();
    const EdgeList edges = buildEdgeList(cube);
    std::vector<StripVertex> strips;
    ASSERT_EQ(appendSilhouetteStrips(edges, cube, glm::vec3(0, 0, 10), strips), 4u);
    ASSERT_EQ(strips.size(), 24u);
    int outer = 0;
    for (const StripVertex& v : strips) {
        // The front face's own vertices: on z = 0.5, with its normal.
        EXPECT_FLOAT_EQ(v.position.z, 0.5f);
        EXPECT_FLOAT_EQ(v.other.z, 0.5f);
        EXPECT_FLOAT_EQ(v.inside.z, 0.5f);
        EXPECT_EQ(v.normal, glm::vec3(0, 0, 1));
        // The inner marker is the front triangle's third corner, off the edge.
        EXPECT_NE(v.inside, v.position);
        EXPECT_NE(v.inside, v.other);
        if (v.outward == 1.0f) ++outer;
    }
    EXPECT_EQ(outer, 12);  // each strip: two corners on the edge, two widened
}

TEST(Silhouette, CubeSeenFromACornerHasAHexagon) {
    const Primitive cube = splitCube();
    const EdgeList edges = buildEdgeList(cube);
    std::vector<StripVertex> strips;
    ASSERT_EQ(appendSilhouetteStrips(edges, cube, glm::vec3(10, 10, 10), strips), 6u);
    // The three edges meeting at the corner nearest the eye lie between
    // visible faces: none of them is a silhouette.
    const glm::vec3 corner(0.5f);
    for (const StripVertex& v : strips) EXPECT_NE(v.position, corner);
}

TEST(Silhouette, OpenTriangleIsABoundarySeenFromBothSides) {
    const Primitive triangle = triangles({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 2});
    const EdgeList edges = buildEdgeList(triangle);
    ASSERT_EQ(edges.edges.size(), 3u);
    std::vector<StripVertex> strips;
    EXPECT_EQ(appendSilhouetteStrips(edges, triangle, glm::vec3(0, 0, 5), strips), 3u);
    EXPECT_EQ(appendSilhouetteStrips(edges, triangle, glm::vec3(0, 0, -5), strips), 3u);
}

TEST(Silhouette, ThreeFacesOnOneEdgeKeepABoundaryEach) {
    const Primitive fan =
        triangles({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}}, {0, 1, 2, 1, 0, 3, 0, 1, 4});
    const EdgeList edges = buildEdgeList(fan);
    ASSERT_EQ(edges.edges.size(), 9u);
    for (const MeshEdge& edge : edges.edges) EXPECT_EQ(edge.sideCount, 1);
}

TEST(Silhouette, FacesWithoutAreaAreLeftOut) {
    const Primitive p = triangles({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}}, {0, 1, 2, 0, 0, 3});
    EXPECT_TRUE(buildEdgeList(p).edges.empty());
}

TEST(Silhouette, TorusSeenAlongItsAxisHasItsOuterAndInnerRims) {
    const float major = 1.0f;
    const float tube = 0.25f;
    const Primitive torus = makeTorus(major, tube, 48, 8);
    const EdgeList edges = buildEdgeList(torus);
    for (const MeshEdge& edge : edges.edges) EXPECT_EQ(edge.sideCount, 2);  // seams welded: closed
    std::vector<StripVertex> strips;
    ASSERT_EQ(appendSilhouetteStrips(edges, torus, glm::vec3(0, 0, 50), strips), 96u);
    for (const StripVertex& v : strips) {
        const float radius = std::hypot(v.position.x, v.position.y);
        EXPECT_NEAR(v.position.z, 0.0f, 1e-6f);
        EXPECT_TRUE(std::abs(radius - (major + tube)) < 1e-5f || std::abs(radius - (major - tube)) < 1e-5f)
            << "radius " << radius;
    }
}

}  // namespace
}  // namespace gimbal
