// conventions.cpp — the tools' conventions and the mappings to ours (see
// conventions.h and docs/conventions.md).
#include "core/conventions.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>

#include <glm/matrix.hpp>

namespace gimbal {

namespace {

glm::dmat3 rows(const glm::dvec3& r0, const glm::dvec3& r1, const glm::dvec3& r2) { return matrixFromRows(r0, r1, r2); }

// Our forward +x, left +y, up +z written in a y-up frame whose front is +z
// (glTF, three.js): X = our y (left), Y = our z (up), Z = our x (forward).
const glm::dmat3 kYUpFrontZ = rows({0, 1, 0}, {0, 0, 1}, {1, 0, 0});

const std::vector<std::string> kThreeOrders = {"XYZ", "YXZ", "ZXY", "ZYX", "YZX", "XZY"};

std::vector<std::string> sequenceNames(bool intrinsic, bool extrinsic) {
    std::vector<std::string> names;
    for (const EulerSeq& seq : EulerSeq::all())
        if (seq.isIntrinsic() ? intrinsic : extrinsic) names.push_back(seq.name());
    return names;
}

std::vector<ToolConvention> makeConventions() {
    std::vector<ToolConvention> c(10);
    c[0] = {Tool::ThreeJs,
            "three.js",
            "x left, y up, z forward (an object's front, as in glTF); right-handed",
            kYUpFrontZ,
            ToolUnit::Rad,
            true,
            false,
            "XYZ",
            kThreeOrders,
            "new THREE.Euler(x, y, z, 'ABC'): R = R_A·R_B·R_C, each angle the one named after its axis (intrinsic ABC)",
            "https://threejs.org/docs/#api/en/math/Euler (src/math/Euler.js, Matrix4.makeRotationFromEuler)"};
    c[1] = {Tool::Unity,
            "Unity",
            "x right, y up, z forward; left-handed",
            rows({0, -1, 0}, {0, 0, 1}, {1, 0, 0}),
            ToolUnit::Deg,
            true,
            false,
            "",
            {},
            "Transform.eulerAngles (x, y, z): z about z, then x about x, then y about y (fixed axes): "
            "R = Ry(y)·Rx(x)·Rz(z); read back in [0°, 360°)",
            "https://docs.unity3d.com/ScriptReference/Transform-eulerAngles.html, "
            "https://docs.unity3d.com/ScriptReference/Quaternion.Euler.html"};
    c[2] = {Tool::Unreal,
            "Unreal Engine",
            "x forward, y right, z up; left-handed",
            rows({1, 0, 0}, {0, -1, 0}, {0, 0, 1}),
            ToolUnit::Deg,
            true,
            false,
            "",
            {},
            "FRotator(Pitch, Yaw, Roll): yaw about z (clockwise seen from above), then pitch about the new y (nose "
            "up), then roll about the new x (clockwise seen along +x): R = Rz(Yaw)·Ry(−Pitch)·Rx(−Roll)",
            "https://dev.epicgames.com/documentation/en-us/unreal-engine/API/Runtime/Core/Math/TRotator"};
    c[3] = {Tool::Ros,
            "ROS (REP 103)",
            "x forward, y left, z up; right-handed",
            glm::dmat3(1.0),
            ToolUnit::Rad,
            true,
            true,
            "",
            {},
            "roll, pitch, yaw about the fixed axes X, Y, Z: R = Rz(yaw)·Ry(pitch)·Rx(roll) (tf2 setRPY); quaternion "
            "(x, y, z, w)",
            "https://www.ros.org/reps/rep-0103.html"};
    c[4] = {Tool::Aerospace,
            "aerospace (NED)",
            "x forward (north), y right (east), z down; right-handed",
            rows({1, 0, 0}, {0, -1, 0}, {0, 0, -1}),
            ToolUnit::Deg,
            true,
            false,
            "",
            {},
            "yaw ψ about z (down), then pitch θ about the new y, then roll φ about the new x: R = Rz(ψ)·Ry(θ)·Rx(φ) "
            "(intrinsic ZYX); ψ in [0°, 360°)",
            "https://en.wikipedia.org/wiki/Euler_angles#Tait%E2%80%93Bryan_angles (ISO 1151-2, DIN 9300)"};
    c[5] = {Tool::Blender,
            "Blender",
            "x, y, z up (the front view looks along +y); right-handed",
            glm::dmat3(1.0),
            ToolUnit::Rad,
            true,
            false,
            "XYZ",
            kThreeOrders,
            "rotation_mode 'ABC', rotation_euler (x, y, z): A first, then B, then C, about the fixed axes: "
            "R = R_C·R_B·R_A (extrinsic abc); bpy holds radians, the panel shows degrees",
            "https://docs.blender.org/api/current/mathutils.html#mathutils.Euler, "
            "https://docs.blender.org/api/current/bpy.types.Object.html#bpy.types.Object.rotation_mode, "
            "https://projects.blender.org/blender/blender/src/branch/main/source/blender/blenlib/intern/"
            "math_rotation.cc"};
    c[6] = {Tool::Gltf,
            "glTF 2.0",
            "x left, y up, z forward (the front of an asset faces +z); right-handed",
            kYUpFrontZ,
            ToolUnit::None,
            false,
            true,
            "",
            {},
            "node.rotation [x, y, z, w], a unit quaternion",
            "https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html#coordinate-system-and-units"};
    c[7] = {Tool::Eigen,
            "Eigen 3.4",
            "x, y, z as given; right-handed",
            glm::dmat3(1.0),
            ToolUnit::Rad,
            true,
            false,
            "ZYX",
            sequenceNames(true, false),
            "R.eulerAngles(a0, a1, a2) = (e0, e1, e2) with R = AngleAxis(e0, a0)·AngleAxis(e1, a1)·AngleAxis(e2, a2) "
            "(intrinsic); e0 in [0, π], e1 and e2 in [−π, π]",
            "https://eigen.tuxfamily.org/dox/group__Geometry__Module.html (MatrixBase::eulerAngles, "
            "Eigen/src/Geometry/EulerAngles.h)"};
    c[8] = {Tool::Glm,
            "GLM 0.9.9.8",
            "x, y, z as given; right-handed",
            glm::dmat3(1.0),
            ToolUnit::Rad,
            true,
            false,
            "",
            {},
            "glm::eulerAngles(q) = (pitch, yaw, roll) about x, y, z, and glm::quat(vec3(pitch, yaw, roll)) = "
            "qz·qy·qx: R = Rz(roll)·Ry(yaw)·Rx(pitch)",
            "https://github.com/g-truc/glm/blob/0.9.9.8/glm/gtc/quaternion.inl, "
            "https://github.com/g-truc/glm/blob/0.9.9.8/glm/detail/type_quat.inl"};
    c[9] = {Tool::Scipy,
            "scipy 1.10",
            "x, y, z as given; right-handed",
            glm::dmat3(1.0),
            ToolUnit::Rad,
            true,
            true,
            "xyz",
            sequenceNames(true, true),
            "Rotation.from_euler(seq, angles): UPPERCASE intrinsic, lowercase extrinsic, as ours; as_quat() "
            "(x, y, z, w)",
            "https://docs.scipy.org/doc/scipy-1.10.1/reference/generated/"
            "scipy.spatial.transform.Rotation.from_euler.html"};
    return c;
}

const std::vector<ToolConvention>& conventions() {
    static const std::vector<ToolConvention> table = makeConventions();
    return table;
}

// The names of a tool's three numbers, in the order the tool takes them.
std::array<const char*, 3> angleNames(Tool tool) {
    switch (tool) {
        case Tool::Unreal: return {"Pitch", "Yaw", "Roll"};
        case Tool::Ros: return {"roll", "pitch", "yaw"};
        case Tool::Aerospace: return {"yaw", "pitch", "roll"};
        case Tool::Eigen: return {"e0", "e1", "e2"};
        case Tool::Glm: return {"pitch", "yaw", "roll"};
        case Tool::Scipy: return {"a1", "a2", "a3"};
        default: return {"x", "y", "z"};
    }
}

constexpr std::array<const char*, 4> kQuatNames = {"x", "y", "z", "w"};

double toRad(double value, ToolUnit unit) {
    // remainder() is exact, so 360030° turns exactly as 30°.
    return unit == ToolUnit::Deg ? degToRad(std::remainder(value, 360.0)) : value;
}
double fromRad(double angleRad, ToolUnit unit) { return unit == ToolUnit::Deg ? radToDeg(angleRad) : angleRad; }

// An angle in degrees in [0°, 360°), as Unity's eulerAngles and a heading read.
double wrap360(double angleDeg) {
    double wrapped = std::fmod(angleDeg, 360.0);
    if (wrapped < 0.0) wrapped += 360.0;
    return wrapped >= 360.0 ? 0.0 : wrapped;
}

// three.js's Euler.setFromRotationMatrix, for any of its orders ABC (axis
// indices i, j, k; s = +1 for the even orders XYZ, YZX, ZXY): the middle
// angle is asin(s·m[i][k]) and, while |m[i][k]| < 0.9999999, the others come
// from their own row and column; beyond it (within 0.026° of the lock) the
// third is 0 and the first takes the rest. Returns the angles about x, y, z.
glm::dvec3 threeJsAngles(const std::string& order, const glm::dmat3& rTool, bool& lock) {
    const int i = axisIndex(EulerSeq::parse(order)->axis(0));
    const int j = axisIndex(EulerSeq::parse(order)->axis(1));
    const int k = axisIndex(EulerSeq::parse(order)->axis(2));
    const double s = (j == (i + 1) % 3) ? 1.0 : -1.0;
    auto m = [&](int r, int c) { return rTool[c][r]; };  // GLM stores columns
    glm::dvec3 angles(0.0);
    angles[j] = std::asin(std::clamp(s * m(i, k), -1.0, 1.0));
    lock = !(std::abs(m(i, k)) < 0.9999999);
    if (!lock) {
        angles[i] = std::atan2(-s * m(j, k), m(k, k));
        angles[k] = std::atan2(-s * m(i, j), m(i, i));
    } else {
        angles[i] = std::atan2(s * m(k, j), m(j, j));
        angles[k] = 0.0;
    }
    return angles;
}

// Blender's mat3_normalized_to_eulO (blenlib math_rotation.cc, Shoemake's
// "Euler Angle Conversion", Graphics Gems IV) for its modes ABC, extrinsic,
// angles named after their axes: both solutions, the one with the smaller
// |x| + |y| + |z| written; while cos(middle) ≤ EULER_HYPOT_EPSILON = 3.75e-5
// (within 3.75e-5 rad of the lock) the last-applied angle is 0. Blender reads
// m[column][row], as GLM stores it, so its formulas are transcribed as they
// stand. Odd orders (XZY, YXZ, ZYX) negate the angles.
glm::dvec3 blenderAngles(const std::string& mode, const glm::dmat3& mat, bool& lock) {
    const EulerSeq seq = *EulerSeq::parse(mode);
    const int i = axisIndex(seq.axis(0)), j = axisIndex(seq.axis(1)), k = axisIndex(seq.axis(2));
    const bool odd = j != (i + 1) % 3;
    const double cy = std::hypot(mat[i][i], mat[i][j]);
    glm::dvec3 first(0.0), second(0.0);
    lock = !(cy > 0.0000375);
    if (!lock) {
        first[i] = std::atan2(mat[j][k], mat[k][k]);
        first[j] = std::atan2(-mat[i][k], cy);
        first[k] = std::atan2(mat[i][j], mat[i][i]);
        second[i] = std::atan2(-mat[j][k], -mat[k][k]);
        second[j] = std::atan2(-mat[i][k], -cy);
        second[k] = std::atan2(-mat[i][j], -mat[i][i]);
    } else {
        first[i] = std::atan2(-mat[k][j], mat[j][j]);
        first[j] = std::atan2(-mat[i][k], cy);
        first[k] = 0.0;
        second = first;
    }
    if (odd) {
        first = -first;
        second = -second;
    }
    const auto size = [](const glm::dvec3& e) { return std::abs(e.x) + std::abs(e.y) + std::abs(e.z); };
    return size(first) > size(second) ? second : first;
}

std::string numberText(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", value);
    return buffer;
}

std::string codeOf(Tool tool, const std::string& variant, bool quaternion) {
    switch (tool) {
        case Tool::ThreeJs: return "new THREE.Euler(x, y, z, '" + variant + "')";
        case Tool::Unity: return "transform.eulerAngles = new Vector3(x, y, z)";
        case Tool::Unreal: return "FRotator(Pitch, Yaw, Roll)";
        case Tool::Ros:
            return quaternion ? "geometry_msgs/Quaternion {x, y, z, w}"
                              : "tf2::Quaternion q; q.setRPY(roll, pitch, yaw)";
        case Tool::Aerospace: return "yaw ψ, pitch θ, roll φ (NED)";
        case Tool::Blender: return "obj.rotation_mode = '" + variant + "'; obj.rotation_euler = (x, y, z)";
        case Tool::Gltf: return "\"rotation\": [x, y, z, w]";
        case Tool::Eigen: {
            std::string axes;
            for (char letter : variant)
                axes += std::string(axes.empty() ? "" : ", ") + static_cast<char>('0' + letter - 'X');
            return "R.eulerAngles(" + axes + ") = (e0, e1, e2)";
        }
        case Tool::Glm: return "glm::eulerAngles(q) = (pitch, yaw, roll)";
        case Tool::Scipy:
            return quaternion ? "Rotation.as_quat() = [x, y, z, w]"
                              : "Rotation.from_euler('" + variant + "', [a1, a2, a3])";
    }
    return "";
}

Result<Quat> failure(Tool tool, const std::string& what) {
    return Result<Quat>::failure(std::string(kToolNames.nameOf(tool)) + ": " + what);
}

}  // namespace

const ToolConvention& toolConvention(Tool tool) {
    const ToolConvention& c = conventions()[static_cast<std::size_t>(tool)];
    assert(c.tool == tool);
    return c;
}

const std::array<Tool, 10>& allTools() {
    static const std::array<Tool, 10> tools = {Tool::ThreeJs, Tool::Unity, Tool::Unreal, Tool::Ros, Tool::Aerospace,
                                               Tool::Blender, Tool::Gltf,  Tool::Eigen,  Tool::Glm, Tool::Scipy};
    return tools;
}

Result<std::string> toolVariant(Tool tool, std::string_view variant) {
    const ToolConvention& c = toolConvention(tool);
    if (variant.empty()) return Result<std::string>::success(c.defaultVariant);
    for (const std::string& known : c.variants)
        if (variant == known) return Result<std::string>::success(known);
    const std::string name = kToolNames.nameOf(tool);
    if (c.variants.empty())
        return Result<std::string>::failure(name + " has one convention and takes no order (\"" + std::string(variant) +
                                            "\" given)");
    std::string list;
    for (const std::string& known : c.variants) list += (list.empty() ? "" : ", ") + known;
    return Result<std::string>::failure(name + ": unknown order \"" + std::string(variant) + "\"; expected one of " +
                                        list);
}

EulerRecipe eulerRecipe(Tool tool, std::string_view variant) {
    const auto name = toolVariant(tool, variant);
    assert(name.ok());
    const auto named = EulerSeq::parse(name.ok() ? name.value() : "");
    EulerRecipe recipe;
    switch (tool) {
        case Tool::ThreeJs:
        case Tool::Blender: {
            // Angles are named after their axes; the order says which comes first.
            const EulerSeq seq = *named;
            const EulerFrame frame = tool == Tool::ThreeJs ? EulerFrame::Intrinsic : EulerFrame::Extrinsic;
            recipe.seq = EulerSeq(seq.axis(0), seq.axis(1), seq.axis(2), frame);
            for (int n = 0; n < 3; ++n) recipe.number[static_cast<std::size_t>(n)] = axisIndex(seq.axis(n));
            break;
        }
        case Tool::Unity:
            recipe.seq = EulerSeq(Axis::Y, Axis::X, Axis::Z, EulerFrame::Intrinsic);
            recipe.number = {1, 0, 2};
            break;
        case Tool::Unreal:
            recipe.seq = EulerSeq(Axis::Z, Axis::Y, Axis::X, EulerFrame::Intrinsic);
            recipe.number = {1, 0, 2};
            recipe.sign = {1.0, -1.0, -1.0};
            break;
        case Tool::Ros:
        case Tool::Glm: recipe.seq = EulerSeq(Axis::X, Axis::Y, Axis::Z, EulerFrame::Extrinsic); break;
        case Tool::Aerospace: recipe.seq = EulerSeq(Axis::Z, Axis::Y, Axis::X, EulerFrame::Intrinsic); break;
        case Tool::Eigen:
        case Tool::Scipy: recipe.seq = *named; break;
        case Tool::Gltf: assert(false && "glTF writes no Euler angles"); break;
    }
    return recipe;
}

Quat toToolAxes(Tool tool, const Quat& q) {
    const glm::dmat3& m = toolConvention(tool).fromOurs;
    const glm::dvec3 v = glm::determinant(m) * (m * glm::dvec3(q.x, q.y, q.z));
    return Quat(q.w, v.x, v.y, v.z);
}

Quat fromToolAxes(Tool tool, const Quat& qTool) {
    const glm::dmat3& m = toolConvention(tool).fromOurs;
    const glm::dvec3 v = glm::determinant(m) * (glm::transpose(m) * glm::dvec3(qTool.x, qTool.y, qTool.z));
    return Quat(qTool.w, v.x, v.y, v.z);
}

std::vector<ToolForm> toToolForms(Tool tool, const Quat& unitQ, std::string_view variantText) {
    const ToolConvention& c = toolConvention(tool);
    const auto variant = toolVariant(tool, variantText);
    assert(variant.ok());
    const Quat qTool = canonical(toToolAxes(tool, unitQ));
    std::vector<ToolForm> forms;
    if (c.writesAngles) {
        ToolForm form;
        form.tool = tool;
        form.variant = variant.value();
        form.code = codeOf(tool, form.variant, false);
        const EulerRecipe recipe = eulerRecipe(tool, form.variant);
        glm::dvec3 numbers(0.0);
        if (tool == Tool::ThreeJs) {
            numbers = threeJsAngles(form.variant, quatToMatrix(qTool), form.gimbalLock);
        } else if (tool == Tool::Blender) {
            numbers = blenderAngles(form.variant, quatToMatrix(qTool), form.gimbalLock);
        } else {
            const EulerAngles euler = quatToEuler(recipe.seq, qTool);
            glm::dvec3 a = euler.anglesRad;
            if (tool == Tool::Eigen && a.x < 0.0) {
                // Eigen keeps e0 in [0, π]: the other solution of the same
                // rotation, (a1 + π, π − a2, a3 + π) for Tait–Bryan and
                // (a1 + π, −a2, a3 + π) for proper sequences.
                a = {a.x + kPi, recipe.seq.isProper() ? -a.y : wrapAngleRad(kPi - a.y), wrapAngleRad(a.z + kPi)};
            }
            for (int k = 0; k < 3; ++k) {
                const auto n = static_cast<std::size_t>(k);
                const double value = recipe.sign[n] * a[k];
                numbers[recipe.number[n]] = recipe.sign[n] < 0.0 ? wrapAngleRad(value) : value;
            }
            form.gimbalLock = euler.gimbalLock;
        }
        const auto names = angleNames(tool);
        for (int n = 0; n < 3; ++n) {
            double value = fromRad(numbers[n], c.angleUnit);
            if (tool == Tool::Unity || (tool == Tool::Aerospace && n == 0)) value = wrap360(value);
            form.values.push_back({names[static_cast<std::size_t>(n)], value, c.angleUnit});
        }
        forms.push_back(form);
    }
    if (c.writesQuat) {
        ToolForm form;
        form.tool = tool;
        form.quaternion = true;
        form.code = codeOf(tool, "", true);
        const double xyzw[4] = {qTool.x, qTool.y, qTool.z, qTool.w};
        for (std::size_t n = 0; n < 4; ++n) form.values.push_back({kQuatNames[n], xyzw[n], ToolUnit::None});
        forms.push_back(form);
    }
    return forms;
}

Result<Quat> fromTool(Tool tool, std::string_view variantText, const std::vector<double>& values) {
    const ToolConvention& c = toolConvention(tool);
    const auto variant = toolVariant(tool, variantText);
    if (!variant) return Result<Quat>::failure(variant.error());
    const bool angles = c.writesAngles && values.size() == 3;
    const bool quaternion = c.writesQuat && values.size() == 4;
    if (!angles && !quaternion) {
        std::string expected;
        if (c.writesAngles) {
            const auto names = angleNames(tool);
            expected = std::string("3 angles (") + names[0] + ", " + names[1] + ", " + names[2] + " in " +
                       kToolUnitNames.nameOf(c.angleUnit) + ")";
        }
        if (c.writesQuat) expected += std::string(expected.empty() ? "" : " or ") + "4 quaternion numbers (x, y, z, w)";
        return failure(tool, "expected " + expected + ", got " + std::to_string(values.size()) + " numbers");
    }
    for (std::size_t n = 0; n < values.size(); ++n) {
        if (std::isfinite(values[n])) continue;
        const char* name = angles ? angleNames(tool)[n] : kQuatNames[n];
        return failure(tool, std::string(name) + ": " + numberText(values[n]) + " is not a finite number");
    }
    if (quaternion) {
        const Quat qTool(values[3], values[0], values[1], values[2]);
        const auto unit = normalized(qTool);
        if (!unit) return failure(tool, "quaternion (x, y, z, w) = (0, 0, 0, 0) has norm 0 and is not a rotation");
        return Result<Quat>::success(fromToolAxes(tool, unit.value()));
    }
    const EulerRecipe recipe = eulerRecipe(tool, variant.value());
    glm::dvec3 anglesRad(0.0);
    for (std::size_t k = 0; k < 3; ++k)
        anglesRad[static_cast<glm::length_t>(k)] =
            recipe.sign[k] * toRad(values[static_cast<std::size_t>(recipe.number[k])], c.angleUnit);
    return Result<Quat>::success(fromToolAxes(tool, eulerToQuat(recipe.seq, anglesRad)));
}

}  // namespace gimbal
