// The picture's layout for the back of a hall (picture.h, overlay.h): text
// is large enough at every size, and no two boxes of the overlay overlap or
// leave their area, on every preset and tour step, at several sizes,
// shapes and UI scales; the panel never needs to scroll.
#include "picture/picture.h"

#include "app/presets.h"
#include "app/tour.h"

#include <imgui.h>
#include <imgui_internal.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

namespace gimbal {
namespace {

struct Size {
    int width;
    int height;
};

std::string describe(const Size& size, double userScale) {
    return std::to_string(size.width) + "x" + std::to_string(size.height) + " at --ui-scale " +
           std::to_string(userScale);
}

// The capital height of `font` at `size` pixels, from its glyph of 'H'.
float capHeight(ImFont* font, float size) {
    const ImFontGlyph* glyph = font->FindGlyph('H');
    return glyph == nullptr ? 0.0f : (glyph->Y1 - glyph->Y0) * size / font->FontSize;
}

TEST(TextSize, BodyCapitalsAreAtLeastTwoAndAHalfPercentOfTheHeight) {
    for (const Size size : {Size{1024, 768}, Size{1280, 720}, Size{1632, 918}, Size{1920, 1080}, Size{3840, 2160}}) {
        UiContext ui(uiScaleFor(size.width, size.height));
        const float s = ui.uiScale();
        const float height = static_cast<float>(size.height);
        SCOPED_TRACE(describe(size, 1.0));
        EXPECT_GE(capHeight(ui.fonts().body, kBodyFontPixels * s) / height, 0.025f);
        EXPECT_GE(capHeight(ui.fonts().mono, kBodyFontPixels * s) / height, 0.025f);
        EXPECT_GT(capHeight(ui.fonts().heading, kHeadingFontPixels * s),
                  capHeight(ui.fonts().body, kBodyFontPixels * s));
    }
}

TEST(TextSize, TheCapitalRatioIsTheFontsOwn) {
    UiContext ui(2.0f);
    const float ratio = capHeight(ui.fonts().body, kBodyFontPixels * 2.0f) / (kBodyFontPixels * 2.0f);
    EXPECT_NEAR(ratio, kCapHeightPerFontPixel, 0.03);
}

TEST(TextSize, TheLecturersScaleScalesFromTheDefault) {
    EXPECT_GE(uiScaleFor(1920, 1080, 1.0, 2.0), 2.0f * uiScaleFor(1920, 1080) - 0.125f);
    EXPECT_LT(uiScaleFor(1920, 1080, 1.0, 0.75), uiScaleFor(1920, 1080));
    // Portrait: the landscape layout on its side.
    EXPECT_EQ(uiScaleFor(1080, 1920), uiScaleFor(1920, 1080));
}

struct Shown {
    std::string name;
    Scene scene;
    std::string badge;
};

std::vector<Shown> everyScene() {
    std::vector<Shown> shown;
    for (std::size_t i = 0; i < presets().size(); ++i) {
        auto scene = loadPreset(i);
        EXPECT_TRUE(scene.ok()) << scene.error();
        if (scene.ok()) shown.push_back({"preset " + std::to_string(i + 1), scene.value(), ""});
    }
    const std::size_t steps = tourSteps().size();
    for (std::size_t i = 0; i < steps; ++i) {
        auto scene = loadTourStep(i);
        EXPECT_TRUE(scene.ok()) << scene.error();
        if (scene.ok())
            shown.push_back({"tour step " + std::to_string(i + 1), scene.value(),
                             "Step " + std::to_string(i + 1) + " / " + std::to_string(steps)});
    }
    return shown;
}

bool overlaps(const OverlayBox& a, const OverlayBox& b) {
    // Touching edges are not an overlap; half a pixel of rounding neither.
    constexpr float kSlack = 0.5f;
    return a.min.x < b.max.x - kSlack && b.min.x < a.max.x - kSlack && a.min.y < b.max.y - kSlack &&
           b.min.y < a.max.y - kSlack;
}

glm::ivec4 areaRect(const BuiltPicture& built, OverlayArea area) {
    switch (area) {
        case OverlayArea::EulerView: return built.layout.euler;
        case OverlayArea::QuatView: return built.layout.quat;
        case OverlayArea::Caption: return built.layout.caption;
        case OverlayArea::Frame: break;
    }
    return {0, 0, built.layout.width, built.layout.height};
}

bool inside(const OverlayBox& box, const glm::ivec4& r) {
    constexpr float kSlack = 0.5f;
    return box.min.x >= static_cast<float>(r.x) - kSlack && box.min.y >= static_cast<float>(r.y) - kSlack &&
           box.max.x <= static_cast<float>(r.x + r.z) + kSlack && box.max.y <= static_cast<float>(r.y + r.w) + kSlack;
}

// Every pair of boxes apart (a plot's own texts may lie on its frame), each
// in its area.
void expectLaidOut(const BuiltPicture& built, const std::string& where) {
    const std::vector<OverlayBox>& boxes = built.boxes;
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        EXPECT_TRUE(inside(boxes[i], areaRect(built, boxes[i].area)))
            << where << ": \"" << boxes[i].what << "\" leaves its area";
        for (std::size_t j = i + 1; j < boxes.size(); ++j) {
            const OverlayBox& a = boxes[i];
            const OverlayBox& b = boxes[j];
            const bool nested = a.group >= 0 && a.group == b.group && (a.container || b.container);
            if (!nested) {
                EXPECT_FALSE(overlaps(a, b)) << where << ": \"" << a.what << "\" overlaps \"" << b.what << "\"";
            }
        }
    }
}

PictureOptions withPanel(const Size& size, const std::string& badge) {
    PictureOptions options;
    options.width = size.width;
    options.height = size.height;
    options.showPanel = true;
    options.badge = badge;
    return options;
}

TEST(Layout, NothingOverlapsOnAnySceneSizeOrScale) {
    const std::vector<Shown> scenes = everyScene();
    ASSERT_GE(scenes.size(), 20u);
    const Size sizes[] = {{1280, 720}, {1024, 768}, {1440, 900}, {720, 1280}, {3840, 2160}};
    for (const Size& size : sizes) {
        for (double userScale : {0.75, 1.0, 1.5, 2.0, 2.5}) {
            UiContext ui(uiScaleFor(size.width, size.height, 1.0, userScale));
            for (const Shown& shown : scenes) {
                Scene scene = shown.scene;
                const PictureOptions options = withPanel(size, shown.badge);
                const BuiltPicture built = buildPicture(ui, scene, options, stillControlPanel(ui));
                expectLaidOut(built, shown.name + " at " + describe(size, userScale));
            }
        }
    }
}

TEST(Layout, TheLabelsThatExplainTheLockFindRoom) {
    auto scene = loadPreset(*findPreset("lock_xyz"));
    ASSERT_TRUE(scene.ok()) << scene.error();
    UiContext ui(uiScaleFor(1280, 720));
    Scene shown = scene.value();
    PictureOptions options;
    options.showPanel = true;
    const BuiltPicture built = buildPicture(ui, shown, options, stillControlPanel(ui));
    int found = 0;
    for (const OverlayBox& box : built.boxes) found += box.what == "GIMBAL LOCK" ? 1 : 0;
    EXPECT_EQ(found, 1) << "the lock meter's status";
}

// Beside the panel the views are short, and a lock meter under the text
// block lay across the rings (its bar over the very rings it is about): it
// goes to the bottom right corner of the 3D picture, as narrow as its words,
// clear of the rings' middle. Without the panel the tall view keeps it under
// the text block.
TEST(Layout, BesideThePanelTheLockMeterTakesTheLowerRightCorner) {
    auto scene = loadPreset(*findPreset("lock_xyz"));
    ASSERT_TRUE(scene.ok()) << scene.error();
    UiContext ui(uiScaleFor(1920, 1080));
    for (bool panel : {true, false}) {
        Scene shown = scene.value();
        PictureOptions options;
        options.width = 1920;
        options.height = 1080;
        options.showPanel = panel;
        const BuiltPicture built = buildPicture(ui, shown, options, stillControlPanel(ui));
        const glm::ivec4 view = built.frame.euler.viewport;
        const float middleX = static_cast<float>(view.x) + 0.5f * static_cast<float>(view.z);
        const float middleY = static_cast<float>(view.y) + 0.5f * static_cast<float>(view.w);
        const auto bar = std::find_if(built.boxes.begin(), built.boxes.end(),
                                      [](const OverlayBox& box) { return box.what == "lock meter bar"; });
        ASSERT_NE(bar, built.boxes.end()) << (panel ? "with" : "without") << " the panel";
        if (panel) {
            EXPECT_GT(bar->min.x, middleX) << "right of the view's middle";
            EXPECT_GT(bar->min.y, middleY) << "below the view's middle";
        } else {
            EXPECT_LT(bar->min.x, static_cast<float>(view.x) + 0.1f * static_cast<float>(view.z)) << "at the left";
            EXPECT_LT(bar->max.y, middleY) << "under the text block";
        }
    }
}

// In the tour the step badge shares the right view's heading row: at 16:9,
// with the panel and without, every step's two headings are shown whole
// (the 1080p window cut "Body axes: q = q0…", "q·p·q*: the conjug…" and four
// more, and with them what the view is about).
TEST(Layout, EveryTourHeadingIsShownWholeBesideTheBadge) {
    UiContext ui(uiScaleFor(1920, 1080));
    const std::size_t steps = tourSteps().size();
    for (std::size_t i = 0; i < steps; ++i) {
        auto step = loadTourStep(i);
        ASSERT_TRUE(step.ok()) << step.error();
        for (bool panel : {true, false}) {
            Scene scene = step.value();
            PictureOptions options =
                withPanel(Size{1920, 1080}, "Step " + std::to_string(i + 1) + " / " + std::to_string(steps));
            options.showPanel = panel;
            const BuiltPicture built = buildPicture(ui, scene, options, stillControlPanel(ui));
            for (const std::string& heading : {built.frame.euler.heading, built.frame.quat.heading}) {
                const bool shown = std::any_of(built.boxes.begin(), built.boxes.end(),
                                               [&](const OverlayBox& box) { return box.what == heading; });
                EXPECT_TRUE(shown) << "step " << i + 1 << (panel ? " with" : " without") << " the panel: \"" << heading
                                   << "\" is cut";
            }
        }
    }
}

// At 16:9 and the lecturer's scale 1 every readout line of every preset
// and tour step fits its view: none is left out (the step badge shares the
// right view's heading row and must not push them out either).
TEST(Layout, EveryReadoutLineIsShownAtTheDefaultScale) {
    UiContext ui(uiScaleFor(1920, 1080));
    std::vector<Shown> scenes = everyScene();
    // The widest numbers: every sign negative, three digits before the point.
    Shown widest{"all negative", Scene{}, "Step 10 / 11"};
    widest.scene.eulerDeg = {-179.9, -89.9, -179.9};
    widest.scene.quatState = normalize(Quat(0.1, -0.5, -0.5, -0.7));
    scenes.push_back(widest);
    // The aerospace names' lines, as wide, and the panel's wider name column.
    widest.name = "all negative, named yaw, pitch, roll";
    widest.scene.sequence = *EulerSeq::parse("ZYX");
    widest.scene.angleNames = AngleNames::Aerospace;
    scenes.push_back(widest);
    for (const Shown& shown : scenes) {
        Scene scene = shown.scene;
        const BuiltPicture built = buildPicture(ui, scene, withPanel(Size{1920, 1080}, shown.badge));
        for (const auto& [view, area] : {std::pair{&built.frame.euler, OverlayArea::EulerView},
                                         std::pair{&built.frame.quat, OverlayArea::QuatView}}) {
            for (const std::string& line : view->readout) {
                const bool drawn = std::any_of(built.boxes.begin(), built.boxes.end(), [&](const OverlayBox& box) {
                    return box.area == area && box.what == line;
                });
                EXPECT_TRUE(drawn) << shown.name << ": \"" << line << "\" is not drawn";
            }
        }
    }
}

// Every shipped caption is shown whole, at 16:9 and at 4:3, at the
// lecturer's scale 1: the band's ellipsis is for a user's long caption.
TEST(Layout, EveryShippedCaptionFitsItsBand) {
    for (const Size& size : {Size{1920, 1080}, Size{1024, 768}}) {
        UiContext ui(uiScaleFor(size.width, size.height));
        for (const Shown& shown : everyScene()) {
            Scene scene = shown.scene;
            const BuiltPicture built = buildPicture(ui, scene, withPanel(size, shown.badge));
            const std::string text = captionText(built.frame.title, built.frame.caption);
            if (text.empty()) continue;
            const bool whole = std::any_of(built.boxes.begin(), built.boxes.end(), [&](const OverlayBox& box) {
                return box.area == OverlayArea::Caption && box.what == text;
            });
            EXPECT_TRUE(whole) << shown.name << " at " << describe(size, 1.0) << ": the caption is shortened ("
                               << text.size() << " bytes)";
        }
    }
}

// F1's list of keys fits the window whole, in every shape and scale.
TEST(Layout, TheHelpFitsTheWindow) {
    for (const Size& size : {Size{1280, 720}, Size{1024, 768}, Size{720, 1280}}) {
        for (double userScale : {1.0, 2.5}) {
            UiContext ui(uiScaleFor(size.width, size.height, 1.0, userScale));
            PanelState state;
            state.showHelp = true;
            const PanelDrawer help = [&](Scene& scene, const FrameLayout& layout, const FrameSource& describe) {
                PanelInputs inputs;
                inputs.layout = &layout;
                inputs.describe = describe;
                inputs.fonts = &ui.fonts();
                inputs.uiScale = ui.uiScale();
                drawControlPanel(scene, state, inputs);
            };
            Scene scene;
            buildPicture(ui, scene, withPanel(size, ""), help);
            buildPicture(ui, scene, withPanel(size, ""), help);
            const ImGuiWindow* window = ImGui::FindWindowByName("##help");
            ASSERT_NE(window, nullptr);
            const std::string where = describe(size, userScale);
            EXPECT_GE(window->Pos.x, 0.0f) << where;
            EXPECT_GE(window->Pos.y, 0.0f) << where;
            EXPECT_LE(window->Pos.x + window->Size.x, static_cast<float>(size.width)) << where;
            EXPECT_LE(window->Pos.y + window->Size.y, static_cast<float>(size.height)) << where;
            EXPECT_LE(window->ScrollMax.y, 0.5f) << where;
        }
    }
}

// The panel shows all it holds without scrolling, at every size and scale.
// At 16:9 a view above the panel is too short for a sword and a plot: with
// the panel shown, a lesson's plot is the panel's tab (open when the step
// starts) and the views keep their whole height; without it, the plot takes
// the lower part of its view.
TEST(Layout, WithThePanelShownALessonsPlotIsItsTabAndTheViewsStayWhole) {
    const Size size{1280, 720};
    UiContext ui(uiScaleFor(size.width, size.height));
    int lessonsWithPlots = 0;
    for (const Shown& shown : everyScene()) {
        const LessonKind kind = shown.scene.lesson.kind;
        if (kind != LessonKind::Drift && kind != LessonKind::Optimiser) continue;
        ++lessonsWithPlots;
        Scene scene = shown.scene;
        PanelDrawn drawn;
        const PanelDrawer panel = [&](Scene& s, const FrameLayout& layout, const FrameSource& describe) {
            PanelState state;
            PanelInputs inputs;
            inputs.layout = &layout;
            inputs.describe = describe;
            inputs.fonts = &ui.fonts();
            inputs.uiScale = ui.uiScale();
            drawn = drawControlPanel(s, state, inputs);
        };
        const BuiltPicture built = buildPicture(ui, scene, withPanel(size, shown.badge), panel);
        EXPECT_TRUE(drawn.lessonPlot) << shown.name;
        EXPECT_EQ(built.frame.lesson.area.z * built.frame.lesson.area.w, 0) << shown.name;
        EXPECT_EQ(built.frame.euler.viewport.w, built.layout.euler.w) << shown.name;
        EXPECT_EQ(built.frame.quat.viewport.w, built.layout.quat.w) << shown.name;

        PictureOptions bare = withPanel(size, shown.badge);
        bare.showPanel = false;
        Scene again = shown.scene;
        const BuiltPicture alone = buildPicture(ui, again, bare);
        EXPECT_GT(alone.frame.lesson.area.w, alone.layout.height / 5) << shown.name;
        const ViewDescription& split = kind == LessonKind::Drift ? alone.frame.euler : alone.frame.quat;
        const glm::ivec4& whole = kind == LessonKind::Drift ? alone.layout.euler : alone.layout.quat;
        EXPECT_LT(split.viewport.w, whole.w) << shown.name;
    }
    EXPECT_EQ(lessonsWithPlots, 4);  // the drift and optimiser steps, the two optimiser presets
}

TEST(Layout, ThePanelNeverScrolls) {
    const std::vector<Shown> scenes = everyScene();
    for (const Size& size : {Size{1280, 720}, Size{1024, 768}, Size{720, 1280}}) {
        for (double userScale : {0.75, 1.0, 1.5, 2.5}) {
            UiContext ui(uiScaleFor(size.width, size.height, 1.0, userScale));
            for (const Shown& shown : scenes) {
                // The tab it opens on, and the Tools tab (the widest rows).
                for (SideTab tab : {SideTab::Scene, SideTab::Tools}) {
                    Scene scene = shown.scene;
                    const PictureOptions options = withPanel(size, shown.badge);
                    // ImGui measures a window's content in one frame and its
                    // scroll range in the next.
                    buildPicture(ui, scene, options, stillControlPanel(ui, tab));
                    buildPicture(ui, scene, options, stillControlPanel(ui, tab));
                    const ImGuiWindow* panel = ImGui::FindWindowByName("##control panel");
                    ASSERT_NE(panel, nullptr);
                    EXPECT_LE(panel->ScrollMax.y, 0.5f) << shown.name << " at " << describe(size, userScale) << ", "
                                                        << kSideTabNames.nameOf(tab) << " tab";
                    EXPECT_LE(panel->ScrollMax.x, 0.5f) << shown.name << " at " << describe(size, userScale) << ", "
                                                        << kSideTabNames.nameOf(tab) << " tab";
                }
            }
        }
    }
}

// The Tools tab at 16:9, on each of its pages (as ◀ ▶ turn them), over
// every preset and tour step: the typing row and at least three tools a
// page, each with its axes and order, inside the cell and without
// scrolling; the pages reach every tool.
TEST(Layout, TheToolsTabShowsEveryToolWithItsAxesAndOrderPageByPage) {
    const std::vector<Shown> scenes = everyScene();
    for (const Size& size : {Size{1280, 720}, Size{1920, 1080}}) {
        UiContext ui(uiScaleFor(size.width, size.height));
        for (const Shown& shown : scenes) {
            const std::string where = shown.name + " at " + describe(size, 1.0);
            const int count = static_cast<int>(allTools().size());
            int reached = 0;
            for (int first = 0, pages = 0; pages < count; ++pages) {
                ToolsTabDrawn drawn;
                const PanelDrawer panel = [&](Scene& s, const FrameLayout& layout, const FrameSource& describe) {
                    PanelState state;
                    state.sideTab = SideTab::Tools;
                    state.followingShown = s.path.enabled;  // as after the path's first frame
                    state.lessonPlotShown = s.lesson.kind;
                    state.tools.firstRow = first;
                    PanelInputs inputs;
                    inputs.layout = &layout;
                    inputs.describe = describe;
                    inputs.fonts = &ui.fonts();
                    inputs.uiScale = ui.uiScale();
                    drawn = drawControlPanel(s, state, inputs).tools;
                };
                Scene scene = shown.scene;
                const PictureOptions options = withPanel(size, shown.badge);
                buildPicture(ui, scene, options, panel);
                buildPicture(ui, scene, options, panel);
                const ImGuiWindow* window = ImGui::FindWindowByName("##control panel");
                ASSERT_NE(window, nullptr);
                EXPECT_LE(window->ScrollMax.y, 0.5f) << where << ", page from " << first;
                EXPECT_LE(window->ScrollMax.x, 0.5f) << where << ", page from " << first;
                EXPECT_TRUE(drawn.typingRow) << where;
                EXPECT_GE(drawn.rows, 3) << where;
                EXPECT_TRUE(drawn.axes) << where << ", page from " << first;
                EXPECT_TRUE(drawn.order) << where << ", page from " << first;
                if (drawn.rows <= 0) break;
                reached = first + drawn.rows;
                if (reached >= count) break;
                first = std::min(first + drawn.rows, count - drawn.rows);  // ▶
            }
            EXPECT_EQ(reached, count) << where;
        }
    }
}

}  // namespace
}  // namespace gimbal
