// test_conventions.cpp — other tools' conventions (core/conventions.h): each
// tool's definition written out here as a product of basic rotations in the
// tool's own axes, with the axis mapping written out again (not read from the
// table); round trips through every tool and order; GLM itself (installed);
// and the worked examples the Unity and Unreal documentation give, quoted
// with their source. The references from three.js and scipy are in
// test_conventions_reference.cpp, Eigen's in test_conventions_eigen.cpp.
#include "core/conventions.h"

#include <glm/gtc/quaternion.hpp>

#include "test_support.h"

namespace {

using gimbal::Axis;
using gimbal::degToRad;
using gimbal::EulerSeq;
using gimbal::Quat;
using gimbal::Tool;
using gimbal::ToolForm;
using namespace gimbal_test;

// The axis mappings as docs/conventions.md states them, rows of v_tool = M·v_ours
// (ours: x forward, y left, z up).
const glm::dmat3 kYUpFrontZ = fromRows(0, 1, 0, 0, 0, 1, 1, 0, 0);  // glTF, three.js: X left, Y up, Z forward
const glm::dmat3 kUnity = fromRows(0, -1, 0, 0, 0, 1, 1, 0, 0);  // X right, Y up, Z forward
const glm::dmat3 kUnreal = fromRows(1, 0, 0, 0, -1, 0, 0, 0, 1);  // X forward, Y right, Z up
const glm::dmat3 kNed = fromRows(1, 0, 0, 0, -1, 0, 0, 0, -1);  // X forward, Y right, Z down
const glm::dmat3 kSame(1.0);

// The rotation in our axes of R_tool, given in a tool's axes M.
glm::dmat3 inOurAxes(const glm::dmat3& m, const glm::dmat3& rTool) { return glm::transpose(m) * rTool * m; }

Quat read(Tool tool, const std::string& variant, const std::vector<double>& values) {
    const auto q = gimbal::fromTool(tool, variant, values);
    EXPECT_TRUE(q.ok()) << q.error();
    return q.ok() ? q.value() : Quat(1, 0, 0, 0);
}

glm::dmat3 readMatrix(Tool tool, const std::string& variant, const std::vector<double>& values) {
    return gimbal::quatToMatrix(read(tool, variant, values));
}

// By value: the callers pass a temporary.
ToolForm anglesForm(const std::vector<ToolForm>& forms) {
    for (const ToolForm& form : forms)
        if (!form.quaternion) return form;
    ADD_FAILURE() << "no Euler form";
    return forms.front();
}

std::vector<double> numbers(const ToolForm& form) {
    std::vector<double> values;
    for (const auto& value : form.values) values.push_back(value.value);
    return values;
}

double deg(double angleRad) { return gimbal::radToDeg(angleRad); }

Axis axisOf(char letter) { return static_cast<Axis>(letter - 'X'); }

TEST(Conventions, EveryToolHasItsNameAndASignedPermutationForAxes) {
    for (Tool tool : gimbal::allTools()) {
        const auto& c = gimbal::toolConvention(tool);
        SCOPED_TRACE(c.label);
        EXPECT_EQ(gimbal::kToolNames.parse(gimbal::kToolNames.nameOf(tool)), tool);
        const double det = glm::determinant(c.fromOurs);
        const bool leftHanded = tool == Tool::Unity || tool == Tool::Unreal;
        EXPECT_EQ(det, leftHanded ? -1.0 : 1.0);
        EXPECT_TRUE(matricesNear(glm::transpose(c.fromOurs) * c.fromOurs, glm::dmat3(1.0), 0.0));
        EXPECT_NE(std::string(c.source).find("https://"), std::string::npos);
    }
}

TEST(Conventions, AxisMappingsAreTheStatedOnes) {
    const std::pair<Tool, glm::dmat3> stated[] = {
        {Tool::ThreeJs, kYUpFrontZ}, {Tool::Gltf, kYUpFrontZ}, {Tool::Unity, kUnity},  {Tool::Unreal, kUnreal},
        {Tool::Aerospace, kNed},     {Tool::Ros, kSame},       {Tool::Blender, kSame}, {Tool::Eigen, kSame},
        {Tool::Glm, kSame},          {Tool::Scipy, kSame}};
    for (const auto& [tool, m] : stated) {
        SCOPED_TRACE(gimbal::kToolNames.nameOf(tool));
        EXPECT_TRUE(matricesNear(gimbal::toolConvention(tool).fromOurs, m, 0.0));
    }
    // Our forward (+x) is each tool's forward; our up (+z) its up.
    EXPECT_TRUE(vectorsNear(kYUpFrontZ * glm::dvec3(1, 0, 0), {0, 0, 1}, 0.0));  // glTF's front faces +Z
    EXPECT_TRUE(vectorsNear(kYUpFrontZ * glm::dvec3(0, 0, 1), {0, 1, 0}, 0.0));
    EXPECT_TRUE(vectorsNear(kUnity * glm::dvec3(0, -1, 0), {1, 0, 0}, 0.0));  // our right is Unity's +X
    EXPECT_TRUE(vectorsNear(kNed * glm::dvec3(0, 0, 1), {0, 0, -1}, 0.0));  // up is −Z (down is +Z)
}

// Each definition as docs/conventions.md writes it, built here from basic
// rotations in the tool's axes, against what fromTool reads.
TEST(Conventions, EachToolsAnglesAreItsStatedProduct) {
    std::mt19937_64 rng(18);
    for (int n = 0; n < 200; ++n) {
        const double a = uniform(rng, -3.1, 3.1), b = uniform(rng, -3.1, 3.1), c = uniform(rng, -3.1, 3.1);
        using gimbal::rotX;
        using gimbal::rotY;
        using gimbal::rotZ;
        for (const char* order : {"XYZ", "YXZ", "ZXY", "ZYX", "YZX", "XZY"}) {
            SCOPED_TRACE(order);
            const double byAxis[3] = {a, b, c};  // named x, y, z by both tools
            const auto r = [&](int k) { return basic(axisOf(order[k]), byAxis[order[k] - 'X']); };
            EXPECT_TRUE(matricesNear(readMatrix(Tool::ThreeJs, order, {a, b, c}),
                                     inOurAxes(kYUpFrontZ, r(0) * r(1) * r(2)), 1e-14));
            EXPECT_TRUE(matricesNear(readMatrix(Tool::Blender, order, {a, b, c}), r(2) * r(1) * r(0), 1e-14));
        }
        const double x = deg(a), y = deg(b), z = deg(c);
        EXPECT_TRUE(matricesNear(readMatrix(Tool::Unity, "", {x, y, z}), inOurAxes(kUnity, rotY(b) * rotX(a) * rotZ(c)),
                                 1e-13));
        // FRotator(Pitch, Yaw, Roll) = (a, b, c).
        EXPECT_TRUE(matricesNear(readMatrix(Tool::Unreal, "", {x, y, z}),
                                 inOurAxes(kUnreal, rotZ(b) * rotY(-a) * rotX(-c)), 1e-13));
        // Aerospace (yaw, pitch, roll) = (a, b, c).
        EXPECT_TRUE(matricesNear(readMatrix(Tool::Aerospace, "", {x, y, z}),
                                 inOurAxes(kNed, rotZ(a) * rotY(b) * rotX(c)), 1e-13));
        // ROS (roll, pitch, yaw) and GLM (pitch, yaw, roll) = (a, b, c): both Rz·Ry·Rx.
        EXPECT_TRUE(matricesNear(readMatrix(Tool::Ros, "", {a, b, c}), rotZ(c) * rotY(b) * rotX(a), 1e-14));
        EXPECT_TRUE(matricesNear(readMatrix(Tool::Glm, "", {a, b, c}), rotZ(c) * rotY(b) * rotX(a), 1e-14));
        for (const EulerSeq& seq : EulerSeq::all()) {
            SCOPED_TRACE(seq.name());
            EXPECT_TRUE(
                matricesNear(readMatrix(Tool::Scipy, seq.name(), {a, b, c}), explicitProduct(seq, {a, b, c}), 1e-14));
            if (seq.isIntrinsic()) {
                EXPECT_TRUE(matricesNear(readMatrix(Tool::Eigen, seq.name(), {a, b, c}),
                                         explicitProduct(seq, {a, b, c}), 1e-14));
            }
        }
    }
}

TEST(Conventions, QuaternionsAreXyzwInTheToolsAxes) {
    // 90° about our up (z): the nose turns left, toward +y.
    const Quat yawLeft = gimbal::quatAbout(Axis::Z, degToRad(90.0));
    const double h = std::sqrt(0.5);
    // glTF: about its up axis Y, x, y, z, w = (0, √½, 0, √½).
    EXPECT_TRUE(quatsNear(read(Tool::Gltf, "", {0, h, 0, h}), yawLeft, 1e-15));
    EXPECT_TRUE(quatsNear(read(Tool::Ros, "", {0, 0, h, h}), yawLeft, 1e-15));
    EXPECT_TRUE(quatsNear(read(Tool::Scipy, "", {0, 0, h, h}), yawLeft, 1e-15));
    const auto gltf = gimbal::toToolForms(Tool::Gltf, yawLeft);
    ASSERT_EQ(gltf.size(), 1u);
    ASSERT_TRUE(gltf[0].quaternion);
    const double expected[4] = {0, h, 0, h};
    for (int n = 0; n < 4; ++n) EXPECT_NEAR(gltf[0].values[static_cast<std::size_t>(n)].value, expected[n], 1e-15);
    // A quaternion typed off unit length is normalised.
    EXPECT_TRUE(quatsNear(read(Tool::Gltf, "", {0, 2 * h, 0, 2 * h}), yawLeft, 1e-15));
}

// Every tool, every order, random rotations and rotations at and near the
// lock: what a tool writes reads back as the same rotation.
TEST(Conventions, EveryFormReadsBackAsTheSameRotation) {
    std::mt19937_64 rng(1803);
    std::vector<Quat> rotations;
    for (int n = 0; n < 300; ++n) rotations.push_back(randomUnitQuat(rng));
    for (double offset : {0.0, 1e-9, 1e-6, 1e-3})
        for (const EulerSeq& seq : EulerSeq::all())
            rotations.push_back(gimbal::eulerToQuat(
                seq, {uniform(rng, -3, 3), seq.isProper() ? offset : gimbal::kPi / 2 - offset, uniform(rng, -3, 3)}));
    for (Tool tool : gimbal::allTools()) {
        const auto& c = gimbal::toolConvention(tool);
        std::vector<std::string> variants = c.variants;
        if (variants.empty()) variants.push_back("");
        for (const std::string& variant : variants) {
            SCOPED_TRACE(std::string(c.label) + " " + variant);
            for (const Quat& q : rotations) {
                for (const ToolForm& form : gimbal::toToolForms(tool, q, variant)) {
                    const Quat back = read(tool, form.quaternion ? "" : form.variant, numbers(form));
                    // At the lock a3 is set to 0: ours moves the rotation by at
                    // most 3·kGimbalLockToleranceRad (euler.h); three.js's own
                    // rule, within 4.5e-4 rad of the lock, and Blender's, within
                    // 3.75e-5 rad, by up to 1e-3 rad.
                    const bool wideBand = tool == Tool::ThreeJs || tool == Tool::Blender;
                    const double atLock = wideBand ? 1e-3 : 3.0 * gimbal::kGimbalLockToleranceRad;
                    const double tolerance = form.gimbalLock ? atLock : 1e-12;
                    EXPECT_LT(rotationDistance(back, q), tolerance) << str(q) << " as " << form.code;
                }
            }
        }
    }
}

TEST(Conventions, AnglesAreInEachToolsRanges) {
    std::mt19937_64 rng(360);
    for (int n = 0; n < 500; ++n) {
        const Quat q = randomUnitQuat(rng);
        for (const auto& value : anglesForm(gimbal::toToolForms(Tool::Unity, q)).values) {
            EXPECT_GE(value.value, 0.0);
            EXPECT_LT(value.value, 360.0);
        }
        const auto aero = anglesForm(gimbal::toToolForms(Tool::Aerospace, q)).values;
        EXPECT_GE(aero[0].value, 0.0);
        EXPECT_LT(aero[0].value, 360.0);
        EXPECT_LE(std::abs(aero[1].value), 90.0);
        for (const EulerSeq& seq : EulerSeq::all()) {
            if (!seq.isIntrinsic()) continue;
            const auto eigen = anglesForm(gimbal::toToolForms(Tool::Eigen, q, seq.name())).values;
            EXPECT_GE(eigen[0].value, 0.0);
            EXPECT_LE(eigen[0].value, gimbal::kPi);
            for (const auto& value : eigen) EXPECT_LE(std::abs(value.value), gimbal::kPi);
        }
        const auto unreal = anglesForm(gimbal::toToolForms(Tool::Unreal, q)).values;
        EXPECT_LE(std::abs(unreal[0].value), 90.0);  // Pitch
        EXPECT_EQ(std::string(unreal[0].name), "Pitch");
    }
}

// GLM 0.9.9.8 itself: glm::eulerAngles and the quaternion constructor from
// (pitch, yaw, roll).
TEST(Conventions, GlmFormIsGlmsOwn) {
    std::mt19937_64 rng(998);
    for (int n = 0; n < 1000; ++n) {
        const Quat q = randomUnitQuat(rng);
        const glm::dvec3 glmAngles = glm::eulerAngles(q);
        const auto ours = anglesForm(gimbal::toToolForms(Tool::Glm, q)).values;
        if (std::abs(std::abs(glmAngles.y) - gimbal::kPi / 2) < 1e-6) continue;  // GLM's own loss near the lock
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(ours[static_cast<std::size_t>(k)].value, glmAngles[k], 1e-12) << k;
        const glm::dvec3 angles(uniform(rng, -3, 3), uniform(rng, -1.5, 1.5), uniform(rng, -3, 3));
        EXPECT_TRUE(quatsNear(read(Tool::Glm, "", {angles.x, angles.y, angles.z}), glm::dquat(angles), 1e-15));
    }
}

// Unity, quoted from https://docs.unity3d.com/ScriptReference/Quaternion.Euler.html:
// "Returns a rotation that rotates z degrees around the z axis, x degrees
// around the x axis, and y degrees around the y axis; applied in that order."
// and its example "A rotation 30 degrees around the y-axis:
// Quaternion.Euler(0, 30, 0)"; Transform.eulerAngles
// (https://docs.unity3d.com/ScriptReference/Transform-eulerAngles.html) is the
// same rotation "as Euler angles in degrees", its example
// "transform.eulerAngles = new Vector3(10, yRotation, 0)". Unity is
// left-handed (https://docs.unity3d.com/Manual/QuaternionAndEulerRotationsInUnity.html):
// a positive angle turns clockwise looking along the axis, so y = +90 turns
// Vector3.forward (+z) to Vector3.right (+x).
TEST(ConventionsUnity, DocumentationExamples) {
    const Quat y30 = read(Tool::Unity, "", {0, 30, 0});
    // Unity's y is our up (z); clockwise seen from above is −30° about our z.
    EXPECT_TRUE(quatsNear(gimbal::canonical(y30), gimbal::quatAbout(Axis::Z, degToRad(-30.0)), 1e-15));
    const glm::dmat3 y90 = readMatrix(Tool::Unity, "", {0, 90, 0});
    // forward (our +x) to right (our −y).
    EXPECT_TRUE(vectorsNear(y90 * glm::dvec3(1, 0, 0), {0, -1, 0}, 1e-15));
    // "z, then x, then y": (90, 90, 0) takes right first about x (unchanged),
    // then about y to back (−z in Unity, our −x); the other order would take
    // it up.
    EXPECT_TRUE(vectorsNear(readMatrix(Tool::Unity, "", {90, 90, 0}) * glm::dvec3(0, -1, 0), {-1, 0, 0}, 1e-15));
    // The example's angles read back as written, and −10 as 350.
    const auto example = anglesForm(gimbal::toToolForms(Tool::Unity, read(Tool::Unity, "", {10, 5, 0}))).values;
    EXPECT_NEAR(example[0].value, 10.0, 1e-12);
    EXPECT_NEAR(example[1].value, 5.0, 1e-12);
    EXPECT_NEAR(example[2].value, 0.0, 1e-12);
    const auto negative = anglesForm(gimbal::toToolForms(Tool::Unity, read(Tool::Unity, "", {-10, 0, 0}))).values;
    EXPECT_NEAR(negative[0].value, 350.0, 1e-12);
}

// Unreal, quoted from
// https://dev.epicgames.com/documentation/en-us/unreal-engine/API/Runtime/Core/Math/TRotator:
// "All rotation values are stored in degrees. The angles are interpreted as
// intrinsic rotations applied in the order Yaw, then Pitch, then Roll. I.e.,
// an object would be rotated first by the specified yaw around its up axis
// (with positive angles interpreted as clockwise when viewed from above,
// along -Z), then pitched around its (new) right axis (with positive angles
// interpreted as 'nose up', i.e. clockwise when viewed along +Y), and then
// finally rolled around its (final) forward axis (with positive angles
// interpreted as clockwise rotations when viewed along +X)." Unreal's axes:
// X forward, Y right, Z up (left-handed); FRotator(Pitch, Yaw, Roll).
TEST(ConventionsUnreal, DocumentationExamples) {
    const glm::dvec3 forward(1, 0, 0), right(0, -1, 0), up(0, 0, 1);
    // Yaw 90: clockwise from above, forward turns to the right.
    EXPECT_TRUE(vectorsNear(readMatrix(Tool::Unreal, "", {0, 90, 0}) * forward, right, 1e-15));
    // Pitch 90: nose up.
    EXPECT_TRUE(vectorsNear(readMatrix(Tool::Unreal, "", {90, 0, 0}) * forward, up, 1e-15));
    // Roll 90: clockwise seen along +X (from behind), the right wing goes down.
    EXPECT_TRUE(vectorsNear(readMatrix(Tool::Unreal, "", {0, 0, 90}) * right, -up, 1e-15));
    // Yaw first, then pitch about the new right axis: FRotator(30, 90, 0)
    // looks right and 30° up.
    EXPECT_TRUE(vectorsNear(readMatrix(Tool::Unreal, "", {30, 90, 0}) * forward,
                            {0, -std::cos(degToRad(30.0)), std::sin(degToRad(30.0))}, 1e-15));
    // Then roll about the final forward axis: FRotator(0, 90, 90) turns the
    // body's right to backward (the yaw), then down (the roll).
    EXPECT_TRUE(vectorsNear(readMatrix(Tool::Unreal, "", {0, 90, 90}) * right, -up, 1e-15));
}

// Unreal's yaw, pitch, roll are the aerospace heading, elevation and bank:
// stated in other axes (Unreal: z up, left-handed; NED: z down), the same
// numbers must give the same orientation.
TEST(ConventionsUnreal, SameNumbersAsAerospaceYawPitchRoll) {
    std::mt19937_64 rng(1151);
    for (int n = 0; n < 200; ++n) {
        const double yaw = uniform(rng, -180, 180), pitch = uniform(rng, -90, 90), roll = uniform(rng, -180, 180);
        EXPECT_LT(
            rotationDistance(read(Tool::Unreal, "", {pitch, yaw, roll}), read(Tool::Aerospace, "", {yaw, pitch, roll})),
            1e-13);
    }
}

// docs/conventions.md's formulas in our own axes (x forward, y left, z up),
// each checked here as written there.
TEST(Conventions, DocumentedFormulasInOurAxes) {
    std::mt19937_64 rng(2026);
    const auto ours = [](const char* seq, double a1, double a2, double a3) {
        return gimbal::eulerToQuat(*EulerSeq::parse(seq), {a1, a2, a3});
    };
    for (int n = 0; n < 200; ++n) {
        const double a = uniform(rng, -3.1, 3.1), b = uniform(rng, -3.1, 3.1), c = uniform(rng, -3.1, 3.1);
        const double x = deg(a), y = deg(b), z = deg(c);
        // three.js 'ABC' (x, y, z) is our intrinsic σ(A)σ(B)σ(C), σ: X → Y, Y → Z, Z → X
        // (three's X is our y, its Y our z, its Z our x), each angle its own letter's.
        EXPECT_LT(rotationDistance(read(Tool::ThreeJs, "XYZ", {a, b, c}), ours("YZX", a, b, c)), 1e-14);
        EXPECT_LT(rotationDistance(read(Tool::ThreeJs, "ZYX", {a, b, c}), ours("XZY", c, b, a)), 1e-14);
        EXPECT_LT(rotationDistance(read(Tool::ThreeJs, "YXZ", {a, b, c}), ours("ZYX", b, a, c)), 1e-14);
        // Unity (x, y, z) is our intrinsic ZYX(−y, x, −z); Unreal (Pitch, Yaw,
        // Roll) and aerospace (ψ, θ, φ) are ZYX(−Yaw, −Pitch, Roll), ZYX(−ψ, −θ, φ).
        EXPECT_LT(rotationDistance(read(Tool::Unity, "", {x, y, z}), ours("ZYX", -b, a, -c)), 1e-13);
        EXPECT_LT(rotationDistance(read(Tool::Unreal, "", {x, y, z}), ours("ZYX", -b, -a, c)), 1e-13);
        EXPECT_LT(rotationDistance(read(Tool::Aerospace, "", {x, y, z}), ours("ZYX", -a, -b, c)), 1e-13);
        // So Unity (x, y, z) is Unreal (Pitch, Yaw, Roll) = (−x, y, −z).
        EXPECT_LT(rotationDistance(read(Tool::Unity, "", {x, y, z}), read(Tool::Unreal, "", {-x, y, -z})), 1e-13);
        // Blender 'ABC' (x, y, z) is our extrinsic abc; GLM (pitch, yaw, roll) our xyz.
        EXPECT_LT(rotationDistance(read(Tool::Blender, "ZXY", {a, b, c}), ours("zxy", c, a, b)), 1e-14);
        EXPECT_LT(rotationDistance(read(Tool::Glm, "", {a, b, c}), ours("xyz", a, b, c)), 1e-14);
        // glTF and three.js quaternions [x, y, z, w] are ours (w, z, x, y).
        const Quat q = randomUnitQuat(rng);
        EXPECT_TRUE(quatsNear(read(Tool::Gltf, "", {q.x, q.y, q.z, q.w}), Quat(q.w, q.z, q.x, q.y), 1e-15));
    }
}

// Blender writes, of the two solutions, the one with the smaller
// |x| + |y| + |z| (mat3_normalized_to_eulO): extrinsic xyz (3, 0.2, 3) rad
// reads back as (3 − π, π − 0.2, 3 − π), its middle angle beyond ±π/2.
TEST(Conventions, BlenderWritesTheSmallerOfTwoSolutions) {
    const Quat q = read(Tool::Blender, "XYZ", {3.0, 0.2, 3.0});
    const ToolForm blender = anglesForm(gimbal::toToolForms(Tool::Blender, q, "XYZ"));
    EXPECT_NEAR(blender.values[0].value, 3.0 - gimbal::kPi, 1e-12);
    EXPECT_NEAR(blender.values[1].value, gimbal::kPi - 0.2, 1e-12);
    EXPECT_NEAR(blender.values[2].value, 3.0 - gimbal::kPi, 1e-12);
    // Where the usual solution is the smaller, it is the one written.
    const ToolForm small =
        anglesForm(gimbal::toToolForms(Tool::Blender, read(Tool::Blender, "ZYX", {0.1, -0.5, 1.0}), "ZYX"));
    EXPECT_NEAR(small.values[0].value, 0.1, 1e-12);
    EXPECT_NEAR(small.values[1].value, -0.5, 1e-12);
    EXPECT_NEAR(small.values[2].value, 1.0, 1e-12);
    // Within 3.75e-5 rad of the lock the last-applied angle is 0.
    const ToolForm lock = anglesForm(
        gimbal::toToolForms(Tool::Blender, read(Tool::Blender, "XYZ", {0.3, gimbal::kPi / 2 - 1e-5, 0.2}), "XYZ"));
    EXPECT_TRUE(lock.gimbalLock);
    EXPECT_EQ(lock.values[2].value, 0.0);
}

TEST(Conventions, LockIsReportedInTheToolsOwnWay) {
    // three.js: the middle angle within 4.5e-4 rad of ±π/2 (|m13| ≥ 0.9999999) locks.
    const Quat nearLock = gimbal::fromTool(Tool::ThreeJs, "XYZ", {0.3, gimbal::kPi / 2 - 1e-4, 0.2}).value();
    const ToolForm three = anglesForm(gimbal::toToolForms(Tool::ThreeJs, nearLock, "XYZ"));
    EXPECT_TRUE(three.gimbalLock);
    EXPECT_EQ(three.values[2].value, 0.0);
    EXPECT_NEAR(three.values[0].value, 0.5, 1e-4);
    // Ours (here scipy's form, in three's axes) locks only within 4e-9 rad,
    // so it keeps both angles.
    const ToolForm scipy =
        anglesForm(gimbal::toToolForms(Tool::Scipy, gimbal::toToolAxes(Tool::ThreeJs, nearLock), "XYZ"));
    EXPECT_FALSE(scipy.gimbalLock);
    EXPECT_NEAR(scipy.values[2].value, 0.2, 1e-9);
}

TEST(Conventions, BadInputNamesTheValue) {
    const auto error = [](Tool tool, const std::string& variant, const std::vector<double>& values) {
        const auto q = gimbal::fromTool(tool, variant, values);
        EXPECT_FALSE(q.ok());
        return q.ok() ? std::string() : q.error();
    };
    EXPECT_EQ(error(Tool::Unity, "", {1, 2}), "unity: expected 3 angles (x, y, z in deg), got 2 numbers");
    EXPECT_EQ(error(Tool::Ros, "", {1, 2, 3, 4, 5}),
              "ros: expected 3 angles (roll, pitch, yaw in rad) or 4 quaternion numbers (x, y, z, w), got 5 numbers");
    EXPECT_EQ(error(Tool::Gltf, "", {0, 0, 0}), "gltf: expected 4 quaternion numbers (x, y, z, w), got 3 numbers");
    EXPECT_EQ(error(Tool::Unreal, "", {0, NAN, 0}), "unreal: Yaw: nan is not a finite number");
    EXPECT_EQ(error(Tool::Gltf, "", {0, 0, 0, 0}),
              "gltf: quaternion (x, y, z, w) = (0, 0, 0, 0) has norm 0 and is not a rotation");
    EXPECT_EQ(error(Tool::ThreeJs, "XYX", {0, 0, 0}),
              "threejs: unknown order \"XYX\"; expected one of XYZ, YXZ, ZXY, ZYX, YZX, XZY");
    EXPECT_EQ(error(Tool::Unity, "ZXY", {0, 0, 0}), "unity has one convention and takes no order (\"ZXY\" given)");
    EXPECT_EQ(error(Tool::Eigen, "xyz", {0, 0, 0}).rfind("eigen: unknown order \"xyz\"; expected one of XYZ,", 0), 0u);
}

// DESIGN.md's reference from scipy: XYZ (10°, 20°, 30°) is
// (w, x, y, z) = (0.943714, 0.127679, 0.144878, 0.268536), and Eigen's
// AngleAxis product in the same order is the same rotation.
TEST(Conventions, DesignReferenceValue) {
    const std::vector<double> anglesRad = {degToRad(10.0), degToRad(20.0), degToRad(30.0)};
    const Quat expected(0.943714, 0.127679, 0.144878, 0.268536);
    EXPECT_TRUE(quatsNear(gimbal::canonical(read(Tool::Scipy, "XYZ", anglesRad)), expected, 1e-6));
    EXPECT_TRUE(quatsNear(gimbal::canonical(read(Tool::Eigen, "XYZ", anglesRad)), expected, 1e-6));
}

}  // namespace
