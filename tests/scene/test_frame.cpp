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
    // And the outer ring's axis label names it.
    EXPECT_TRUE(hasLabel(frame.euler, "Z"));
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

TEST(FrameQuatView, TheRotationAxisHasAColourOfItsOwnNotTheHiltsBrass) {
    const FrameDescription frame = describeFrame(turnedAbout({1, 2, 2}, 100.0), FrameOptions{});
    const glm::vec4 axis = onlyColorOf(frame.quat, MeshKind::Arrow);
    EXPECT_TRUE(sameColor(axis, rotationAxisColor()));
    // docs/sword.md: the guard's and the pommel's baseColorFactor.
    const glm::vec4 brass(0.95f, 0.70f, 0.26f, 1.0f);
    for (const glm::vec4& other : {brass, kRingX, kRingY, kRingZ, eulerTrailColor(), rightTrailColor()})
        EXPECT_GT(glm::length(glm::vec3(axis - other)), 0.3f) << axis << " is close to " << other;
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
            EXPECT_TRUE(sameColor(arc[k]->color, rotationAxisColor()));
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
