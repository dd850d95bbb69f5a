// mesh_builder.cpp — grid patches into welded, indexed triangle meshes, and
// the checks of mesh_builder.h.
#include "mesh_builder.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <sstream>

namespace gimbal {
namespace {

using Key = std::array<std::int64_t, 3>;

Key toKey(const glm::dvec3& p) {
    return {std::llround(p.x / kGridStep), std::llround(p.y / kGridStep), std::llround(p.z / kGridStep)};
}

glm::dvec3 fromKey(const Key& k) { return glm::dvec3(double(k[0]), double(k[1]), double(k[2])) * kGridStep; }

}  // namespace

Grid ellipsoidGrid(const glm::dvec3& centre, const glm::dvec3& halfAxes, int rows, int columns) {
    Grid grid;
    for (int i = 0; i <= rows; ++i) {
        const double theta = kPi * i / rows;
        const double x = centre.x + halfAxes.x * std::cos(theta);
        const double y = halfAxes.y * std::sin(theta);
        const double z = halfAxes.z * std::sin(theta);
        std::vector<glm::dvec3> row;
        for (int k = 0; k <= columns; ++k) {
            const double phi = 2.0 * kPi * k / columns;
            row.emplace_back(x, centre.y + y * std::cos(phi), centre.z + z * std::sin(phi));
        }
        grid.push_back(row);
    }
    return grid;
}

double smoothstep(double edge0, double edge1, double x) {
    const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

double lerp(double a, double b, double t) { return a + (b - a) * t; }

void PartBuilder::addPatch(const Grid& grid, std::size_t mirrorColumn) {
    std::vector<std::array<Key, 3>> triangles;
    std::map<Key, glm::dvec3> normalSums;
    for (std::size_t i = 0; i + 1 < grid.size(); ++i) {
        assert(grid[i].size() == grid[i + 1].size());
        for (std::size_t j = 0; j + 1 < grid[i].size(); ++j) {
            const Key a = toKey(grid[i][j]);
            const Key b = toKey(grid[i + 1][j]);
            const Key c = toKey(grid[i + 1][j + 1]);
            const Key d = toKey(grid[i][j + 1]);
            const bool mirrored = j >= mirrorColumn;
            const std::array<Key, 3> first = mirrored ? std::array<Key, 3>{a, b, d} : std::array<Key, 3>{a, b, c};
            const std::array<Key, 3> second = mirrored ? std::array<Key, 3>{b, c, d} : std::array<Key, 3>{a, c, d};
            for (const std::array<Key, 3>& t : {first, second}) {
                if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
                const glm::dvec3 p0 = fromKey(t[0]);
                const glm::dvec3 areaNormal = glm::cross(fromKey(t[1]) - p0, fromKey(t[2]) - p0);
                for (const Key& k : t) normalSums[k] += areaNormal;
                triangles.push_back(t);
            }
        }
    }
    for (const std::array<Key, 3>& t : triangles) {
        for (const Key& k : t) {
            part_.indices.push_back(vertex(k, glm::normalize(normalSums[k])));
        }
    }
}

std::uint16_t PartBuilder::vertex(const Key& position, const glm::dvec3& normal) {
    const Key n = toKey(normal);
    const std::array<std::int64_t, 6> key{position[0], position[1], position[2], n[0], n[1], n[2]};
    const auto found = vertices_.find(key);
    if (found != vertices_.end()) return found->second;
    assert(part_.positions.size() < std::numeric_limits<std::uint16_t>::max());
    const auto index = static_cast<std::uint16_t>(part_.positions.size());
    part_.positions.push_back(glm::vec3(fromKey(position)));
    part_.normals.push_back(glm::vec3(fromKey(n)));
    vertices_.emplace(key, index);
    return index;
}

std::string checkParts(const std::vector<MeshPart>& parts, const CorePoint& corePoint) {
    // Looser than kGridStep rounding can cause, tighter than glTF validators allow.
    constexpr double kUnitTolerance = 1e-4;
    std::ostringstream problems;
    for (const MeshPart& part : parts) {
        if (part.normals.size() != part.positions.size()) {
            problems << part.name << ": " << part.normals.size() << " normals for " << part.positions.size()
                     << " positions\n";
            continue;
        }
        for (std::size_t v = 0; v < part.normals.size(); ++v) {
            const double length = glm::length(glm::dvec3(part.normals[v]));
            if (std::abs(length - 1.0) > kUnitTolerance) {
                problems << part.name << ": normal " << v << " has length " << length << "\n";
            }
        }
        if (part.indices.empty() || part.indices.size() % 3 != 0) {
            problems << part.name << ": " << part.indices.size() << " indices\n";
            continue;
        }
        for (std::size_t t = 0; t < part.indices.size(); t += 3) {
            std::array<glm::dvec3, 3> p;
            for (std::size_t k = 0; k < 3; ++k) {
                if (part.indices[t + k] >= part.positions.size()) {
                    problems << part.name << ": index " << t + k << " out of range\n";
                    return problems.str();
                }
                p[k] = glm::dvec3(part.positions[part.indices[t + k]]);
            }
            const glm::dvec3 areaNormal = glm::cross(p[1] - p[0], p[2] - p[0]);
            if (glm::length(areaNormal) == 0.0) {
                problems << part.name << ": triangle " << t / 3 << " is degenerate\n";
                continue;
            }
            const glm::dvec3 centroid = (p[0] + p[1] + p[2]) / 3.0;
            if (glm::dot(areaNormal, centroid - corePoint(part.name, centroid)) <= 0.0) {
                problems << part.name << ": triangle " << t / 3 << " faces inward\n";
            }
            for (std::size_t k = 0; k < 3; ++k) {
                if (glm::dot(areaNormal, glm::dvec3(part.normals[part.indices[t + k]])) <= 0.0) {
                    problems << part.name << ": triangle " << t / 3 << " disagrees with its vertex normal " << k
                             << "\n";
                }
            }
        }
    }
    return problems.str();
}

}  // namespace gimbal
