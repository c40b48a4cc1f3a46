#version 330 core
// Expands each segment into a quad `uWidth` pixels wide (core profile has no wide lines).
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;

in vec3 gColor[];
out vec3 fColor;

uniform vec2 uViewport;
uniform float uWidth;

void main() {
  vec4 p0 = gl_in[0].gl_Position;
  vec4 p1 = gl_in[1].gl_Position;
  if (p0.w <= 0.0 || p1.w <= 0.0) return;
  vec2 s0 = p0.xy / p0.w * uViewport;
  vec2 s1 = p1.xy / p1.w * uViewport;
  vec2 d = s1 - s0;
  if (length(d) < 1e-6) d = vec2(1.0, 0.0);
  vec2 n = normalize(vec2(-d.y, d.x)) * uWidth / uViewport;
  fColor = gColor[0]; gl_Position = vec4(p0.xy + n * p0.w, p0.zw); EmitVertex();
  fColor = gColor[0]; gl_Position = vec4(p0.xy - n * p0.w, p0.zw); EmitVertex();
  fColor = gColor[1]; gl_Position = vec4(p1.xy + n * p1.w, p1.zw); EmitVertex();
  fColor = gColor[1]; gl_Position = vec4(p1.xy - n * p1.w, p1.zw); EmitVertex();
  EndPrimitive();
}
