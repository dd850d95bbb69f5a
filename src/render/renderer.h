// renderer.h — draws a FrameDescription with OpenGL 3.3 core into whatever
// framebuffer is current: a GLFW window or an OSMesa buffer.
//
// Features: two viewports (Euler left, quaternion right) with lit meshes (a
// key and a fill light, hemisphere ambient, Blinn–Phong specular, a rim),
// glTF materials and base colour textures, anti-aliasing (4× multisampling on
// hardware GL; FXAA, a post-process pass, on software GL where multisampling
// costs several times the whole frame), and Dear ImGui draw data on top.
// The renderer never creates a context: a shell makes one current and passes
// its loader (glfwGetProcAddress or OSMesaGetProcAddress) to create().
#pragma once

#include "assets/model.h"
#include "render/gl.h"
#include "render/imgui_renderer.h"
#include "scene/frame.h"

#include <memory>
#include <vector>

struct ImDrawData;

namespace gimbal {

enum class AntiAliasing { Auto, None, Fxaa, Msaa4 };

struct RendererOptions {
    AntiAliasing antiAliasing = AntiAliasing::Auto;  // Auto: MSAA on hardware, FXAA on software
};

class Renderer {
public:
    static Result<std::unique_ptr<Renderer>> create(GLADloadfunc load, const RendererOptions& options = {});
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    const GlInfo& info() const { return info_; }
    AntiAliasing antiAliasing() const { return antiAliasing_; }

    // The body drawn in both views. `fit`: centre and scale the model so it
    // sits inside the inner ring (for user models; the sword is made to fit).
    void setBody(const Model& model, bool fit);

    // While something moves (a drag, a playing path), a window may ask for
    // interactive frames: on software GL they skip FXAA, which costs about
    // as much as the meshes, and the still frame drawn when the motion stops
    // is filtered again. Multisampling (hardware GL) is kept either way.
    void setInteractive(bool interactive) { interactive_ = interactive; }
    bool interactive() const { return interactive_; }

    // Uploads ImGui's font atlas (RGBA8) for drawing UI draw data.
    void setUiFontAtlas(const unsigned char* rgba, int width, int height);

    // Draws the frame into `targetFramebuffer` (0: the default one) of size
    // frame.width × frame.height, then `ui` (may be null) on top.
    // Returns GL errors as a failure.
    Result<bool> render(const FrameDescription& frame, ImDrawData* ui, GLuint targetFramebuffer = 0);

private:
    struct GpuMesh;
    Renderer() = default;
    Result<bool> init(GLADloadfunc load, const RendererOptions& options);
    Result<bool> ensureTargets(int width, int height);
    void drawView(const ViewDescription& view, int frameHeight);
    // The pixels (x, y from the bottom, width, height) that the view's meshes
    // can cover, so FXAA can skip the empty background.
    glm::ivec4 coveredRect(const ViewDescription& view, int frameHeight) const;
    void drawMesh(const GpuMesh& mesh, const glm::mat4& transform, const glm::vec4& tint);

    // Uniform locations, looked up once.
    struct Uniforms {
        GLint model = -1, normalMatrix = -1, view = -1, projection = -1;
        GLint baseColor = -1, metallic = -1, roughness = -1, hasTexture = -1;
        GLint fxaaTexel = -1;
    };

    GlInfo info_;
    Uniforms uniforms_;
    AntiAliasing antiAliasing_ = AntiAliasing::Fxaa;
    bool interactive_ = false;
    GlObject meshProgram_;
    GlObject fxaaProgram_;
    GlObject emptyVao_;  // the full-screen triangle needs a bound VAO in core GL
    std::vector<GpuMesh> bodyMeshes_;
    std::vector<GlObject> bodyTextures_;
    glm::mat4 bodyTransform_{1.0f};
    glm::vec3 bodyBoundsMin_{0.0f};
    glm::vec3 bodyBoundsMax_{0.0f};
    std::vector<GpuMesh> shapeMeshes_;  // indexed by MeshKind (Body unused)
    ImGuiRenderer ui_;

    // Off-screen target: the scene is drawn here, then resolved (MSAA blit)
    // or filtered (FXAA) into the caller's framebuffer.
    int targetWidth_ = 0;
    int targetHeight_ = 0;
    GlObject sceneFbo_;
    GlObject sceneColor_;   // texture (FXAA/None) or multisample renderbuffer (MSAA)
    GlObject sceneDepth_;
};

}  // namespace gimbal
