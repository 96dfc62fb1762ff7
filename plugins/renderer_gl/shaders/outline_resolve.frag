#version 330 core
// The outline style's last pass: each target pixel averages the uScale x uScale pixels of its
// scene's cell in the larger framebuffer the fills and lines were drawn into (anti-aliasing).
uniform sampler2D uColour;  // sRGB
uniform int uScale;
uniform vec2 uOrigin;       // the target viewport's lower left corner, pixels
uniform ivec2 uCellOrigin;  // this scene's cell, pixels

out vec4 outColour;

void main() {
  ivec2 pixel = uCellOrigin + ivec2(gl_FragCoord.xy - uOrigin) * uScale;
  vec3 sum = vec3(0.0);
  for (int sy = 0; sy < uScale; ++sy) {
    for (int sx = 0; sx < uScale; ++sx) sum += texelFetch(uColour, pixel + ivec2(sx, sy), 0).rgb;
  }
  outColour = vec4(sum / float(uScale * uScale), 1.0);
}
