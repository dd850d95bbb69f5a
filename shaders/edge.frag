#version 330 core
// Edge anti-aliasing strips: the surface's own shading (shading.frag) with
// a coverage that falls from 1 on the edge to 0 one strip width out.
in vec3 vNormalView;
in vec2 vTexcoord;
noperspective in float vOutward;

uniform float uWidth;

out vec4 fragColor;

vec4 shadeSurface(vec3 normalView, vec2 texcoord);

void main() {
    vec4 color = shadeSurface(vNormalView, vTexcoord);
    fragColor = vec4(color.rgb, color.a * clamp(1.0 - vOutward / uWidth, 0.0, 1.0));
}
