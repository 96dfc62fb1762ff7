#version 330 core
uniform vec3 uLineColour;  // sRGB
out vec4 outColour;
void main() { outColour = vec4(uLineColour, 1.0); }
