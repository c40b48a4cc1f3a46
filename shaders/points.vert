#version 330 core
// Points drawn as shaded discs of `uSize` pixels.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aColor;

uniform mat4 uModelViewProjection;
uniform float uSize;

out vec3 vColor;

void main() {
  vColor = aColor;
  gl_Position = uModelViewProjection * vec4(aPosition, 1.0);
  gl_PointSize = uSize;
}
