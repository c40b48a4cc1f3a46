#version 330 core
// Live morph (thesis Appendix B/C): one static buffer holds A's and B's attributes; the uniform
// uT interpolates positions, normals, tangents and UVs linearly (eq. 6.6). Along a rigid path
// (uPath), positions and normals blend the two key frames around t by uKeyT instead.
layout(location = 0) in vec3 aPositionA;
layout(location = 1) in vec3 aPositionB;
layout(location = 2) in vec3 aNormalA;
layout(location = 3) in vec3 aNormalB;
layout(location = 4) in vec2 aUvA;
layout(location = 5) in vec2 aUvB;
layout(location = 6) in vec4 aTangentA;
layout(location = 7) in vec4 aTangentB;
layout(location = 8) in vec3 aSphereA;
layout(location = 9) in vec3 aSphereB;
layout(location = 10) in vec3 aKeyPosition0;
layout(location = 11) in vec3 aKeyPosition1;
layout(location = 12) in vec3 aKeyNormal0;
layout(location = 13) in vec3 aKeyNormal1;

uniform float uT;
uniform bool uPath;
uniform float uKeyT;
uniform mat4 uModelView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;

out vec3 vPositionModel;  // captured by transform feedback in tests
out vec3 vPositionView;
out vec3 vNormalView;
out vec4 vTangentView;
out vec2 vUvA;
out vec2 vUvB;
out vec3 vSphereA;
out vec3 vSphereB;

void main() {
  vec3 p = uPath ? mix(aKeyPosition0, aKeyPosition1, uKeyT) : mix(aPositionA, aPositionB, uT);
  vPositionModel = p;
  vec4 pv = uModelView * vec4(p, 1.0);
  vPositionView = pv.xyz;
  vNormalView = uNormalMatrix * (uPath ? mix(aKeyNormal0, aKeyNormal1, uKeyT) : mix(aNormalA, aNormalB, uT));
  vec4 tg = mix(aTangentA, aTangentB, uT);
  vTangentView = vec4(uNormalMatrix * tg.xyz, tg.w >= 0.0 ? 1.0 : -1.0);
  vUvA = aUvA;
  vUvB = aUvB;
  vSphereA = aSphereA;
  vSphereB = aSphereB;
  gl_Position = uProjection * pv;
}
