// picture.h — one whole picture, as both shells make it, in the order that
// makes a widget's edit visible in the frame that made it:
//   lay out → ImGui frame → the panel (may edit the Scene) → describe the
//   Scene → overlay → ImGui render → the renderer draws.
// Keeping this in one place is what makes the window and gimbal-render show
// the same pixels for the same scene. This library stands above render and
// ui, which know nothing of each other.
#pragma once

#include "render/renderer.h"
#include "scene/frame.h"
#include "ui/control_panel.h"
#include "ui/overlay.h"
#include "ui/ui_context.h"

#include <functional>
#include <string>
#include <vector>

namespace gimbal {

struct PictureOptions {
    int width = 1280;
    int height = 720;
    bool showPanel = false;
    // The panel strip's height in pixels; 0 lets the layout choose (see
    // FrameOptions::panelHeight).
    int panelHeight = 0;
    bool showText = true;  // the scene's title and caption
    float deltaSeconds = 1.0f / 60.0f;
    std::string badge;  // "Step 3 / 11" while touring; empty: none
};

// The ImGui windows of a frame that may change the Scene (the control panel,
// the R² plane's pointer): called after ImGui's NewFrame and before the
// Scene is described for drawing, so whatever it sets is what this frame
// draws. `describe` gives the frame description of the Scene as it is then
// (the panel's readouts); after that call the Scene must not change.
using PanelDrawer = std::function<void(Scene& scene, const FrameLayout& layout, const FrameSource& describe)>;

// The frame options of a picture of `scene`: its size, the panel's height
// (its rows at the UI scale) and the caption band's (the caption's lines).
FrameOptions pictureFrameOptions(const Scene& scene, const PictureOptions& options, const UiContext& ui);

// One picture up to ImGui::Render(), without drawing it: the layout, the
// frame description and every box the overlay drew.
struct BuiltPicture {
    FrameLayout layout;
    FrameDescription frame;
    std::vector<OverlayBox> boxes;
};
BuiltPicture buildPicture(UiContext& ui, Scene& scene, const PictureOptions& options, const PanelDrawer& panel = {});

// Builds and draws the picture of `scene` into `targetFramebuffer`; returns
// the frame description drawn.
Result<FrameDescription> drawPicture(Renderer& renderer, UiContext& ui, Scene& scene, const PictureOptions& options,
                                     const PanelDrawer& panel = {}, GLuint targetFramebuffer = 0);

// The control panel as it first appears in the window, with no input: what
// gimbal-render --ui draws, so its images show the lecturer's panel; with
// another tab open (gimbal-render --ui-tab, the layout tests).
PanelDrawer stillControlPanel(const UiContext& ui, SideTab tab = SideTab::Scene);

// Uploads the UI context's font atlas to the renderer.
void uploadFonts(Renderer& renderer, const UiContext& ui);

// The UI scale for a picture of `width` × `height` pixels, one formula for
// both shells: at userScale 1 the body text's capital height is at least
// 2.5 % of the shorter side (the height of a landscape picture), whatever
// the size. `contentScale` (the screen's, 1 headless) keeps text legible in
// a small window on a high-DPI screen; `userScale` is the lecturer's
// --ui-scale and Ctrl+= / Ctrl+−. Quantised (rounded up), so that fonts are
// not rasterised again on every pixel of a resize.
float uiScaleFor(int width, int height, double contentScale = 1.0, double userScale = 1.0);

}  // namespace gimbal
