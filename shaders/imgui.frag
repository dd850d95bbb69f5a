#version 330 core
in vec2 vTexcoord;
in vec4 vColor;
in float vSolid;

uniform sampler2D uTexture;

out vec4 fragColor;

void main() {
    // The white texel is exactly 1: the same colour without the read.
    fragColor = vSolid >= 1.0 ? vColor : vColor * texture(uTexture, vTexcoord);
}
