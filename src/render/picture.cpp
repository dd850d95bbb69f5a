#include "render/picture.h"

#include <imgui.h>

#include "assets/gltf_loader.h"
#include "ui/overlay.h"
#include "ui/state_panel.h"

namespace gimbal {

std::string_view builtinAsset(std::string_view fileName);  // embedded at build time

Result<FrameDescription> drawPicture(Renderer& renderer, UiContext& ui, const Scene& scene,
                                     const PictureOptions& options, GLuint targetFramebuffer) {
    FrameOptions frameOptions;
    frameOptions.width = options.width;
    frameOptions.height = options.height;
    frameOptions.showPanel = options.showPanel;
    frameOptions.panelHeight = options.panelHeight;
    frameOptions.uiScale = ui.uiScale();
    const FrameDescription frame = describeFrame(scene, frameOptions);

    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(options.width), static_cast<float>(options.height));
    io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
    io.DeltaTime = options.deltaSeconds > 0.0f ? options.deltaSeconds : 1.0f / 60.0f;
    ImGui::NewFrame();
    drawOverlay(frame, ui.fonts(), ui.uiScale());
    if (options.drawUi)
        options.drawUi(frame);
    else if (options.showPanel)
        drawStatePanel(scene, frame, ui.fonts());
    ImGui::Render();

    auto rendered = renderer.render(frame, ImGui::GetDrawData(), targetFramebuffer);
    if (!rendered) return Result<FrameDescription>::failure(rendered.error());
    return Result<FrameDescription>::success(frame);
}

void uploadFonts(Renderer& renderer, const UiContext& ui) {
    unsigned char* pixels = nullptr;
    int width = 0;
    int height = 0;
    ui.fontAtlas(&pixels, &width, &height);
    renderer.setUiFontAtlas(pixels, width, height);
}

Result<Model> loadBuiltinSword() {
    const std::string_view glb = builtinAsset("sword.glb");
    if (glb.empty()) return Result<Model>::failure("sword.glb is not embedded in this build");
    const std::vector<std::uint8_t> bytes(glb.begin(), glb.end());
    return loadModelFromMemory(bytes, "sword.glb", {});
}

}  // namespace gimbal
