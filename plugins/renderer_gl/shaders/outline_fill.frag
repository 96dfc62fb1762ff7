#version 330 core
// The outline style's first pass: a flat two-tone fill of each surface's colour, and for the edge
// pass the view normal (octahedral, two numbers), the distance from the camera (0 where nothing
// was drawn) and the mesh's id, so that borders between meshes (hand and sleeve, eye and lid)
// become lines as well.
in vec3 vWorldPosition;
in vec3 vViewPosition;
in vec3 vViewNormal;
in vec4 vColour;

uniform float uMeshId;  // 0 the environment box, 1 + the mesh's index

layout(location = 0) out vec4 outFill;
layout(location = 1) out vec4 outNormalDepth;

vec3 encodeSrgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
}

// A unit vector folded onto the octahedron |x| + |y| + |z| = 1 and flattened to two numbers.
vec2 octahedral(vec3 n) {
  n /= abs(n.x) + abs(n.y) + abs(n.z);
  vec2 signs = vec2(n.x >= 0.0 ? 1.0 : -1.0, n.y >= 0.0 ? 1.0 : -1.0);
  return n.z >= 0.0 ? n.xy : (1.0 - abs(n.yx)) * signs;
}

void main() {
  vec3 n = normalize(vViewNormal);
  if (!gl_FrontFacing) n = -n;
  const vec3 keyDirection = normalize(vec3(-0.45, 0.55, 0.70));
  float lit = dot(n, keyDirection) > 0.05 ? 1.0 : 0.80;
  // Lighter than life so the lines read on every colour.
  vec3 fill = mix(vColour.rgb, vec3(1.0), 0.30) * lit;
  outFill = vec4(encodeSrgb(fill), 1.0);
  outNormalDepth = vec4(octahedral(n), -vViewPosition.z, uMeshId);
}
