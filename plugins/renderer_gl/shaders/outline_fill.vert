#version 330 core
// The outline style's fills: each surface's colour lighter than life, in two tones, lit and in
// shade. Both tones are made here, per vertex (sRGB encoding per fragment costs llvmpipe more than
// the rest of the fill); the fragment shader only chooses between them by the normal.
layout(location = 0) in vec3 inPosition;  // world, metres
layout(location = 1) in vec3 inNormal;    // world, unit
layout(location = 2) in vec4 inColour;    // linear RGBA

uniform mat4 uViewProjection;
uniform mat4 uView;

out vec3 vViewNormal;
out vec3 vLit;    // sRGB
out vec3 vShade;  // sRGB

vec3 encodeSrgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
}

void main() {
  vViewNormal = mat3(uView) * inNormal;
  vec3 light = mix(inColour.rgb, vec3(1.0), 0.30);
  vLit = encodeSrgb(light);
  vShade = encodeSrgb(light * 0.80);
  gl_Position = uViewProjection * vec4(inPosition, 1.0);
}
