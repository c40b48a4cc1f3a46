#version 330 core
// Line segments; widened to screen-space quads by lines.geom.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aColor;

uniform mat4 uModelViewProjection;

out vec3 gColor;

void main() {
  gColor = aColor;
  gl_Position = uModelViewProjection * vec4(aPosition, 1.0);
}
