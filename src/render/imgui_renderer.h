// imgui_renderer.h — draws Dear ImGui's draw data with GL 3.3 core.
//
// Our own small renderer instead of Debian's imgui_impl_opengl3, so that the
// panel looks identical in the window and in headless OSMesa images and goes
// through the same GL loader (glad) as the rest of the picture.
#pragma once

#include "render/gl.h"

struct ImDrawData;

namespace gimbal {

class ImGuiRenderer {
public:
    Result<bool> init();
    void setFontAtlas(const unsigned char* rgba, int width, int height);
    // Draws into the currently bound framebuffer of the given pixel size.
    void render(ImDrawData* drawData, int framebufferWidth, int framebufferHeight);

private:
    GlObject program_;
    GlObject vao_;
    GlObject vbo_;
    GlObject ibo_;
    GlObject fontTexture_;
    GLint projectionLocation_ = -1;
    GLint whiteTexcoordLocation_ = -1;
};

}  // namespace gimbal
