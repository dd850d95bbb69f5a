// Body text keeps at least 7:1 contrast (WCAG AAA) against what it stands
// on, in both themes, measured on rendered pixels: each picture is drawn
// twice, the second time with every glyph made invisible, so the second
// image is what the text stands on, pixel by pixel.
#include "picture/picture.h"

#include "app/presets.h"
#include "app/tour.h"
#include "offscreen.h"

#include <imgui.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

namespace gimbal {
namespace {

constexpr int kWidth = kOffscreenWidth;
constexpr int kHeight = kOffscreenHeight;

double linear(std::uint8_t c) {
    const double v = c / 255.0;
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

double luminance(const std::uint8_t* p) {
    return 0.2126 * linear(p[0]) + 0.7152 * linear(p[1]) + 0.0722 * linear(p[2]);
}

// WCAG 2's contrast ratio, 1 to 21.
double contrast(const std::uint8_t* a, const std::uint8_t* b) {
    const double la = luminance(a);
    const double lb = luminance(b);
    return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
}

TEST(Contrast, TheRatioIsWcags) {
    const std::uint8_t white[3] = {255, 255, 255};
    const std::uint8_t black[3] = {0, 0, 0};
    const std::uint8_t grey[3] = {118, 118, 118};  // the classic 4.5:1 grey on white
    EXPECT_NEAR(contrast(white, black), 21.0, 1e-9);
    EXPECT_NEAR(contrast(white, grey), 4.54, 0.01);
}

// A glyph's vertices sample the font atlas; a shape's, the white pixel or
// the baked lines.
bool glyphVertex(const ImDrawVert& v, const ImFontAtlas& atlas) {
    if (v.uv.x == atlas.TexUvWhitePixel.x && v.uv.y == atlas.TexUvWhitePixel.y) return false;
    const ImVec4& first = atlas.TexUvLines[0];
    const ImVec4& last = atlas.TexUvLines[IM_DRAWLIST_TEX_LINES_WIDTH_MAX];
    const float x0 = std::min(first.x, last.x) - 1e-6f;
    const float x1 = std::max(first.z, last.z) + 1e-6f;
    const float y0 = std::min(first.y, last.y) - 1e-6f;
    const float y1 = std::max(first.w, last.w) + 1e-6f;
    return !(v.uv.x >= x0 && v.uv.x <= x1 && v.uv.y >= y0 && v.uv.y <= y1);
}

struct Rendered {
    BuiltPicture built;
    std::vector<std::uint8_t> withText;
    std::vector<std::uint8_t> without;  // the same frame with every glyph invisible
};

class ContrastTest : public ::testing::TestWithParam<Theme> {
protected:
    void SetUp() override { off_.open(GetParam()); }

    Rendered render(Scene scene, const std::string& badge) {
        PictureOptions options;
        options.width = kWidth;
        options.height = kHeight;
        options.showPanel = true;
        options.badge = badge;
        Rendered out;
        out.built = buildPicture(*off_.ui, scene, options, stillControlPanel(*off_.ui));
        ImDrawData* data = ImGui::GetDrawData();
        EXPECT_TRUE(off_.renderer->render(out.built.frame, data, 0).ok());
        out.withText = off_.topDownPixels();
        const ImFontAtlas& atlas = *ImGui::GetIO().Fonts;
        for (int l = 0; l < data->CmdListsCount; ++l)
            for (ImDrawVert& v : data->CmdLists[l]->VtxBuffer)
                if (glyphVertex(v, atlas)) v.col &= ~IM_COL32_A_MASK;
        EXPECT_TRUE(off_.renderer->render(out.built.frame, data, 0).ok());
        out.without = off_.topDownPixels();
        return out;
    }

    Offscreen off_;
};

// The pixels of a rectangle that text covers whole: each glyph's core,
// where the change the text makes is at least 9/10 of the largest change
// near it (anti-aliased edges, which blend text and ground, are left out;
// faint text is not, its core is measured as any other).
struct Measure {
    int core = 0;
    int below = 0;  // core pixels under 7:1
    double worst = 21.0;
};

Measure measure(const Rendered& r, int x0, int y0, int x1, int y1) {
    x0 = std::clamp(x0, 0, kWidth);
    x1 = std::clamp(x1, 0, kWidth);
    y0 = std::clamp(y0, 0, kHeight);
    y1 = std::clamp(y1, 0, kHeight);
    const auto change = [&](int x, int y) {
        const std::size_t i = (static_cast<std::size_t>(y) * kWidth + x) * 4;
        int d = 0;
        for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(r.withText[i + c] - r.without[i + c]));
        return d;
    };
    Measure m;
    constexpr int kNear = 4;
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) {
            const int d = change(x, y);
            if (d < 24) continue;
            int nearMax = d;
            for (int dy = -kNear; dy <= kNear; ++dy)
                for (int dx = -kNear; dx <= kNear; ++dx) {
                    const int nx = x + dx;
                    const int ny = y + dy;
                    if (nx >= 0 && ny >= 0 && nx < kWidth && ny < kHeight) nearMax = std::max(nearMax, change(nx, ny));
                }
            if (10 * d < 9 * nearMax) continue;
            const std::size_t i = (static_cast<std::size_t>(y) * kWidth + x) * 4;
            const double ratio = contrast(&r.withText[i], &r.without[i]);
            ++m.core;
            if (ratio < 7.0) {
                // Where a failure is, with CONTRAST_DEBUG set.
                if (std::getenv("CONTRAST_DEBUG") != nullptr && m.below % 10 == 0)
                    std::printf("under 7:1 at (%d, %d): %.2f, (%d, %d, %d) on (%d, %d, %d)\n", x, y, ratio,
                                r.withText[i], r.withText[i + 1], r.withText[i + 2], r.without[i], r.without[i + 1],
                                r.without[i + 2]);
                ++m.below;
            }
            m.worst = std::min(m.worst, ratio);
        }
    }
    return m;
}

