#version 330 core
// Lighting in view space, so the picture reads the same from every orbit:
// a key light from the upper left, a dim fill from the right, a hemisphere
// ambient, Blinn–Phong specular and a soft rim that separates the shapes
// from the dark background on a projector.
in vec3 vNormalView;
in vec3 vPositionView;
in vec2 vTexcoord;

uniform vec4 uBaseColor;
uniform float uMetallic;
uniform float uRoughness;
uniform bool uHasTexture;
uniform sampler2D uTexture;

out vec4 fragColor;

void main() {
    vec4 base = uBaseColor;
    if (uHasTexture) base *= texture(uTexture, vTexcoord);

    vec3 n = normalize(vNormalView);
    vec3 v = normalize(-vPositionView);
    if (dot(n, v) < 0.0) n = -n;  // thin or open models: light both sides

    const vec3 keyDir = normalize(vec3(-0.45, 0.65, 0.62));
    const vec3 fillDir = normalize(vec3(0.7, -0.1, 0.4));
    float key = max(dot(n, keyDir), 0.0);
    float fill = max(dot(n, fillDir), 0.0);
    float hemi = 0.5 + 0.5 * n.y;

    float shininess = mix(140.0, 12.0, clamp(uRoughness, 0.0, 1.0));
    float spec = pow(max(dot(n, normalize(keyDir + v)), 0.0), shininess);
    float specStrength = mix(0.25, 0.9, clamp(uMetallic, 0.0, 1.0)) * (1.0 - 0.6 * uRoughness);
    vec3 specColor = mix(vec3(1.0), base.rgb, 0.5 * uMetallic);

    float rim = pow(1.0 - max(dot(n, v), 0.0), 3.0);

    vec3 color = base.rgb * (0.22 + 0.16 * hemi + 0.72 * key + 0.22 * fill)
               + specColor * spec * specStrength
               + vec3(0.16, 0.19, 0.25) * rim;
    fragColor = vec4(color, base.a);
}
