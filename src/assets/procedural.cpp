#include "assets/procedural.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/matrix_inverse.hpp>

namespace gimbal {

namespace {

constexpr float kTwoPi = 6.283185307179586f;

std::uint32_t vertexCount(const Primitive& p) { return static_cast<std::uint32_t>(p.positions.size()); }

void addVertex(Primitive& p, const glm::vec3& position, const glm::vec3& normal) {
    p.positions.push_back(position);
    p.normals.push_back(normal);
}

void addQuad(Primitive& p, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    // a, b, c, d counter-clockwise seen from the front.
    p.indices.insert(p.indices.end(), {a, b, c, a, c, d});
}

// A flat disc at height z facing +z (up = true) or −z.
void addDisc(Primitive& p, float radius, float z, int segments, bool up) {
    const glm::vec3 normal(0.0f, 0.0f, up ? 1.0f : -1.0f);
    const std::uint32_t centre = vertexCount(p);
    addVertex(p, {0.0f, 0.0f, z}, normal);
    for (int i = 0; i <= segments; ++i) {
        const float a = kTwoPi * static_cast<float>(i) / static_cast<float>(segments);
        addVertex(p, {radius * std::cos(a), radius * std::sin(a), z}, normal);
    }
    for (int i = 0; i < segments; ++i) {
        const std::uint32_t v0 = centre + 1 + static_cast<std::uint32_t>(i);
        if (up)
            p.indices.insert(p.indices.end(), {centre, v0, v0 + 1});
        else
            p.indices.insert(p.indices.end(), {centre, v0 + 1, v0});
    }
}

// The side of a truncated cone from (z0, r0) to (z1, r1), smooth normals.
void addSide(Primitive& p, float z0, float r0, float z1, float r1, int segments) {
    const float slope = (r0 - r1) / (z1 - z0);  // normal tilts up when it narrows
    const std::uint32_t base = vertexCount(p);
    for (int i = 0; i <= segments; ++i) {
        const float a = kTwoPi * static_cast<float>(i) / static_cast<float>(segments);
        const glm::vec3 radial(std::cos(a), std::sin(a), 0.0f);
        const glm::vec3 normal = glm::normalize(radial + glm::vec3(0.0f, 0.0f, slope));
        addVertex(p, radial * r0 + glm::vec3(0.0f, 0.0f, z0), normal);
        addVertex(p, radial * r1 + glm::vec3(0.0f, 0.0f, z1), normal);
    }
    for (int i = 0; i < segments; ++i) {
        const std::uint32_t v = base + 2 * static_cast<std::uint32_t>(i);
        addQuad(p, v, v + 2, v + 3, v + 1);
    }
}

}  // namespace

Primitive makeTorus(float majorRadius, float tubeRadius, int majorSegments, int tubeSegments) {
    Primitive p;
    for (int i = 0; i <= majorSegments; ++i) {
        const float u = kTwoPi * static_cast<float>(i) / static_cast<float>(majorSegments);
        const glm::vec3 radial(std::cos(u), std::sin(u), 0.0f);
        for (int j = 0; j <= tubeSegments; ++j) {
            const float v = kTwoPi * static_cast<float>(j) / static_cast<float>(tubeSegments);
            const glm::vec3 normal = radial * std::cos(v) + glm::vec3(0.0f, 0.0f, std::sin(v));
            addVertex(p, radial * majorRadius + normal * tubeRadius, normal);
        }
    }
    const auto stride = static_cast<std::uint32_t>(tubeSegments + 1);
    for (int i = 0; i < majorSegments; ++i) {
        for (int j = 0; j < tubeSegments; ++j) {
            const std::uint32_t a = static_cast<std::uint32_t>(i) * stride + static_cast<std::uint32_t>(j);
            addQuad(p, a, a + stride, a + stride + 1, a + 1);
        }
    }
    return p;
}

Primitive makeCylinder(float radius, float length, int segments) {
    Primitive p;
    addSide(p, 0.0f, radius, length, radius, segments);
    addDisc(p, radius, 0.0f, segments, false);
    addDisc(p, radius, length, segments, true);
    return p;
}

Primitive makeCone(float radius, float length, int segments) {
    Primitive p;
    addSide(p, 0.0f, radius, length, 0.0f, segments);
    addDisc(p, radius, 0.0f, segments, false);
    return p;
}

Primitive makeArrow(float shaftRadius, float headRadius, float headLength, int segments) {
    Primitive p = makeCylinder(shaftRadius, 1.0f - headLength, segments);
    appendPrimitive(p, makeCone(headRadius, headLength, segments),
                    glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, 1.0f - headLength)));
    return p;
}

Primitive makeSphere(float radius, int rings, int segments) {
    Primitive p;
    for (int i = 0; i <= rings; ++i) {
        const float theta = 0.5f * kTwoPi * static_cast<float>(i) / static_cast<float>(rings);
        for (int j = 0; j <= segments; ++j) {
            const float phi = kTwoPi * static_cast<float>(j) / static_cast<float>(segments);
            const glm::vec3 n(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
            addVertex(p, n * radius, n);
        }
    }
    const auto stride = static_cast<std::uint32_t>(segments + 1);
    for (int i = 0; i < rings; ++i) {
        for (int j = 0; j < segments; ++j) {
            const std::uint32_t a = static_cast<std::uint32_t>(i) * stride + static_cast<std::uint32_t>(j);
            addQuad(p, a, a + stride, a + stride + 1, a + 1);
        }
    }
    return p;
}

void appendPrimitive(Primitive& dst, const Primitive& src, const glm::mat4& transform) {
    const glm::mat3 normalMatrix = glm::inverseTranspose(glm::mat3(transform));
    const std::uint32_t base = vertexCount(dst);
    for (std::size_t i = 0; i < src.positions.size(); ++i) {
        dst.positions.push_back(glm::vec3(transform * glm::vec4(src.positions[i], 1.0f)));
        dst.normals.push_back(glm::normalize(normalMatrix * src.normals[i]));
    }
    for (std::uint32_t index : src.indices) dst.indices.push_back(base + index);
}

}  // namespace gimbal
