#version 330 core
// Shaded surface: positions, normals, colours and UVs per vertex, placed by a display transform.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec3 aColor;
layout(location = 3) in vec2 aUV;

uniform mat4 uModelView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;

out vec3 vPositionView;
out vec3 vNormalView;
out vec3 vColor;
out vec2 vUV;

void main() {
  vec4 p = uModelView * vec4(aPosition, 1.0);
  vPositionView = p.xyz;
  vNormalView = uNormalMatrix * aNormal;
  vColor = aColor;
  vUV = aUV;
  gl_Position = uProjection * p;
}
