#version 330 core
// The life-like style: three lights fixed to the camera (a warm key from the upper left, a cool
// fill from the right, a rim from behind), a sky/ground ambient, wrapped diffuse light on skin
// for its softness, and a specular highlight per material. Colours are linear; the output is
// encoded to sRGB here.
in vec3 vWorldPosition;
in vec3 vViewPosition;
in vec3 vViewNormal;
in vec4 vColour;

uniform int uMaterial;  // 0 cloth, 1 skin, 2 eye, 3 environment box
uniform vec3 uViewUp;   // the world's up direction in view space
// Environment box: the floor's height and a soft shadow under the body (world x, z, radius).
uniform float uFloorY;
uniform vec3 uShadow;

out vec4 outColour;

// sRGB encoding. Above the linear toe, 1.055 c^(1/2.4) - 0.055 as a polynomial of degree 5 in
// sqrt(c) (least squares over the curve; at most a quarter of an 8-bit level off): llvmpipe's
// pow() per channel cost about a seventh of a life-like frame.
vec3 encodeSrgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  vec3 x = sqrt(c);
  vec3 curve =
      ((((0.3705292 * x - 1.21171527) * x + 1.60945982) * x - 1.21143579) * x + 1.48143467) * x -
      0.03793377;
  return mix(c * 12.92, curve, step(0.0031308, c));
}

float wrapped(vec3 n, vec3 l, float wrap) {
  return max((dot(n, l) + wrap) / (1.0 + wrap), 0.0);
}

void main() {
  vec3 n = normalize(vViewNormal);
  if (!gl_FrontFacing) n = -n;
  vec3 v = normalize(-vViewPosition);
  vec3 albedo = vColour.rgb;

  const vec3 keyDirection = normalize(vec3(-0.45, 0.55, 0.70));
  const vec3 keyColour = vec3(1.00, 0.96, 0.90) * 0.95;
  const vec3 fillDirection = normalize(vec3(0.70, 0.10, 0.55));
  const vec3 fillColour = vec3(0.62, 0.68, 0.80) * 0.38;
  const vec3 rimDirection = normalize(vec3(0.15, 0.50, -0.85));
  const vec3 rimColour = vec3(1.0) * 0.30;

  float wrap = uMaterial == 1 ? 0.40 : 0.12;
  float shininess = 12.0;
  float specular = 0.03;
  if (uMaterial == 1) {
    shininess = 36.0;
    specular = 0.07;
  } else if (uMaterial == 2) {
    shininess = 140.0;
    specular = 0.65;
  } else if (uMaterial == 3) {
    specular = 0.0;
    wrap = 0.3;
  }

  float up = dot(n, uViewUp) * 0.5 + 0.5;
  vec3 ambient = mix(vec3(0.17, 0.16, 0.15), vec3(0.34, 0.36, 0.40), up);
  float keyLight = wrapped(n, keyDirection, wrap);
  vec3 diffuse = keyColour * keyLight + fillColour * wrapped(n, fillDirection, wrap) +
                 rimColour * wrapped(n, rimDirection, 0.0);
  vec3 colour = albedo * (ambient + diffuse);
  if (uMaterial == 1) {
    // Light scattered under the skin reddens the edge of the lit side.
    float terminator = keyLight * (1.0 - max(dot(n, keyDirection), 0.0));
    colour += albedo * vec3(0.30, 0.08, 0.04) * terminator;
  }
  vec3 h = normalize(keyDirection + v);
  colour += keyColour * specular * pow(max(dot(n, h), 0.0), shininess);
  if (uMaterial == 3) {
    // Floor: a faint grid every 25 cm and a soft shadow under the signer.
    if (abs(vWorldPosition.y - uFloorY) < 1e-3) {
      vec2 cell = abs(fract(vWorldPosition.xz / 0.25 + 0.5) - 0.5) / fwidth(vWorldPosition.xz / 0.25);
      float line = 1.0 - clamp(min(cell.x, cell.y), 0.0, 1.0);
      colour *= 1.0 - 0.12 * line;
      float d = length(vWorldPosition.xz - uShadow.xy) / uShadow.z;
      colour *= 1.0 - 0.35 * exp(-d * d * 2.5);
    }
  }
  outColour = vec4(encodeSrgb(colour), 1.0);
}
