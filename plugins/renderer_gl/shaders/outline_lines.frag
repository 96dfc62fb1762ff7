#version 330 core
// The outline style's lines: the line colour, faded out over the last pixel of each side
// (anti-aliasing). Drawn with min blending, so that overlapping segments of a contour do not
// darken each other and a line only ever darkens what is under it.
uniform vec3 uLineColour;  // sRGB
uniform float uHalfWidth;  // pixels
in float vAcross;
out vec4 outColour;
void main() {
  float coverage = clamp(uHalfWidth + 0.5 - abs(vAcross), 0.0, 1.0);
  outColour = vec4(mix(vec3(1.0), uLineColour, coverage), 1.0);
}
