// Unit tests of describeFrame: how the picture is split into the two views
// and the panel strip (side by side, stacked in portrait, the panel's
// height), what the Euler view shows at and away from gimbal lock (the
// lock flag and sentence, the rings' colours, the lost-direction arrow), and
// what the quaternion view shows round its sword (its world axes, the
// rotation axis and the θ arc).

#include "scene/frame.h"

#include "core/angles.h"
#include "core/lock.h"
#include "core/quaternion.h"
#include "scene/scene_json.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <ostream>
#include <string>
#include <vector>

namespace glm {
// So that failed viewport comparisons print their numbers.
inline std::ostream& operator<<(std::ostream& out, const ivec4& v) {
    return out << "{" << v.x << ", " << v.y << ", " << v.z << ", " << v.w << "}";
}
inline std::ostream& operator<<(std::ostream& out, const vec4& v) {
    return out << "(" << v.x << ", " << v.y << ", " << v.z << ", " << v.w << ")";
}
}  // namespace glm

namespace gimbal {
namespace {

// The palette as numbers, not as the code's own functions: a colour that
// changes must change here too, on purpose.
const glm::vec4 kRingX(0.93f, 0.30f, 0.27f, 1.0f);
const glm::vec4 kRingY(0.38f, 0.80f, 0.33f, 1.0f);
const glm::vec4 kRingZ(0.30f, 0.52f, 0.96f, 1.0f);
const glm::vec4 kWarning(1.0f, 0.62f, 0.10f, 1.0f);

FrameOptions options(int width, int height, bool showPanel = false, int panelHeight = 0) {
    FrameOptions o;
    o.width = width;
    o.height = height;
    o.showPanel = showPanel;
    o.panelHeight = panelHeight;
    return o;
}

int bottomOf(const glm::ivec4& r) { return r.y + r.w; }
int rightOf(const glm::ivec4& r) { return r.x + r.z; }

bool overlap(const glm::ivec4& a, const glm::ivec4& b) {
    return a.x < rightOf(b) && b.x < rightOf(a) && a.y < bottomOf(b) && b.y < bottomOf(a);
}

// The colours of the items of one mesh kind, in the order they were added.
std::vector<glm::vec4> colorsOf(const ViewDescription& view, MeshKind mesh) {
    std::vector<glm::vec4> colors;
    for (const DrawItem& item : view.items)
        if (item.mesh == mesh) colors.push_back(item.color);
    return colors;
}

int countOf(const ViewDescription& view, MeshKind mesh) {
    return static_cast<int>(std::count_if(view.items.begin(), view.items.end(),
                                          [mesh](const DrawItem& item) { return item.mesh == mesh; }));
}

// The one item of `mesh`'s colour; fails the test when there is not exactly one.
glm::vec4 onlyColorOf(const ViewDescription& view, MeshKind mesh) {
    const std::vector<glm::vec4> colors = colorsOf(view, mesh);
    EXPECT_EQ(colors.size(), 1u) << "items of mesh kind " << static_cast<int>(mesh);
    return colors.empty() ? glm::vec4(-1.0f) : colors.front();
}

// Colours are worked out in float from mixes; a thousandth is far below any
// visible difference and far above round-off.
::testing::AssertionResult sameColor(const glm::vec4& actual, const glm::vec4& expected) {
    if (glm::length(actual - expected) < 1e-3f) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "colour " << actual << ", expected " << expected;
}

Scene sceneAt(const char* sequence, double alphaDeg, double betaDeg, double gammaDeg) {
    Scene scene;
    const auto seq = EulerSeq::parse(sequence);
    EXPECT_TRUE(seq.has_value()) << sequence;
    if (seq) scene.sequence = *seq;
    scene.eulerDeg = {alphaDeg, betaDeg, gammaDeg};
    return scene;
}

// Where the label `text` is; fails the test when there is none.
glm::vec3 labelAt(const ViewDescription& view, const std::string& text) {
    for (const Label& label : view.labels)
        if (label.text == text) return label.positionWorld;
    ADD_FAILURE() << "no label \"" << text << "\"";
    return glm::vec3(0.0f);
}

// A point as seen from the plane of the ring drawn as `ring`: its distance
// from the pivot within the plane (x) and its distance from the plane (y).
glm::vec2 inRingPlane(const ViewDescription& view, MeshKind ring, const glm::vec3& at) {
    for (const DrawItem& item : view.items) {
        if (item.mesh != ring) continue;
        const glm::vec3 normal = glm::normalize(glm::vec3(item.transform[2]));
        const float off = glm::dot(at, normal);
        return {glm::length(at - off * normal), std::abs(off)};
    }
    ADD_FAILURE() << "no ring of mesh kind " << static_cast<int>(ring);
    return glm::vec2(-1.0f);
}

// A ring's label lies just outside the outer ring (0.14 beyond its radius)
// over a point of the ring's own plane, lifted 0.2 off it.
::testing::AssertionResult labelsRing(const ViewDescription& view, MeshKind ring, const glm::vec3& at) {
    const glm::vec2 parts = inRingPlane(view, ring, at);
    if (std::abs(parts.x - (kRingRadius[0] + 0.14f)) < 1e-4f && std::abs(parts.y - 0.2f) < 1e-4f)
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "in the ring's plane at " << parts.x << ", " << parts.y << " off it";
}

bool hasLabel(const ViewDescription& view, const std::string& text) {
    return std::any_of(view.labels.begin(), view.labels.end(), [&](const Label& label) { return label.text == text; });
}

// --- Layout ---------------------------------------------------------------

TEST(FrameLayout, LandscapePutsTheViewsSideBySideAcrossTheWidth) {
    const FrameDescription frame = describeFrame(Scene{}, options(1280, 720));
    EXPECT_EQ(frame.euler.viewport, glm::ivec4(0, 0, 640, 720));
    EXPECT_EQ(frame.quat.viewport, glm::ivec4(640, 0, 640, 720));
    EXPECT_EQ(frame.panel.w, 0) << "no panel strip unless showPanel";
}

TEST(FrameLayout, PortraitStacksEulerAboveQuaternion) {
    const FrameDescription frame = describeFrame(Scene{}, options(720, 1280));
    EXPECT_EQ(frame.euler.viewport, glm::ivec4(0, 0, 720, 640));
    EXPECT_EQ(frame.quat.viewport, glm::ivec4(0, 640, 720, 640));
}

TEST(FrameLayout, PortraitWithThePanelStacksTheViewsOverTheHeightAboveIt) {
    const FrameDescription frame = describeFrame(Scene{}, options(720, 1280, true));
    const int viewHeight = frame.panel.y;
    ASSERT_GT(viewHeight, 720) << "the area above the panel should still be taller than wide";
    EXPECT_EQ(frame.euler.viewport, glm::ivec4(0, 0, 720, viewHeight / 2));
    EXPECT_EQ(frame.quat.viewport, glm::ivec4(0, viewHeight / 2, 720, viewHeight - viewHeight / 2));
    EXPECT_EQ(bottomOf(frame.quat.viewport), frame.panel.y);
}

TEST(FrameLayout, AnAreaAsTallAsWideStaysSideBySide) {
    // Only an area taller than wide is stacked.
    const FrameDescription frame = describeFrame(Scene{}, options(720, 720));
    EXPECT_EQ(frame.euler.viewport, glm::ivec4(0, 0, 360, 720));
    EXPECT_EQ(frame.quat.viewport, glm::ivec4(360, 0, 360, 720));
}

TEST(FrameLayout, TheLayoutFollowsTheAreaAboveThePanelNotTheWholeImage) {
    // 1000×1100 is taller than wide, but a 500 px panel leaves 1000×600.
    const FrameDescription frame = describeFrame(Scene{}, options(1000, 1100, true, 500));
    EXPECT_EQ(frame.euler.viewport, glm::ivec4(0, 0, 500, 600));
    EXPECT_EQ(frame.quat.viewport, glm::ivec4(500, 0, 500, 600));
}

TEST(FrameLayout, ThePanelStripIsAtTheBottomWithTheRequestedHeight) {
    const FrameDescription frame = describeFrame(Scene{}, options(1280, 720, true, 300));
    EXPECT_EQ(frame.panel, glm::ivec4(0, 420, 1280, 300));
    EXPECT_EQ(frame.euler.viewport, glm::ivec4(0, 0, 640, 420));
    EXPECT_EQ(frame.quat.viewport, glm::ivec4(640, 0, 640, 420));
}

TEST(FrameLayout, PanelHeightZeroKeepsTheDefaultRule) {
    // 36% of 720 px, inside [150 px × uiScale, half the height].
    EXPECT_EQ(describeFrame(Scene{}, options(1280, 720, true)).panel, glm::ivec4(0, 461, 1280, 259));
    // At a large UI scale the lower bound wins, but never more than half.
    FrameOptions big = options(1280, 720, true);
    big.uiScale = 2.0f;
    EXPECT_EQ(describeFrame(Scene{}, big).panel.w, 300);
    big.uiScale = 4.0f;
    EXPECT_EQ(describeFrame(Scene{}, big).panel.w, 360);
}

TEST(FrameLayout, APanelHeightIsIgnoredWithoutThePanelAndCappedAtTheImage) {
    EXPECT_EQ(describeFrame(Scene{}, options(1280, 720, false, 300)).panel.w, 0);
    const FrameDescription all = describeFrame(Scene{}, options(1280, 720, true, 5000));
    EXPECT_EQ(all.panel, glm::ivec4(0, 0, 1280, 720));
}

TEST(FrameLayout, ViewsTileTheAreaAboveThePanelWithoutOverlap) {
    struct Case {
        int width, height;
        bool showPanel;
        int panelHeight;
    };
    const Case cases[] = {{1280, 720, false, 0},  {1280, 720, true, 0},   {1281, 721, true, 0}, {720, 1280, false, 0},
                          {720, 1280, true, 0},   {721, 1281, true, 333}, {480, 270, true, 0},  {16, 16, true, 0},
                          {640, 2000, true, 200}, {3840, 2160, true, 700}};
    for (const Case& c : cases) {
        SCOPED_TRACE(std::to_string(c.width) + "x" + std::to_string(c.height) + (c.showPanel ? " panel " : " ") +
                     std::to_string(c.panelHeight));
        const FrameDescription f = describeFrame(Scene{}, options(c.width, c.height, c.showPanel, c.panelHeight));
        const glm::ivec4 e = f.euler.viewport;
        const glm::ivec4 q = f.quat.viewport;
        EXPECT_FALSE(overlap(e, q)) << e << " and " << q;
        EXPECT_FALSE(overlap(e, f.panel)) << e << " and panel " << f.panel;
        EXPECT_FALSE(overlap(q, f.panel)) << q << " and panel " << f.panel;
        // The panel strip spans the width at the bottom.
        EXPECT_EQ(f.panel.x, 0);
        EXPECT_EQ(f.panel.z, c.width);
        EXPECT_EQ(bottomOf(f.panel), c.height);
        if (c.showPanel && c.panelHeight > 0) {
            EXPECT_EQ(f.panel.w, c.panelHeight);
        }
        // Together the views cover the area above it exactly.
        EXPECT_EQ(e.z * e.w + q.z * q.w, c.width * f.panel.y);
        EXPECT_EQ(std::max(rightOf(e), rightOf(q)), c.width);
        EXPECT_EQ(std::max(bottomOf(e), bottomOf(q)), f.panel.y);
        EXPECT_EQ(e.x, 0);
        EXPECT_EQ(e.y, 0);
    }
}

// --- What the Euler view shows --------------------------------------------

TEST(FrameEulerView, AtTheXyzLockTheFrameSaysSoAndNamesAlphaAndGamma) {
    const FrameDescription frame = describeFrame(sceneAt("XYZ", 20.0, 90.0, 30.0), FrameOptions{});
    EXPECT_TRUE(frame.euler.atLock);
    EXPECT_TRUE(frame.euler.showLockMeter);
    EXPECT_NEAR(frame.euler.lockDistanceDeg, 0.0, 1e-6);
    const std::string& sentence = frame.euler.lockSentence;
    ASSERT_FALSE(sentence.empty());
    EXPECT_NE(sentence.find("α"), std::string::npos) << sentence;
    EXPECT_NE(sentence.find("γ"), std::string::npos) << sentence;
    EXPECT_NE(sentence.find("β = 90.0°"), std::string::npos) << sentence;
}

// The aerospace names follow the body axis each angle turns about: roll x,
// pitch y, yaw z; a proper sequence, whose first and third axes are one,
// keeps α, β, γ, and so does every sequence by default.
TEST(FrameAngleNames, AerospaceNamesFollowTheAxesTurnedAbout) {
    const auto names = [](const char* seq, AngleNames kind) {
        const EulerSeq sequence = *EulerSeq::parse(seq);
        return std::string(angleName(sequence, kind, 0)) + " " + angleName(sequence, kind, 1) + " " +
               angleName(sequence, kind, 2);
    };
    EXPECT_EQ(names("ZYX", AngleNames::Aerospace), "yaw pitch roll");
    EXPECT_EQ(names("xyz", AngleNames::Aerospace), "roll pitch yaw");
    EXPECT_EQ(names("XYZ", AngleNames::Aerospace), "roll pitch yaw");
    EXPECT_EQ(names("YXZ", AngleNames::Aerospace), "pitch roll yaw");
    EXPECT_EQ(names("ZXZ", AngleNames::Aerospace), "α β γ");
    EXPECT_EQ(names("ZYX", AngleNames::Greek), "α β γ");
    EXPECT_TRUE(aerospaceNamed(*EulerSeq::parse("zyx"), AngleNames::Aerospace));
    EXPECT_FALSE(aerospaceNamed(*EulerSeq::parse("zyz"), AngleNames::Aerospace));
}

// The Euler view's readout: one line of α, β, γ, or one aligned line per
// named angle; the lock's sentence and hint use the same names.
TEST(FrameAngleNames, TheEulerViewsReadoutAndSentencesUseTheNames) {
    Scene scene;
    scene.sequence = *EulerSeq::parse("ZYX");
    scene.eulerDeg = {-179.9, -89.9, 30.0};
    EXPECT_EQ(describeFrame(scene, options(1280, 720)).euler.readout,
              (std::vector<std::string>{"α -179.9°   β -89.9°   γ 30.0°"}));
    scene.angleNames = AngleNames::Aerospace;
    const FrameDescription named = describeFrame(scene, options(1280, 720));
    EXPECT_EQ(named.euler.readout, (std::vector<std::string>{"yaw   -179.9°", "pitch  -89.9°", "roll    30.0°"}));
    EXPECT_EQ(named.euler.lockSentence,
              "pitch is 0.1° from the lock: yaw and roll turn the sword about nearly the same axis.");
    scene.eulerDeg = {0.0, 0.0, 0.0};
    EXPECT_EQ(describeFrame(scene, options(1280, 720)).euler.lockHint,
              "Bring pitch to ±90°: two rings fall into one plane, and yaw and roll turn the sword about the same "
              "axis. F1 lists the keys.");
    scene.model = "builtin:aircraft";
    EXPECT_EQ(describeFrame(scene, options(1280, 720)).euler.lockHint,
              "Bring pitch to ±90°: two rings fall into one plane, and yaw and roll turn the aircraft about the same "
              "axis. F1 lists the keys.");
    EXPECT_STREQ(bodyName(scene), "aircraft");
    scene.model = "models/plane.glb";
    EXPECT_STREQ(bodyName(scene), "sword") << "a model file is not the built-in aircraft";
}

TEST(FrameEulerView, AtTheLockTheOuterAndMiddleRingsTakeTheWarningColour) {
    const FrameDescription frame = describeFrame(sceneAt("XYZ", 20.0, 90.0, 30.0), FrameOptions{});
    EXPECT_TRUE(sameColor(onlyColorOf(frame.euler, MeshKind::RingOuter), kWarning));
    EXPECT_TRUE(sameColor(onlyColorOf(frame.euler, MeshKind::RingMiddle), kWarning));
    // The inner ring keeps its axis colour (z for XYZ).
    EXPECT_TRUE(sameColor(onlyColorOf(frame.euler, MeshKind::RingInner), kRingZ));
}

TEST(FrameEulerView, NearTheLockTheTintIsPartial) {
    // 10° from the lock: tinted, but not yet the full warning colour.
    const FrameDescription frame = describeFrame(sceneAt("XYZ", 0.0, 80.0, 0.0), FrameOptions{});
    EXPECT_FALSE(frame.euler.atLock);
    const glm::vec4 outer = onlyColorOf(frame.euler, MeshKind::RingOuter);
    EXPECT_FALSE(sameColor(outer, kRingX));
    EXPECT_FALSE(sameColor(outer, kWarning));
    EXPECT_FALSE(frame.euler.lockSentence.empty()) << "15° or closer should be explained";
}

TEST(FrameEulerView, AtTheLockTheLostDirectionIsShownAsTwoArrows) {
    const FrameDescription frame = describeFrame(sceneAt("XYZ", 20.0, 90.0, 30.0), FrameOptions{});
    EXPECT_EQ(countOf(frame.euler, MeshKind::Arrow), 2) << "one arrow each way along the lost direction";
    EXPECT_TRUE(hasLabel(frame.euler, "cannot turn about this axis"));
}

TEST(FrameEulerView, AtIdentityThereIsNoArrowNoTintAndNoSentence) {
    const FrameDescription frame = describeFrame(sceneAt("XYZ", 0.0, 0.0, 0.0), FrameOptions{});
    EXPECT_FALSE(frame.euler.atLock);
    EXPECT_TRUE(frame.euler.lockSentence.empty()) << frame.euler.lockSentence;
    EXPECT_EQ(countOf(frame.euler, MeshKind::Arrow), 0);
    EXPECT_FALSE(hasLabel(frame.euler, "cannot turn about this axis"));
    EXPECT_EQ(countOf(frame.quat, MeshKind::Arrow), 0) << "no rotation axis for a zero angle";
    EXPECT_TRUE(sameColor(onlyColorOf(frame.euler, MeshKind::RingOuter), kRingX));
    EXPECT_TRUE(sameColor(onlyColorOf(frame.euler, MeshKind::RingMiddle), kRingY));
    EXPECT_TRUE(sameColor(onlyColorOf(frame.euler, MeshKind::RingInner), kRingZ));
}

TEST(FrameEulerView, WithoutTheLockMeterTheRingsAreNotTinted) {
    Scene scene = sceneAt("XYZ", 20.0, 90.0, 30.0);
    scene.view.showLockMeter = false;
    const FrameDescription frame = describeFrame(scene, FrameOptions{});
    EXPECT_FALSE(frame.euler.showLockMeter);
    EXPECT_TRUE(sameColor(onlyColorOf(frame.euler, MeshKind::RingOuter), kRingX));
}

TEST(FrameEulerView, ForAnExtrinsicSequenceTheOuterRingIsTheLastAxis) {
    // Extrinsic xyz is Rz·Ry·Rx: z turns everything, so it is the outer ring.
    const FrameDescription frame = describeFrame(sceneAt("xyz", 0.0, 0.0, 0.0), FrameOptions{});
    EXPECT_TRUE(sameColor(onlyColorOf(frame.euler, MeshKind::RingOuter), kRingZ));
    EXPECT_TRUE(sameColor(onlyColorOf(frame.euler, MeshKind::RingMiddle), kRingY));
    EXPECT_TRUE(sameColor(onlyColorOf(frame.euler, MeshKind::RingInner), kRingX));
    // And the labels say so: z is the sequence's 3rd axis, x its 1st.
    EXPECT_TRUE(labelsRing(frame.euler, MeshKind::RingOuter, labelAt(frame.euler, "3rd Z")));
    EXPECT_TRUE(labelsRing(frame.euler, MeshKind::RingInner, labelAt(frame.euler, "1st X")));
}

// --- Rings: colours by order, labels, and the colours of the right view ----

TEST(FrameRings, InAProperSequenceTheThreeRingsHaveThreeColours) {
    // ZXZ turns the outer and the inner ring about z; colours by axis made
    // them the same blue.
    for (const char* sequence : {"ZXZ", "zxz", "XYX", "YZY"}) {
        for (const Palette palette : {Palette::Standard, Palette::Safe}) {
            SCOPED_TRACE(std::string(sequence) + " " + kPaletteNames.nameOf(palette));
            Scene scene = sceneAt(sequence, 10.0, 45.0, 20.0);
            scene.view.palette = palette;
            const FrameDescription frame = describeFrame(scene, FrameOptions{});
            const glm::vec4 outer = onlyColorOf(frame.euler, MeshKind::RingOuter);
            const glm::vec4 middle = onlyColorOf(frame.euler, MeshKind::RingMiddle);
            const glm::vec4 inner = onlyColorOf(frame.euler, MeshKind::RingInner);
            EXPECT_FALSE(sameColor(outer, middle));
            EXPECT_FALSE(sameColor(outer, inner));
            EXPECT_FALSE(sameColor(middle, inner));
        }
    }
}

TEST(FrameRings, ARingsColourIsThatOfItsAngle) {
    // The ring α turns has the first colour: the outer ring for intrinsic
    // ZXZ, the inner one for extrinsic zxz.
    for (const Palette palette : {Palette::Standard, Palette::Safe}) {
        SCOPED_TRACE(kPaletteNames.nameOf(palette));
        const PaletteColors& colors = paletteColors(palette);
        Scene scene = sceneAt("ZXZ", 10.0, 45.0, 20.0);
        scene.view.palette = palette;
        FrameDescription frame = describeFrame(scene, FrameOptions{});
        EXPECT_TRUE(sameColor(onlyColorOf(frame.euler, MeshKind::RingOuter), colors.rings[0]));
        EXPECT_TRUE(sameColor(onlyColorOf(frame.euler, MeshKind::RingMiddle), colors.rings[1]));
        EXPECT_TRUE(sameColor(onlyColorOf(frame.euler, MeshKind::RingInner), colors.rings[2]));
        scene.sequence = *EulerSeq::parse("zxz");
        frame = describeFrame(scene, FrameOptions{});
        EXPECT_TRUE(sameColor(onlyColorOf(frame.euler, MeshKind::RingOuter), colors.rings[2]));
        EXPECT_TRUE(sameColor(onlyColorOf(frame.euler, MeshKind::RingInner), colors.rings[0]));
    }
}

TEST(FrameRings, EachRingIsLabelledWithItsPlaceInTheSequenceAndItsAxis) {
    struct Case {
        const char* sequence;
        const char* outer;
        const char* middle;
        const char* inner;
    };
    // Intrinsic ABC: the outer ring is the 1st rotation (R = R_A·R_B·R_C, the
    // body's axes move); extrinsic abc = R_C·R_B·R_A: the 1st rotation, about
    // a fixed axis, is the inner ring's.
    const Case cases[] = {
        {"XYZ", "1st X", "2nd Y", "3rd Z"},
        {"xyz", "3rd Z", "2nd Y", "1st X"},
        {"ZXZ", "1st Z", "2nd X", "3rd Z"},
        {"zyx", "3rd X", "2nd Y", "1st Z"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.sequence);
        const FrameDescription frame = describeFrame(sceneAt(c.sequence, 10.0, 30.0, 20.0), FrameOptions{});
        const char* names[3] = {c.outer, c.middle, c.inner};
        constexpr MeshKind kRings[3] = {MeshKind::RingOuter, MeshKind::RingMiddle, MeshKind::RingInner};
        for (int k = 0; k < 3; ++k) {
            SCOPED_TRACE(names[k]);
            EXPECT_TRUE(labelsRing(frame.euler, kRings[k], labelAt(frame.euler, names[k])));
        }
    }
}

TEST(FrameRings, RingLabelsStayApartOnTheScreenAndOffThePins) {
    // At the lock two rings share a plane; their labels must not share a
    // place on the screen, and none sits on its ring's pins.
    for (const char* name : {"XYZ", "ZXZ", "xyz", "YXZ"}) {
        for (const double fromLockDeg : {0.0, 20.0, 60.0}) {
            SCOPED_TRACE(std::string(name) + ", " + std::to_string(fromLockDeg) + "° from the lock");
            const EulerSeq sequence = *EulerSeq::parse(name);
            const double beta = sequence.isProper() ? fromLockDeg : 90.0 - fromLockDeg;
            const FrameDescription frame = describeFrame(sceneAt(name, 10.0, beta, 25.0), FrameOptions{});
            const LockAnalysis lock = analyseLock(sequence, glm::dvec3(degToRad(10.0), degToRad(beta), degToRad(25.0)));
            const glm::mat3 toCamera(frame.euler.view);
            std::vector<glm::vec2> onScreen;
            for (int k = 0; k < 3; ++k) {
                const GimbalRing& ring = lock.rings[static_cast<std::size_t>(k)];
                const std::string text =
                    std::string(ordinalName(ringAngleIndex(sequence, k))) + " " + axisLetter(ring.axis);
                const glm::vec3 at = labelAt(frame.euler, text);
                onScreen.emplace_back(toCamera * at);
                const float cosine = glm::dot(glm::normalize(at), glm::normalize(glm::vec3(ring.axisWorld)));
                EXPECT_LE(std::abs(cosine), std::cos(glm::radians(30.0f)) + 1e-5f) << text << " is on its pins";
            }
            for (std::size_t i = 0; i < 3; ++i)
                for (std::size_t j = i + 1; j < 3; ++j) EXPECT_GE(glm::length(onScreen[i] - onScreen[j]), 0.8f);
        }
    }
}

TEST(FrameRings, TheRotationAxisHasAColourOfItsOwnNotTheHiltsBrass) {
    // The guard and pommel's base colour (docs/sword.md).
    const glm::vec3 brass(0.95f, 0.70f, 0.26f);
    for (const Palette palette : {Palette::Standard, Palette::Safe}) {
        SCOPED_TRACE(kPaletteNames.nameOf(palette));
        Scene scene = sceneAt("XYZ", 0.0, 0.0, 0.0);
        scene.quatState = Quat(std::cos(0.3), std::sin(0.3), 0.0, 0.0);
        scene.view.palette = palette;
        const FrameDescription frame = describeFrame(scene, FrameOptions{});
        const glm::vec4 arrow = onlyColorOf(frame.quat, MeshKind::Arrow);
        const PaletteColors& colors = paletteColors(palette);
        EXPECT_TRUE(sameColor(arrow, colors.rotationAxis));
        EXPECT_GT(glm::length(glm::vec3(arrow) - brass), 0.3f) << arrow;
        // Nor that of anything else in the right view.
        EXPECT_GT(glm::length(arrow - colors.rightTrail), 0.3f) << arrow;
        EXPECT_GT(glm::length(arrow - colors.lostDirection), 0.3f) << arrow;
    }
}

TEST(FrameRings, TheSafePaletteTintsTheRingsWithItsOwnWarning) {
    Scene scene = sceneAt("XYZ", 20.0, 90.0, 30.0);
    scene.view.palette = Palette::Safe;
    const FrameDescription frame = describeFrame(scene, FrameOptions{});
    EXPECT_EQ(frame.palette, Palette::Safe);
    const PaletteColors& colors = paletteColors(Palette::Safe);
    EXPECT_TRUE(sameColor(onlyColorOf(frame.euler, MeshKind::RingOuter), colors.warning));
    EXPECT_TRUE(sameColor(onlyColorOf(frame.euler, MeshKind::RingInner), colors.rings[2]));
    EXPECT_FALSE(sameColor(colors.warning, kWarning)) << "the safe palette has a warning of its own";
}

TEST(FrameEulerView, AtTheExtrinsicLockGammaDrivesTheOuterRing) {
    const FrameDescription frame = describeFrame(sceneAt("xyz", 20.0, 90.0, 30.0), FrameOptions{});
    EXPECT_TRUE(frame.euler.atLock);
    const std::string& sentence = frame.euler.lockSentence;
    // "... γ and α now turn the sword about the same axis."
    const auto gamma = sentence.find("γ and α");
    EXPECT_NE(gamma, std::string::npos) << sentence;
}

TEST(FrameEulerView, TheLostDirectionsArrowsLieOutsideTheBodysReach) {
    // At the XYZ lock the sword lies near the lost direction (30° from it
    // here): arrows drawn through the pivot covered it.
    const Scene scene = sceneAt("XYZ", 20.0, 90.0, 30.0);
    const FrameDescription frame = describeFrame(scene, FrameOptions{});
    const glm::vec3 lost = glm::vec3(
        analyseLock(scene.sequence, glm::dvec3(degToRad(20.0), degToRad(90.0), degToRad(30.0))).lostDirectionWorld);
    for (const DrawItem& item : frame.euler.items) {
        if (item.mesh != MeshKind::Arrow) continue;
        const glm::vec3 start = glm::vec3(item.transform[3]);
        const glm::vec3 end = glm::vec3(item.transform * glm::vec4(0.0f, 0.0f, 1.0f, 1.0f));
        EXPECT_GT(glm::length(start), kBodyReach) << "an arrow starts inside the sword";
        EXPECT_GT(glm::length(end), kRingRadius[0]) << "it still reaches past the outer ring";
        // On the lost direction's line, one each way.
        EXPECT_NEAR(std::abs(glm::dot(glm::normalize(end - start), lost)), 1.0f, 1e-5f);
        EXPECT_NEAR(std::abs(glm::dot(glm::normalize(start), lost)), 1.0f, 1e-5f);
    }
}

// --- What the quaternion view shows ---------------------------------------

// The view's thin lines (MeshKind::Line) that start at the pivot, and the others.
std::vector<const DrawItem*> lines(const ViewDescription& view, bool fromPivot) {
    std::vector<const DrawItem*> out;
    for (const DrawItem& item : view.items) {
        if (item.mesh != MeshKind::Line) continue;
        if ((glm::length(glm::vec3(item.transform[3])) < 1e-6f) == fromPivot) out.push_back(&item);
    }
    return out;
}

glm::vec3 startOf(const DrawItem& item) { return glm::vec3(item.transform[3]); }
glm::vec3 endOf(const DrawItem& item) { return glm::vec3(item.transform * glm::vec4(0.0f, 0.0f, 1.0f, 1.0f)); }

const Label* labelStartingWith(const ViewDescription& view, const std::string& prefix) {
    for (const Label& label : view.labels)
        if (label.text.rfind(prefix, 0) == 0) return &label;
    return nullptr;
}

Scene turnedAbout(const glm::dvec3& axis, double angleDeg) {
    Scene scene;
    scene.quatState = quatFromAxisAngle(glm::normalize(axis), degToRad(angleDeg));
    return scene;
}

TEST(FrameQuatView, ThePivotCarriesItsOwnWorldAxesWithTheirLetters) {
    const FrameDescription frame = describeFrame(turnedAbout({1, 2, 2}, 100.0), FrameOptions{});
    const std::vector<const DrawItem*> axes = lines(frame.quat, true);
    ASSERT_EQ(axes.size(), 3u);
    const glm::vec3 expected[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const glm::vec4 colors[3] = {kRingX, kRingY, kRingZ};
    const char* letters[3] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
        SCOPED_TRACE(letters[k]);
        const glm::vec3 end = endOf(*axes[static_cast<std::size_t>(k)]);
        EXPECT_NEAR(glm::dot(glm::normalize(end), expected[k]), 1.0f, 1e-5f);
        EXPECT_GT(glm::length(end), kBodyReach) << "past the tip, so it shows beside the sword";
        EXPECT_TRUE(sameColor(axes[static_cast<std::size_t>(k)]->color, colors[k]));
        EXPECT_TRUE(hasLabel(frame.quat, letters[k]));
    }
    Scene bare = turnedAbout({1, 2, 2}, 100.0);
    bare.view.showWorldAxes = false;
    EXPECT_TRUE(lines(describeFrame(bare, FrameOptions{}).quat, true).empty());
}

TEST(FrameQuatView, TheThetaArcRunsFromTheStartingTipToTheCurrentTipThroughTheta) {
    for (const double angleDeg : {100.0, 30.0, 179.0}) {
        SCOPED_TRACE(angleDeg);
        const glm::dvec3 axisD = glm::normalize(glm::dvec3(1, 2, 2));
        const FrameDescription frame = describeFrame(turnedAbout(axisD, angleDeg), FrameOptions{});
        const std::vector<const DrawItem*> arc = lines(frame.quat, false);
        ASSERT_GE(arc.size(), 2u);
        const glm::vec3 axis = glm::vec3(axisD);
        const glm::vec3 tip = glm::mat3(frame.quat.bodyRotation) * glm::vec3(1.0f, 0.0f, 0.0f);
        // One chain from x̂ (the tip at the identity) to the tip now.
        EXPECT_LT(glm::length(startOf(*arc.front()) - glm::vec3(1.0f, 0.0f, 0.0f)), 1e-5f);
        EXPECT_LT(glm::length(endOf(*arc.back()) - tip), 1e-4f) << "the arc ends on the sword's tip";
        double sweptRad = 0.0;
        const glm::vec3 centre = glm::dot(tip, axis) * axis;
        for (std::size_t k = 0; k < arc.size(); ++k) {
            if (k > 0) {
                EXPECT_LT(glm::length(startOf(*arc[k]) - endOf(*arc[k - 1])), 1e-5f);
            }
            // Every piece about the axis, on the tip's circle round it.
            const glm::vec3 a = startOf(*arc[k]) - centre;
            const glm::vec3 b = endOf(*arc[k]) - centre;
            EXPECT_NEAR(glm::dot(a, axis), 0.0f, 1e-5f);
            EXPECT_NEAR(glm::length(a), glm::length(b), 1e-5f);
            sweptRad += std::atan2(glm::dot(glm::cross(a, b), axis), glm::dot(a, b));
            EXPECT_TRUE(sameColor(arc[k]->color, paletteColors(Palette::Standard).rotationAxis));
        }
        EXPECT_NEAR(radToDeg(sweptRad), angleDeg, 1e-3) << "the arc turns by θ, the right way about the axis";
        const Label* theta = labelStartingWith(frame.quat, "θ = ");
        ASSERT_NE(theta, nullptr);
        EXPECT_EQ(theta->text, "θ = " + std::to_string(static_cast<int>(angleDeg)) + ".0°");
    }
}

TEST(FrameQuatView, WithoutTheRotationAxisThereIsNoArrowArcOrThetaLabel) {
    Scene scene = turnedAbout({1, 2, 2}, 100.0);
    scene.view.showRotationAxis = false;
    const FrameDescription frame = describeFrame(scene, FrameOptions{});
    EXPECT_EQ(countOf(frame.quat, MeshKind::Arrow), 0);
    EXPECT_TRUE(lines(frame.quat, false).empty());
    EXPECT_EQ(labelStartingWith(frame.quat, "θ = "), nullptr);
    EXPECT_EQ(lines(frame.quat, true).size(), 3u) << "the world axes stay";
}

TEST(FrameQuatView, ATurnAboutTheSwordsOwnLineHasNoArcButKeepsItsThetaLabel) {
    // The tip does not move: an arc would be a dot.
    const FrameDescription frame = describeFrame(turnedAbout({1, 0, 0}, 60.0), FrameOptions{});
    EXPECT_EQ(countOf(frame.quat, MeshKind::Arrow), 1);
    EXPECT_TRUE(lines(frame.quat, false).empty());
    const Label* theta = labelStartingWith(frame.quat, "θ = ");
    ASSERT_NE(theta, nullptr);
    EXPECT_EQ(theta->text, "θ = 60.0°");
}

// A Scene made in code is not checked like a file: the frame bounds the text
// it hands the renderer, whose cost grows with every character.
TEST(FrameText, TitleAndCaptionAreBoundedWhateverTheSceneHolds) {
    Scene scene;
    scene.title = std::string(4u << 20, 't');
    scene.caption = std::string(4u << 20, 'c');
    const FrameDescription frame = describeFrame(scene, options(1280, 720));
    EXPECT_EQ(frame.title, std::string(kMaxSceneTitleBytes - 3, 't') + "...");
    EXPECT_EQ(frame.caption, std::string(kMaxSceneCaptionBytes - 3, 'c') + "...");
    scene.title = "Gimbal lock in XYZ";
    EXPECT_EQ(describeFrame(scene, options(1280, 720)).title, "Gimbal lock in XYZ");
}

// The panel's readouts come with the frame: every form of each view's
// rotation, worked out once from what the view draws.
TEST(FrameReadouts, EachViewCarriesItsRotationInEveryForm) {
    Scene scene;
    scene.eulerDeg = {20.0, 90.0, 30.0};  // XYZ at the lock: only α + γ = 50° is left
    scene.quatState = quatFromAxisAngle(glm::dvec3(0, 0, 1), 0.5 * kPi);
    const FrameDescription frame = describeFrame(scene, FrameOptions{});

    const RotationForms& left = frame.euler.forms;
    EXPECT_EQ(left.matrix, frame.euler.bodyRotation);
    ASSERT_TRUE(left.isRotation);
    EXPECT_TRUE(left.euler.gimbalLock);
    EXPECT_NEAR(radToDeg(left.euler.anglesRad.y), 90.0, 1e-9);
    EXPECT_NEAR(radToDeg(left.euler.anglesRad.x + left.euler.anglesRad.z), 50.0, 1e-9);

    const RotationForms& right = frame.quat.forms;
    ASSERT_TRUE(right.isRotation);
    EXPECT_NEAR(right.q.w, std::sqrt(0.5), 1e-12);
    EXPECT_NEAR(right.q.z, std::sqrt(0.5), 1e-12);
    EXPECT_NEAR(right.axisAngle.angleRad, 0.5 * kPi, 1e-12);
    EXPECT_NEAR(right.axisAngle.axis.z, 1.0, 1e-12);
    EXPECT_NEAR(right.rotationVector.z, 0.5 * kPi, 1e-12);
    EXPECT_NEAR(radToDeg(right.euler.anglesRad.z), 90.0, 1e-9);  // XYZ: γ alone
    EXPECT_FALSE(right.euler.gimbalLock);
}

TEST(FrameReadouts, AMatrixLerpProductIsNotARotationAndSaysSo) {
    Scene scene;
    scene.path.enabled = true;
    scene.path.keyBDeg = {180.0, 0.0, 0.0};
    scene.path.interpolation = PathInterpolation::MatrixLerp;
    scene.path.t = 0.5;  // halfway from I to a half turn: the average is singular
    const FrameDescription frame = describeFrame(scene, FrameOptions{});
    EXPECT_FALSE(frame.quat.forms.isRotation);
    EXPECT_TRUE(frame.euler.forms.isRotation);
}

}  // namespace
}  // namespace gimbal
