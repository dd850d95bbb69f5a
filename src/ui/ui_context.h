// ui_context.h — one Dear ImGui context with our fonts and style, sized for
// a given UI scale. Both shells own one; so do the headless images.
//
// The fonts are DejaVu Sans and DejaVu Sans Mono (Debian's fonts-dejavu-core),
// embedded at build time and rasterised at the UI scale: ImGui's built-in
// bitmap font is too small for a projector. Glyph ranges cover Latin-1,
// Greek (α β γ θ), super- and subscripts, arrows and the maths operators the
// readouts use. No GL here: the renderer uploads fontAtlas().
#pragma once

#include "scene/frame.h"

struct ImFont;

namespace gimbal {

// The body text's size in pixels at UI scale 1; ImGui's default font. All
// text of the picture and the panel is this size (readouts, labels, plot
// scales too) except headings, which are kHeadingFontPixels.
inline constexpr float kBodyFontPixels = 17.0f;
inline constexpr float kHeadingFontPixels = 21.0f;
// The capital height of DejaVu Sans (and Sans Mono) over the size ImGui
// rasterises it at: ImGui sizes a font by ascent − descent, 2384 font units,
// and a capital is 1493 units tall. tests/picture checks it on the glyphs.
inline constexpr double kCapHeightPerFontPixel = 1493.0 / 2384.0;

struct UiFonts {
    ImFont* body = nullptr;
    ImFont* heading = nullptr;
    ImFont* mono = nullptr;
};

class UiContext {
public:
    explicit UiContext(float uiScale, Theme theme = Theme::Dark);
    ~UiContext();
    UiContext(const UiContext&) = delete;
    UiContext& operator=(const UiContext&) = delete;

    float uiScale() const { return uiScale_; }
    Theme theme() const { return theme_; }
    // The context alive now; null when there is none.
    static const UiContext* current();
    const UiFonts& fonts() const { return fonts_; }
    // RGBA8 pixels of the font atlas, owned by ImGui.
    void fontAtlas(unsigned char** pixels, int* width, int* height) const;

private:
    float uiScale_ = 1.0f;
    Theme theme_ = Theme::Dark;
    UiFonts fonts_;
};

}  // namespace gimbal
