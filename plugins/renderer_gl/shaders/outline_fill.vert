#version 330 core
// The outline style's fills: each surface's colour lighter than life in two tones, lit and in
// shade, made once per vertex colour on the CPU (sRGB encoding per vertex or fragment every frame
// cost llvmpipe a fifth of a thumbnail's fill); the fragment shader chooses between them by the
// normal.
layout(location = 0) in vec3 inPosition;  // world, metres
layout(location = 1) in vec3 inNormal;    // world, unit
layout(location = 3) in vec4 inLit;       // sRGB
layout(location = 4) in vec4 inShade;     // sRGB

uniform mat4 uViewProjection;
uniform mat4 uView;

out vec3 vViewNormal;
out vec3 vLit;
out vec3 vShade;

void main() {
  vViewNormal = mat3(uView) * inNormal;
  vLit = inLit.rgb;
  vShade = inShade.rgb;
  gl_Position = uViewProjection * vec4(inPosition, 1.0);
}
