#version 330 core
// The outline style's lines: one instance per segment (its two world-space ends), drawn as a
// quad (two triangles) widened across the segment in pixels and lengthened by half the width at both
// ends, so that the segments of a contour join without gaps. A contour lies where the surface
// turns away: just inside it the surface is nearer the camera and would hide the line's inner half.
// The fills are pushed back by their slope (polygon offset) for that, and both ends are pulled
// towards the camera by half a line width's worth of depth along the line of sight (which leaves
// them where they are on screen).
layout(location = 0) in vec3 inFrom;
layout(location = 1) in vec3 inTo;

uniform mat4 uViewProjection;
uniform vec3 uEye;           // perspective: the camera; pulled a fraction uPull of the way to it
uniform vec3 uPullVector;    // orthographic: the pull, world units (zero for perspective)
uniform float uPull;
uniform vec2 uHalfViewport;  // half the viewport's size, pixels
uniform float uHalfWidth;    // half the line width, pixels

out float vAcross;  // pixels from the segment's middle line, signed

void main() {
  vec4 a = uViewProjection * vec4(mix(inFrom, uEye, uPull) + uPullVector, 1.0);
  vec4 b = uViewProjection * vec4(mix(inTo, uEye, uPull) + uPullVector, 1.0);
  // A segment that reaches behind the camera (an edge of the environment box) is cut at a plane
  // just in front of it, where the division by w is still meaningful.
  const float nearest = 1e-4;
  if (a.w < nearest && b.w < nearest) {
    gl_Position = vec4(0.0, 0.0, 2.0, 1.0);  // outside the view volume: nothing drawn
    return;
  }
  if (a.w < nearest) a = mix(a, b, (nearest - a.w) / (b.w - a.w));
  if (b.w < nearest) b = mix(b, a, (nearest - b.w) / (a.w - b.w));
  vec2 along = (b.xy / b.w - a.xy / a.w) * uHalfViewport;
  float pixels = length(along);
  vec2 direction = pixels > 1e-6 ? along / pixels : vec2(1.0, 0.0);
  vec2 across = vec2(-direction.y, direction.x);
  // Corners 0, 1 at the start, 2, 3 at the end; even corners on one side, odd on the other.
  int corner = gl_VertexID;  // 0..3, two triangles from the index buffer
  float end = float(corner >> 1);
  float side = float(corner & 1) * 2.0 - 1.0;
  vec4 p = mix(a, b, end);
  // One pixel wider on each side than the line, for its anti-aliased edge.
  float reach = uHalfWidth + 1.0;
  vAcross = side * reach;
  vec2 offset = (across * side + direction * (end * 2.0 - 1.0)) * reach;
  p.xy += offset / uHalfViewport * p.w;
  gl_Position = p;
}
