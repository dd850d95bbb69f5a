// mesh_builder.h — what the model tools (make-sword, make-aircraft) build their
// parts from: triangle meshes made of grid patches, every coordinate on a
// 2⁻¹⁶ grid, and the checks each part must pass before it is written.
//
// A patch is rows × columns of points. Its faces run (row, col) → (row+1,
// col) → (row+1, col+1): counter-clockwise seen from the side d(row) ×
// d(column) points to, which must be the outside. Inside a patch normals are
// smooth (area-weighted face normals summed over each position); across a
// patch border they are split, which is how sharp edges stay sharp. Points
// that coincide (poles, a closed seam) weld into one vertex, and the
// triangles they collapse are dropped. Because every coordinate is a
// multiple of kGridStep, the output does not depend on the last bit of the
// maths library. Depends on GLM and the standard library.
#pragma once

#include <glm/vec3.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace gimbal {

// Positions and normal components are rounded to this step (2⁻¹⁶): far below
// what a projector shows, far above libm's rounding differences.
inline constexpr double kGridStep = 1.0 / 65536.0;
inline constexpr double kPi = 3.14159265358979323846;

// One part of a model: its node, mesh and material share the name.
struct MeshPart {
    std::string name;
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;  // one per position, unit length
    std::vector<std::uint16_t> indices;  // three per triangle

    std::size_t triangleCount() const { return indices.size() / 3; }
};

using Grid = std::vector<std::vector<glm::dvec3>>;  // grid[row][column]

// An ellipsoid whose axes are parallel to x, y and z: rows from its +X pole
// (θ = 0) to its −X pole, columns round from +Y toward +Z, so that
// d(row) × d(column) points outward (the poles weld).
Grid ellipsoidGrid(const glm::dvec3& centre, const glm::dvec3& halfAxes, int rows, int columns);

double smoothstep(double edge0, double edge1, double x);
double lerp(double a, double b, double t);

class PartBuilder {
public:
    explicit PartBuilder(std::string name) { part_.name = std::move(name); }

    // Columns from `mirrorColumn` on split their quads along the other
    // diagonal, (row, col+1) to (row+1, col): a patch folded over a tight
    // curve (a wing section's leading edge at that column) is then
    // triangulated alike on both sides of the fold, and the normals summed
    // on the fold do not lean to one side.
    void addPatch(const Grid& grid, std::size_t mirrorColumn = kNoMirror);

    static constexpr std::size_t kNoMirror = static_cast<std::size_t>(-1);
    MeshPart finish() && { return std::move(part_); }

private:
    using Key = std::array<std::int64_t, 3>;  // a point in units of kGridStep
    std::uint16_t vertex(const Key& position, const glm::dvec3& normal);

    MeshPart part_;
    std::map<std::array<std::int64_t, 6>, std::uint16_t> vertices_;
};

// The point of a part's core closest to p: every face of the part must turn
// away from it.
using CorePoint = std::function<glm::dvec3(const std::string& part, const glm::dvec3& p)>;

// Checks what every tool promises: unit normals, indices in range, no
// degenerate triangles, every face turned outward from its part's core, and
// vertex normals that agree with their faces. Returns an empty string when
// all hold, otherwise one line per problem.
std::string checkParts(const std::vector<MeshPart>& parts, const CorePoint& corePoint);

}  // namespace gimbal
