#version 330 core
// The outline style's fills: the lit tone where the interpolated normal faces the key light, the
// shaded one elsewhere (both from the vertex shader), so that the lines drawn over them read on
// every colour.
in vec3 vViewNormal;
in vec3 vLit;
in vec3 vShade;

out vec4 outFill;

void main() {
  const vec3 keyDirection = vec3(-0.45, 0.55, 0.70);
  // dot(normalize(n), normalize(key)) > 0.05 without the square roots' cost per fragment.
  float facing = dot(vViewNormal, keyDirection) - 0.05 * length(keyDirection) * length(vViewNormal);
  // The border between the tones blended over about a pixel (anti-aliasing).
  float lit = smoothstep(-1.0, 1.0, facing / max(fwidth(facing), 1e-6));
  outFill = vec4(mix(vShade, vLit, lit), 1.0);
}
