// renderer.h — draws a FrameDescription with OpenGL 3.3 core (or, built
// with GIMBAL_GL_ES, OpenGL ES 3.0 / WebGL2: render/gl.h) into whatever
// framebuffer is current: a GLFW window or an OSMesa buffer.
//
// Features: two viewports (Euler left, quaternion right) with lit meshes (a
// key and a fill light, hemisphere ambient, Blinn–Phong specular, a rim),
// glTF materials and base colour textures, anti-aliasing (4× multisampling on
// hardware GL; on software GL, where multisampling costs several times the
// whole frame and any full-screen filter as much as the frame again, edge
// anti-aliasing: blended strips along the silhouettes, silhouette.h), and
// Dear ImGui draw data on top.
// The renderer never creates a context: a shell makes one current and passes
// its loader (glfwGetProcAddress or OSMesaGetProcAddress) to create().
#pragma once

#include "assets/model.h"
#include "render/gl.h"
#include "render/imgui_renderer.h"
#include "render/silhouette.h"
#include "scene/frame.h"

#include "core/name_table.h"

#include <memory>
#include <vector>

struct ImDrawData;

namespace gimbal {

// Edges: silhouette strips (silhouette.h); Fxaa: the post-process filter,
// kept for comparison; Msaa4: 4× multisampling.
enum class AntiAliasing { Auto, None, Edges, Fxaa, Msaa4 };

struct RendererOptions {
    AntiAliasing antiAliasing = AntiAliasing::Auto;  // Auto: MSAA on hardware, edges on software
    // A frame's GL errors are asked for (glGetError) after every
    // `errorCheckFrames`-th frame and on the first. In a browser each ask is
    // a round trip to the GPU process, which first finishes the frames
    // before it: under SwiftShader it took 20–60 ms of every frame
    // (docs/web.md), so the web page asks less often.
    int errorCheckFrames = 1;
    // Interactive frames (setInteractive) without the edge strips as well:
    // the web page under SwiftShader, where they cost a sixth of a frame
    // (docs/web.md); the still frame drawn when the motion stops has them.
    bool edgesOnlyWhenStill = false;
};

// As --aa takes them and the benchmarks print them ("auto" before a
// renderer resolves it).
inline constexpr NameTable<AntiAliasing, 5> kAntiAliasingNames{{{
    {AntiAliasing::Auto, "auto"},
    {AntiAliasing::None, "none"},
    {AntiAliasing::Edges, "edges"},
    {AntiAliasing::Fxaa, "fxaa"},
    {AntiAliasing::Msaa4, "msaa"},
}}};
inline const char* antiAliasingName(AntiAliasing mode) { return kAntiAliasingNames.nameOf(mode); }

class Renderer {
public:
    static Result<std::unique_ptr<Renderer>> create(GlLoader load, const RendererOptions& options = {});
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    const GlInfo& info() const { return info_; }
    AntiAliasing antiAliasing() const { return antiAliasing_; }

    // The body drawn in both views. `fit`: centre and scale the model by its
    // bounds so it reaches kBodyReach (user models); otherwise it is the
    // built-in sword, placed by its known axes (swordPlacement, frame.h).
    void setBody(const Model& model, bool fit);

    // While something moves (a drag, a playing path), a window may ask for
    // interactive frames: they skip FXAA, which on software GL costs about
    // as much as the meshes, and the still frame drawn when the motion stops
    // is filtered again. Edge anti-aliasing and multisampling are kept
    // (the edge strips too, unless RendererOptions::edgesOnlyWhenStill).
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
    Result<bool> init(GlLoader load, const RendererOptions& options);
    Result<bool> ensureTargets(int width, int height);
    // The view's opaque items, or (seeThroughPass) those with alpha < 1.
    void drawView(const ViewDescription& view, int frameHeight, bool seeThroughPass);
    // The pixels (x, y from the bottom, width, height) that the view's meshes
    // can cover, so FXAA can skip the empty background.
    glm::ivec4 coveredRect(const ViewDescription& view, int frameHeight) const;
    // Uniform locations of a program drawing lit surfaces, looked up once.
    struct SurfaceUniforms {
        GLint model = -1, normalMatrix = -1, view = -1, projection = -1;
        GLint baseColor = -1, metallic = -1, roughness = -1, hasTexture = -1;
        GLint viewportSize = -1, width = -1;  // edge strips only
        void lookUp(GLuint program);
    };
    void setSurface(const SurfaceUniforms& uniforms, const GpuMesh& mesh, const glm::mat4& transform,
                    const glm::vec4& tint);
    void drawMesh(const GpuMesh& mesh, const glm::mat4& transform, const glm::vec4& tint);
    void drawEdgeStrips(const FrameDescription& frame);

    GlInfo info_;
    SurfaceUniforms meshUniforms_;
    SurfaceUniforms edgeUniforms_;
    GLint fxaaTexel_ = -1;
    AntiAliasing antiAliasing_ = AntiAliasing::Fxaa;
    bool interactive_ = false;
    int errorCheckFrames_ = 1;
    bool edgesOnlyWhenStill_ = false;
    long framesRendered_ = 0;
    GlObject meshProgram_;
    GlObject fxaaProgram_;
    GlObject edgeProgram_;
    GlObject stripVao_;
    GlObject stripBuffer_;
    std::size_t stripBufferBytes_ = 0;
    std::vector<StripVertex> strips_;  // this frame's, reused to keep its memory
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
    GlObject sceneColor_;  // texture (FXAA/None) or multisample renderbuffer (MSAA)
    GlObject sceneDepth_;
};

}  // namespace gimbal
