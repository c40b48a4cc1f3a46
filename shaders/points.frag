#version 330 core
in vec3 vColor;
out vec4 fragColor;

void main() {
  vec2 q = gl_PointCoord * 2.0 - 1.0;
  float r2 = dot(q, q);
  if (r2 > 1.0) discard;
  // Shade the disc like a small sphere lit from the viewer, with a dark rim.
  float z = sqrt(1.0 - r2);
  vec3 c = vColor * (0.35 + 0.65 * z);
  if (r2 > 0.72) c *= 0.35;
  fragColor = vec4(c, 1.0);
}
