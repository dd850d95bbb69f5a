// picture.h — one whole picture, as both shells make it: the frame
// description of a Scene, the overlay and (optionally) the panel through
// ImGui, and the renderer's pass, into the current framebuffer.
//
// Keeping this in one place is what makes the window and gimbal-render show
// the same pixels for the same scene.
#pragma once

#include "render/renderer.h"
#include "ui/ui_context.h"

#include <functional>

namespace gimbal {

struct PictureOptions {
    int width = 1280;
    int height = 720;
    bool showPanel = false;
    // The panel strip's height in pixels; 0 lets the frame choose (see
    // FrameOptions::panelHeight).
    int panelHeight = 0;
    float deltaSeconds = 1.0f / 60.0f;
    // Extra ImGui windows (the interactive panel), drawn after the overlay.
    std::function<void(const FrameDescription&)> drawUi;
};

// Builds and draws the picture of `scene`; returns the frame description used.
Result<FrameDescription> drawPicture(Renderer& renderer, UiContext& ui, const Scene& scene,
                                     const PictureOptions& options, GLuint targetFramebuffer = 0);

// Uploads the UI context's font atlas to the renderer.
void uploadFonts(Renderer& renderer, const UiContext& ui);

// The built-in sword (assets/sword.glb, embedded at build time).
Result<Model> loadBuiltinSword();

}  // namespace gimbal
