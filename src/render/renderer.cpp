#include "render/renderer.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "assets/procedural.h"

namespace gimbal {

struct Renderer::GpuMesh {
    glm::vec3 boundsMin{0.0f};
    glm::vec3 boundsMax{0.0f};
    GlObject vao;
    GlObject vertices;
    GlObject indices;
    GLsizei indexCount = 0;
    glm::vec4 baseColor{1.0f};
    float metallic = 0.0f;
    float roughness = 0.5f;
    GLuint texture = 0;  // 0: none
    bool cullBackFaces = false;  // closed shapes, and glTF materials that are not double-sided
    Primitive source;  // kept for the silhouettes of edge anti-aliasing
    EdgeList edges;
};

void Renderer::SurfaceUniforms::lookUp(GLuint program) {
    model = glGetUniformLocation(program, "uModel");
    normalMatrix = glGetUniformLocation(program, "uNormalMatrix");
    view = glGetUniformLocation(program, "uView");
    projection = glGetUniformLocation(program, "uProjection");
    baseColor = glGetUniformLocation(program, "uBaseColor");
    metallic = glGetUniformLocation(program, "uMetallic");
    roughness = glGetUniformLocation(program, "uRoughness");
    hasTexture = glGetUniformLocation(program, "uHasTexture");
    viewportSize = glGetUniformLocation(program, "uViewportSize");
    width = glGetUniformLocation(program, "uWidth");
    glUseProgram(program);
    glUniform1i(glGetUniformLocation(program, "uTexture"), 0);
}

namespace {

constexpr int kMeshKinds = 10;

struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec2 texcoord;
};

// The outer pixel of a silhouette gets the coverage of the strip one pixel
// wide; a wider strip would only blur.
constexpr float kEdgeStripWidth = 1.0f;

void uploadPrimitive(const Primitive& primitive, GLuint vao, GLuint vbo, GLuint ibo) {
    std::vector<Vertex> vertices(primitive.positions.size());
    for (std::size_t i = 0; i < vertices.size(); ++i) {
        vertices[i].position = primitive.positions[i];
        vertices[i].normal = i < primitive.normals.size() ? primitive.normals[i] : glm::vec3(0, 0, 1);
        vertices[i].texcoord = i < primitive.texcoords.size() ? primitive.texcoords[i] : glm::vec2(0.0f);
    }
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    GL_CHECK(glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)), vertices.data(),
                          GL_STATIC_DRAW));
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
    GL_CHECK(glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                          static_cast<GLsizeiptr>(primitive.indices.size() * sizeof(std::uint32_t)),
                          primitive.indices.data(), GL_STATIC_DRAW));
    const auto stride = static_cast<GLsizei>(sizeof(Vertex));
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(Vertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(Vertex, normal)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(Vertex, texcoord)));
    glBindVertexArray(0);
}

// A cylinder without its caps: pieces of a trail meet end to end.
Primitive openTube(int segments) {
    Primitive tube = makeCylinder(1.0f, 1.0f, segments);
    const std::size_t sideIndices = static_cast<std::size_t>(segments) * 6;  // makeCylinder: the side first
    tube.indices.resize(sideIndices);
    return tube;
}

bool seeThrough(const DrawItem& item) { return item.color.a < 1.0f; }

Primitive shapeFor(MeshKind kind) {
    switch (kind) {
        case MeshKind::RingOuter: return makeTorus(kRingRadius[0], kRingTubeRadius, 48, 8);
        case MeshKind::RingMiddle: return makeTorus(kRingRadius[1], kRingTubeRadius, 48, 8);
        case MeshKind::RingInner: return makeTorus(kRingRadius[2], kRingTubeRadius, 48, 8);
        case MeshKind::Pin: return makeCylinder(kPinRadius, 1.0f, 12);
        case MeshKind::Arrow: return makeArrow(0.022f, 0.065f, 0.14f, 16);
        case MeshKind::Sphere: return makeSphere(1.0f, 8, 12);
        case MeshKind::Trail: return openTube(6);
        case MeshKind::Globe: return makeSphere(1.0f, 24, 48);
        case MeshKind::Line: return makeCylinder(1.0f, 1.0f, 8);
        case MeshKind::Body: break;
    }
    return {};
}

}  // namespace