std::vector<std::pair<std::string, Scene>> scenesToCheck() {
    std::vector<std::pair<std::string, Scene>> out;
    for (const char* preset : {"lock_xyz", "path_euler_vs_slerp", "general"}) {
        auto scene = loadPreset(*findPreset(preset));
        EXPECT_TRUE(scene.ok()) << scene.error();
        if (scene.ok()) out.emplace_back(preset, scene.value());
    }
    for (std::size_t step : {std::size_t{0}, std::size_t{2}, std::size_t{10}}) {
        auto scene = loadTourStep(step);
        EXPECT_TRUE(scene.ok()) << scene.error();
        if (scene.ok()) out.emplace_back("tour step " + std::to_string(step + 1), scene.value());
    }
    return out;
}

TEST_P(ContrastTest, BodyTextOverTheViewsIsAtLeastSevenToOne) {
    for (const auto& [name, scene] : scenesToCheck()) {
        const Rendered r = render(scene, "Step 1 / 11");
        int checked = 0;
        for (const OverlayBox& box : r.built.boxes) {
            if (!box.body) continue;
            const Measure m =
                measure(r, static_cast<int>(std::floor(box.min.x)), static_cast<int>(std::floor(box.min.y)),
                        static_cast<int>(std::ceil(box.max.x)), static_cast<int>(std::ceil(box.max.y)));
            ASSERT_GT(m.core, 0) << name << ": \"" << box.what << "\" drew no text";
            // A few core pixels where a glyph meets its own shadow.
            EXPECT_LE(m.below, m.core / 50) << name << ": \"" << box.what << "\" has " << m.below << " of " << m.core
                                            << " pixels under 7:1 (worst " << m.worst << ")";
            ++checked;
        }
        EXPECT_GE(checked, 4) << name;
    }
}

TEST_P(ContrastTest, ThePanelsTextIsAtLeastSevenToOne) {
    for (const auto& [name, scene] : scenesToCheck()) {
        const Rendered r = render(scene, "");
        const glm::ivec4 p = r.built.layout.panel;
        const Measure m = measure(r, p.x, p.y, p.x + p.z, p.y + p.w);
        ASSERT_GT(m.core, 500) << name;
        EXPECT_LE(m.below, m.core / 50) << name << ": " << m.below << " of " << m.core
                                        << " panel text pixels under 7:1 (worst " << m.worst << ")";
    }
}

INSTANTIATE_TEST_SUITE_P(Themes, ContrastTest, ::testing::Values(Theme::Dark, Theme::Light),
                         [](const ::testing::TestParamInfo<Theme>& themeInfo) {
                             return std::string(kThemeNames.nameOf(themeInfo.param));
                         });

}  // namespace
}  // namespace gimbal
