#version 330 core
// Dear ImGui's draw data: 2D positions in pixels, texture coordinates into
// the font atlas, and a per-vertex colour. Solid shapes (boxes, plot lines)
// point at the atlas's white texel: they are marked so that the fragment
// shader skips the texture read, which on software GL costs more than the
// rest of the shading.
layout(location = 0) in vec2 aPosition;
layout(location = 1) in vec2 aTexcoord;
layout(location = 2) in vec4 aColor;

uniform mat4 uProjection;
uniform vec2 uWhiteTexcoord;   // ImFontAtlas::TexUvWhitePixel

out vec2 vTexcoord;
out vec4 vColor;
out float vSolid;   // 1 on a triangle whose corners all sample the white texel

void main() {
    vTexcoord = aTexcoord;
    vColor = aColor;
    vSolid = all(equal(aTexcoord, uWhiteTexcoord)) ? 1.0 : 0.0;
    gl_Position = uProjection * vec4(aPosition, 0.0, 1.0);
}