Result<std::unique_ptr<Renderer>> Renderer::create(GlLoader load, const RendererOptions& options) {
    std::unique_ptr<Renderer> renderer(new Renderer());
    auto ok = renderer->init(load, options);
    if (!ok) return Result<std::unique_ptr<Renderer>>::failure(ok.error());
    return Result<std::unique_ptr<Renderer>>::success(std::move(renderer));
}

Renderer::~Renderer() = default;

Result<bool> Renderer::init(GlLoader load, const RendererOptions& options) {
    auto info = loadGl(load);
    if (!info) return Result<bool>::failure(info.error());
    info_ = info.value();
    antiAliasing_ = options.antiAliasing;
    errorCheckFrames_ = std::max(1, options.errorCheckFrames);
    edgesOnlyWhenStill_ = options.edgesOnlyWhenStill;
    if (antiAliasing_ == AntiAliasing::Auto) antiAliasing_ = info_.software ? AntiAliasing::Edges : AntiAliasing::Msaa4;

    auto mesh = buildProgram(ShaderProgram::Mesh);
    if (!mesh) return Result<bool>::failure(mesh.error());
    meshProgram_ = mesh.take();
    meshUniforms_.lookUp(meshProgram_.id());

    auto edge = buildProgram(ShaderProgram::Edge);
    if (!edge) return Result<bool>::failure(edge.error());
    edgeProgram_ = edge.take();
    edgeUniforms_.lookUp(edgeProgram_.id());
    stripVao_ = GlObject::vertexArray();
    stripBuffer_ = GlObject::buffer();
    glBindVertexArray(stripVao_.id());
    glBindBuffer(GL_ARRAY_BUFFER, stripBuffer_.id());
    constexpr auto stride = static_cast<GLsizei>(sizeof(StripVertex));
    const auto attribute = [](GLuint location, GLint size, std::size_t offset) {
        glEnableVertexAttribArray(location);
        glVertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offset));
    };
    attribute(0, 3, offsetof(StripVertex, position));
    attribute(1, 3, offsetof(StripVertex, other));
    attribute(2, 3, offsetof(StripVertex, inside));
    attribute(3, 3, offsetof(StripVertex, normal));
    attribute(4, 3, offsetof(StripVertex, insideNormal));
    attribute(5, 2, offsetof(StripVertex, texcoord));
    attribute(6, 1, offsetof(StripVertex, outward));
    glBindVertexArray(0);

    auto fxaa = buildProgram(ShaderProgram::Fxaa);
    if (!fxaa) return Result<bool>::failure(fxaa.error());
    fxaaProgram_ = fxaa.take();
    glUseProgram(fxaaProgram_.id());
    glUniform1i(glGetUniformLocation(fxaaProgram_.id(), "uColor"), 0);
    fxaaTexel_ = glGetUniformLocation(fxaaProgram_.id(), "uTexel");
    emptyVao_ = GlObject::vertexArray();

    shapeMeshes_.resize(kMeshKinds);
    for (int k = 0; k < kMeshKinds; ++k) {
        const auto kind = static_cast<MeshKind>(k);
        if (kind == MeshKind::Body) continue;
        GpuMesh& gpu = shapeMeshes_[static_cast<std::size_t>(k)];
        const Primitive shape = shapeFor(kind);
        gpu.vao = GlObject::vertexArray();
        gpu.vertices = GlObject::buffer();
        gpu.indices = GlObject::buffer();
        uploadPrimitive(shape, gpu.vao.id(), gpu.vertices.id(), gpu.indices.id());
        gpu.indexCount = static_cast<GLsizei>(shape.indices.size());
        Model bounds;
        bounds.primitives.push_back(shape);
        updateBounds(bounds);
        gpu.boundsMin = bounds.boundsMin;
        gpu.boundsMax = bounds.boundsMax;
        gpu.metallic = 0.35f;
        gpu.roughness = 0.35f;
        gpu.cullBackFaces = true;  // closed, wound counter-clockwise outwards
        gpu.edges = buildEdgeList(shape);
        gpu.source = shape;
    }

    auto ui = ui_.init();
    if (!ui) return ui;
    const std::string errors = takeGlErrors();
    if (!errors.empty()) return Result<bool>::failure("renderer setup: " + errors);
    return Result<bool>::success(true);
}

