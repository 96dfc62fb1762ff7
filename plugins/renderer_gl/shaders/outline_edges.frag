#version 330 core
// The outline style's second pass: lines where the first pass shows a silhouette (surface against
// background), a fold (a jump in the depth's slope), a crease (a jump in the normal) or the border
// between two meshes. The first pass ran at uScale x the target's size into a cell of a larger
// framebuffer; each target pixel averages its uScale x uScale samples, which anti-aliases the
// lines. One texel of uNormalDepth holds all an edge test needs (normal, distance, mesh id), so a
// sample costs five fetches and the fill's colour one more.
uniform sampler2D uFill;         // sRGB colour
uniform sampler2D uNormalDepth;  // octahedral view normal (xy), distance (z, 0: nothing), mesh id (w)
uniform int uScale;
uniform int uLineRadius;   // in first-pass pixels
uniform vec2 uOrigin;      // the target viewport's lower left corner, pixels
uniform ivec2 uCellOrigin; // this scene's cell in the first pass's framebuffer, pixels
uniform ivec2 uCellLast;   // its last pixel (inclusive)
uniform vec3 uBackground;  // sRGB
uniform vec3 uLineColour;  // sRGB
uniform float uFoldThreshold;    // relative depth-slope jump that makes a line
uniform float uCreaseThreshold;  // 1 - cos(angle) between normals that makes a line

out vec4 outColour;

vec4 at(ivec2 p) {
  return texelFetch(uNormalDepth, clamp(p, uCellOrigin, uCellLast), 0);
}

vec3 unfold(vec2 e) {
  vec3 n = vec3(e, 1.0 - abs(e.x) - abs(e.y));
  vec2 t = vec2(max(-n.z, 0.0));
  n.xy -= t * sign(n.xy);
  return normalize(n);
}

// How much of a line a sample is, branch-free (a branch costs every lane both ways on llvmpipe).
float edgeAt(ivec2 p, vec4 centre) {
  float centreSurface = step(1e-9, centre.z);
  vec3 centreNormal = unfold(centre.xy);
  float edge = 0.0;
  for (int axis = 0; axis < 2; ++axis) {
    ivec2 offset = axis == 0 ? ivec2(uLineRadius, 0) : ivec2(0, uLineRadius);
    vec4 a = at(p - offset);
    vec4 b = at(p + offset);
    float aSurface = step(1e-9, a.z), bSurface = step(1e-9, b.z);
    // A silhouette: surface on one side, nothing on the other.
    edge = max(edge, max(abs(aSurface - centreSurface), abs(bSurface - centreSurface)));
    float allSurface = centreSurface * aSurface * bSurface;
    // A fold: the depth is not linear across the centre (the surface behind or in front).
    float fold = step(uFoldThreshold * centre.z, abs(a.z + b.z - 2.0 * centre.z));
    // A border between meshes.
    float border = step(0.25, max(abs(a.w - centre.w), abs(b.w - centre.w)));
    edge = max(edge, allSurface * max(fold, border));
    // A crease: the normal turns sharply.
    float crease = max(1.0 - dot(centreNormal, unfold(a.xy)), 1.0 - dot(centreNormal, unfold(b.xy)));
    edge = max(edge, allSurface * 0.85 * step(uCreaseThreshold, crease));
  }
  return edge;
}

void main() {
  ivec2 pixel = uCellOrigin + ivec2(gl_FragCoord.xy - uOrigin) * uScale;
  vec3 sum = vec3(0.0);
  for (int sy = 0; sy < uScale; ++sy) {
    for (int sx = 0; sx < uScale; ++sx) {
      ivec2 p = pixel + ivec2(sx, sy);
      vec4 centre = at(p);
      vec3 base = mix(uBackground, texelFetch(uFill, p, 0).rgb, step(1e-9, centre.z));
      sum += mix(base, uLineColour, edgeAt(p, centre));
    }
  }
  outColour = vec4(sum / float(uScale * uScale), 1.0);
}