void Renderer::setBody(const Model& model, bool fit) {
    bodyMeshes_.clear();
    bodyTextures_.clear();
    for (const Texture& texture : model.textures) {
        GlObject gl = GlObject::texture();
        glBindTexture(GL_TEXTURE_2D, gl.id());
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        GL_CHECK(glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, texture.width, texture.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                              texture.rgba.data()));
        GL_CHECK(glGenerateMipmap(GL_TEXTURE_2D));
        bodyTextures_.push_back(std::move(gl));
    }
    for (const Primitive& primitive : model.primitives) {
        GpuMesh gpu;
        gpu.vao = GlObject::vertexArray();
        gpu.vertices = GlObject::buffer();
        gpu.indices = GlObject::buffer();
        uploadPrimitive(primitive, gpu.vao.id(), gpu.vertices.id(), gpu.indices.id());
        gpu.indexCount = static_cast<GLsizei>(primitive.indices.size());
        gpu.edges = buildEdgeList(primitive);
        gpu.source = primitive;
        if (primitive.material >= 0 && static_cast<std::size_t>(primitive.material) < model.materials.size()) {
            const Material& material = model.materials[static_cast<std::size_t>(primitive.material)];
            gpu.baseColor = material.baseColorFactor;
            gpu.metallic = material.metallic;
            gpu.roughness = material.roughness;
            gpu.cullBackFaces = !material.doubleSided;
            if (material.baseColorTexture >= 0 &&
                static_cast<std::size_t>(material.baseColorTexture) < bodyTextures_.size())
                gpu.texture = bodyTextures_[static_cast<std::size_t>(material.baseColorTexture)].id();
        } else {
            gpu.baseColor = glm::vec4(0.8f, 0.8f, 0.82f, 1.0f);
            gpu.cullBackFaces = true;  // glTF's default material is single-sided
        }
        bodyMeshes_.push_back(std::move(gpu));
    }
    // Either way the body reaches kBodyReach, inside the inner ring.
    bodyTransform_ = fit ? fitTransform(model, kBodyReach) : swordPlacement();
    bodyBoundsMin_ = model.boundsMin;
    bodyBoundsMax_ = model.boundsMax;
}

void Renderer::setUiFontAtlas(const unsigned char* rgba, int width, int height) {
    ui_.setFontAtlas(rgba, width, height);
}

Result<bool> Renderer::ensureTargets(int width, int height) {
    if (width == targetWidth_ && height == targetHeight_ && sceneFbo_) return Result<bool>::success(true);
    targetWidth_ = width;
    targetHeight_ = height;
    sceneFbo_ = GlObject::framebuffer();
    sceneDepth_ = GlObject::renderbuffer();
    glBindFramebuffer(GL_FRAMEBUFFER, sceneFbo_.id());
    const bool msaa = antiAliasing_ == AntiAliasing::Msaa4;  // otherwise FXAA's texture
    if (msaa) {
        sceneColor_ = GlObject::renderbuffer();
        glBindRenderbuffer(GL_RENDERBUFFER, sceneColor_.id());
        GL_CHECK(glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, width, height));
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, sceneColor_.id());
        glBindRenderbuffer(GL_RENDERBUFFER, sceneDepth_.id());
        GL_CHECK(glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_DEPTH_COMPONENT24, width, height));
    } else {
        sceneColor_ = GlObject::texture();
        glBindTexture(GL_TEXTURE_2D, sceneColor_.id());
        GL_CHECK(glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr));
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, sceneColor_.id(), 0);
        glBindRenderbuffer(GL_RENDERBUFFER, sceneDepth_.id());
        GL_CHECK(glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height));
    }
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, sceneDepth_.id());
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        targetWidth_ = targetHeight_ = 0;
        return Result<bool>::failure("off-screen framebuffer of " + std::to_string(width) + "x" +
                                     std::to_string(height) + " is incomplete (status " + std::to_string(status) + ")");
    }
    return Result<bool>::success(true);
}

void Renderer::setSurface(const SurfaceUniforms& uniforms, const GpuMesh& mesh, const glm::mat4& transform,
                          const glm::vec4& tint) {
    const glm::mat3 normalMatrix = glm::inverseTranspose(glm::mat3(transform));
    glUniformMatrix4fv(uniforms.model, 1, GL_FALSE, glm::value_ptr(transform));
    glUniformMatrix3fv(uniforms.normalMatrix, 1, GL_FALSE, glm::value_ptr(normalMatrix));
    const glm::vec4 color = mesh.baseColor * tint;
    glUniform4fv(uniforms.baseColor, 1, glm::value_ptr(color));
    glUniform1f(uniforms.metallic, mesh.metallic);
    glUniform1f(uniforms.roughness, mesh.roughness);
    glUniform1i(uniforms.hasTexture, mesh.texture != 0 ? 1 : 0);
    if (mesh.texture != 0) {
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, mesh.texture);
    }
}

void Renderer::drawMesh(const GpuMesh& mesh, const glm::mat4& transform, const glm::vec4& tint) {
    setSurface(meshUniforms_, mesh, transform, tint);
    // Back faces of closed meshes are never seen, and skipping them saves
    // software GL about half the triangles. A mirroring transform turns the
    // front faces clockwise.
    if (mesh.cullBackFaces) {
        glEnable(GL_CULL_FACE);
        glFrontFace(glm::determinant(glm::mat3(transform)) < 0.0f ? GL_CW : GL_CCW);
    }
    glBindVertexArray(mesh.vao.id());
    glDrawElements(GL_TRIANGLES, mesh.indexCount, GL_UNSIGNED_INT, nullptr);
    if (mesh.cullBackFaces) {
        glDisable(GL_CULL_FACE);
        glFrontFace(GL_CCW);
    }
}

void Renderer::drawEdgeStrips(const FrameDescription& frame) {
    // First every strip of the frame into one buffer, then one draw per mesh.
    struct Draw {
        const ViewDescription* view;
        const GpuMesh* mesh;
        glm::mat4 transform;
        glm::vec4 tint;
        GLint first;
        GLsizei count;
    };
    std::vector<Draw> draws;
    strips_.clear();
    const auto collect = [&](const ViewDescription& view, const GpuMesh& mesh, const glm::mat4& transform,
                             const glm::vec4& tint) {
        // The eye in the mesh's own frame, where the faces are.
        const glm::vec4 eye = glm::inverse(view.view * transform) * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
        const auto first = static_cast<GLint>(strips_.size());
        appendSilhouetteStrips(mesh.edges, mesh.source, glm::vec3(eye) / eye.w, strips_);
        const auto count = static_cast<GLsizei>(strips_.size()) - first;
        if (count > 0) draws.push_back({&view, &mesh, transform, tint, first, count});
    };
    for (const ViewDescription* view : {&frame.euler, &frame.quat}) {
        if (view->viewport.z <= 0 || view->viewport.w <= 0) continue;
        for (const DrawItem& item : view->items) {
            if (seeThrough(item)) continue;  // faint already; their edges need no smoothing
            if (item.mesh == MeshKind::Body) {
                for (const GpuMesh& mesh : bodyMeshes_)
                    collect(*view, mesh, item.transform * bodyTransform_, item.color);
            } else {
                collect(*view, shapeMeshes_[static_cast<std::size_t>(item.mesh)], item.transform, item.color);
            }
        }
    }
    if (draws.empty()) return;

    glBindVertexArray(stripVao_.id());
    glBindBuffer(GL_ARRAY_BUFFER, stripBuffer_.id());
    // The buffer only grows: a new store every frame costs llvmpipe fresh
    // pages to fault in.
    const std::size_t bytes = strips_.size() * sizeof(StripVertex);
    if (bytes > stripBufferBytes_) {
        stripBufferBytes_ = bytes + bytes / 2;
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(stripBufferBytes_), nullptr, GL_STREAM_DRAW);
    }
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), strips_.data());
    glUseProgram(edgeProgram_.id());
    glUniform1f(edgeUniforms_.width, kEdgeStripWidth);
    // Over what lies behind the edge, never over what is in front of it;
    // the target's alpha stays opaque.
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);
    const ViewDescription* current = nullptr;
    for (const Draw& draw : draws) {
        if (draw.view != current) {
            current = draw.view;
            const glm::ivec4& vp = current->viewport;
            glViewport(vp.x, frame.height - vp.y - vp.w, vp.z, vp.w);
            glUniformMatrix4fv(edgeUniforms_.view, 1, GL_FALSE, glm::value_ptr(current->view));
            glUniformMatrix4fv(edgeUniforms_.projection, 1, GL_FALSE, glm::value_ptr(current->projection));
            glUniform2f(edgeUniforms_.viewportSize, static_cast<float>(vp.z), static_cast<float>(vp.w));
        }
        setSurface(edgeUniforms_, *draw.mesh, draw.transform, draw.tint);
        glDrawArrays(GL_TRIANGLES, draw.first, draw.count);
    }
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
}

void Renderer::drawView(const ViewDescription& view, int frameHeight, bool seeThroughPass) {
    const glm::ivec4& vp = view.viewport;
    if (vp.z <= 0 || vp.w <= 0) return;
    glViewport(vp.x, frameHeight - vp.y - vp.w, vp.z, vp.w);
    glUniformMatrix4fv(meshUniforms_.view, 1, GL_FALSE, glm::value_ptr(view.view));
    glUniformMatrix4fv(meshUniforms_.projection, 1, GL_FALSE, glm::value_ptr(view.projection));
    for (const DrawItem& item : view.items) {
        if (seeThrough(item) != seeThroughPass) continue;
        if (item.mesh == MeshKind::Body) {
            const glm::mat4 transform = item.transform * bodyTransform_;
            for (const GpuMesh& mesh : bodyMeshes_) drawMesh(mesh, transform, item.color);
        } else {
            drawMesh(shapeMeshes_[static_cast<std::size_t>(item.mesh)], item.transform, item.color);
        }
    }
}

glm::ivec4 Renderer::coveredRect(const ViewDescription& view, int frameHeight) const {
    const glm::ivec4& vp = view.viewport;
    const glm::ivec4 whole(vp.x, frameHeight - vp.y - vp.w, vp.z, vp.w);
    const glm::mat4 viewProjection = view.projection * view.view;
    glm::vec2 low(1e9f);
    glm::vec2 high(-1e9f);
    for (const DrawItem& item : view.items) {
        const bool body = item.mesh == MeshKind::Body;
        const glm::mat4 transform = body ? item.transform * bodyTransform_ : item.transform;
        const GpuMesh* mesh = body ? nullptr : &shapeMeshes_[static_cast<std::size_t>(item.mesh)];
        const glm::vec3 lo = body ? bodyBoundsMin_ : mesh->boundsMin;
        const glm::vec3 hi = body ? bodyBoundsMax_ : mesh->boundsMax;
        for (int corner = 0; corner < 8; ++corner) {
            const glm::vec3 p((corner & 1) ? hi.x : lo.x, (corner & 2) ? hi.y : lo.y, (corner & 4) ? hi.z : lo.z);
            const glm::vec4 clip = viewProjection * transform * glm::vec4(p, 1.0f);
            if (clip.w <= 1e-3f) return whole;  // behind the eye: no useful bound
            const glm::vec2 ndc = glm::vec2(clip) / clip.w;
            low = glm::min(low, ndc);
            high = glm::max(high, ndc);
        }
    }
    if (low.x > high.x) return glm::ivec4(0);
    // NDC to pixels, two pixels wider for the edge filter's reach.
    const auto toPixel = [](float ndc, int origin, int size) {
        return static_cast<float>(origin) + (ndc * 0.5f + 0.5f) * static_cast<float>(size);
    };
    const int x0 = std::max(whole.x, static_cast<int>(std::floor(toPixel(low.x, whole.x, whole.z))) - 2);
    const int y0 = std::max(whole.y, static_cast<int>(std::floor(toPixel(low.y, whole.y, whole.w))) - 2);
    const int x1 = std::min(whole.x + whole.z, static_cast<int>(std::ceil(toPixel(high.x, whole.x, whole.z))) + 2);
    const int y1 = std::min(whole.y + whole.w, static_cast<int>(std::ceil(toPixel(high.y, whole.y, whole.w))) + 2);
    if (x1 <= x0 || y1 <= y0) return glm::ivec4(0);
    return {x0, y0, x1 - x0, y1 - y0};
}

Result<bool> Renderer::render(const FrameDescription& frame, ImDrawData* ui, GLuint targetFramebuffer) {
    // Without anti-aliasing, and with edge strips, the meshes go straight
    // into the target; for FXAA and MSAA into an off-screen target first.
    const bool skipped =
        antiAliasing_ == AntiAliasing::Fxaa || (antiAliasing_ == AntiAliasing::Edges && edgesOnlyWhenStill_);
    const AntiAliasing mode = interactive_ && skipped ? AntiAliasing::None : antiAliasing_;
    const bool offscreen = mode == AntiAliasing::Fxaa || mode == AntiAliasing::Msaa4;
    if (offscreen) {
        auto targets = ensureTargets(frame.width, frame.height);
        if (!targets) return targets;
    }
    glBindFramebuffer(GL_FRAMEBUFFER, offscreen ? sceneFbo_.id() : targetFramebuffer);
    glViewport(0, 0, frame.width, frame.height);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_BLEND);
    glClearColor(frame.background.r, frame.background.g, frame.background.b, 1.0f);
    // Depth and stencil together, though nothing uses the stencil: with a
    // packed depth-stencil buffer a depth-only clear must keep the stencil
    // bits, and llvmpipe then clears word by word under a mask (a fifth of a
    // 1080p window frame's CPU time) instead of filling.
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);  // per mesh (drawMesh): double-sided glTF materials keep both sides
    glUseProgram(meshProgram_.id());
    drawView(frame.euler, frame.height, false);
    drawView(frame.quat, frame.height, false);
    if (mode == AntiAliasing::Edges) drawEdgeStrips(frame);
    // See-through items over the opaque ones (front faces only: they are
    // closed shapes), blended, tested against the depth of what is drawn but
    // not hiding anything.
    glUseProgram(meshProgram_.id());
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    glDepthMask(GL_FALSE);
    drawView(frame.euler, frame.height, true);
    drawView(frame.quat, frame.height, true);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);

    if (mode == AntiAliasing::Msaa4) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, sceneFbo_.id());
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, targetFramebuffer);
        glBlitFramebuffer(0, 0, frame.width, frame.height, 0, 0, frame.width, frame.height, GL_COLOR_BUFFER_BIT,
                          GL_NEAREST);
    } else if (mode == AntiAliasing::Fxaa) {
        // Outside the meshes' rectangles the picture is plain background: a
        // clear gives it for free, and the filter, which on software GL costs
        // about as much per pixel as the lit meshes, runs only where edges can be.
        glBindFramebuffer(GL_FRAMEBUFFER, targetFramebuffer);
        glViewport(0, 0, frame.width, frame.height);
        glClear(GL_COLOR_BUFFER_BIT);
        glUseProgram(fxaaProgram_.id());
        glUniform2f(fxaaTexel_, 1.0f / static_cast<float>(frame.width), 1.0f / static_cast<float>(frame.height));
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, sceneColor_.id());
        glBindVertexArray(emptyVao_.id());
        glEnable(GL_SCISSOR_TEST);
        for (const ViewDescription* view : {&frame.euler, &frame.quat}) {
            const glm::ivec4 rect = coveredRect(*view, frame.height);
            if (rect.z <= 0 || rect.w <= 0) continue;
            glScissor(rect.x, rect.y, rect.z, rect.w);
            glDrawArrays(GL_TRIANGLES, 0, 3);
        }
        glDisable(GL_SCISSOR_TEST);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, targetFramebuffer);
    if (panelShown(frame)) {
        glViewport(0, 0, frame.width, frame.height);
        glEnable(GL_SCISSOR_TEST);
        glScissor(frame.panel.x, frame.height - frame.panel.y - frame.panel.w, frame.panel.z, frame.panel.w);
        glClearColor(frame.panelBackground.r, frame.panelBackground.g, frame.panelBackground.b, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glDisable(GL_SCISSOR_TEST);
    }
    ui_.render(ui, frame.width, frame.height);
    glBindVertexArray(0);

    if (framesRendered_++ % errorCheckFrames_ != 0) return Result<bool>::success(true);
    const std::string errors = takeGlErrors();
    if (!errors.empty()) return Result<bool>::failure("rendering the frame: " + errors);
    return Result<bool>::success(true);
}

}  // namespace gimbal
