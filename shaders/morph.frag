#version 330 core
// Blends the two diffuse textures (or flat colours, or the sphere-map checker) and the two
// tangent-space normal maps by uT, then lights with the viewer's headlight.
in vec3 vPositionView;
in vec3 vNormalView;
in vec4 vTangentView;
in vec2 vUvA;
in vec2 vUvB;
in vec3 vSphereA;
in vec3 vSphereB;

uniform float uT;
uniform sampler2D uDiffuseA;
uniform sampler2D uDiffuseB;
uniform sampler2D uNormalMapA;
uniform sampler2D uNormalMapB;
uniform bool uHasDiffuseA;
uniform bool uHasDiffuseB;
uniform bool uHasNormalMapA;
uniform bool uHasNormalMapB;
uniform vec3 uColorA;
uniform vec3 uColorB;
uniform bool uChecker;
uniform vec3 uBackColor;

out vec4 fragColor;

const float PI = 3.14159265358979;

// Checker of 24 x 12 cells over longitude/latitude of a sphere point.
vec3 checker(vec3 s, vec3 base) {
  vec3 d = normalize(s);
  float lon = atan(d.y, d.x);
  float lat = asin(clamp(d.z, -1.0, 1.0));
  float c = mod(floor(lon / (PI / 12.0)) + floor(lat / (PI / 12.0)), 2.0);
  return mix(base * 0.35, vec3(0.95), c);
}

void main() {
  vec3 colA = uChecker ? checker(vSphereA, uColorA) : (uHasDiffuseA ? texture(uDiffuseA, vUvA).rgb : uColorA);
  vec3 colB = uChecker ? checker(vSphereB, uColorB) : (uHasDiffuseB ? texture(uDiffuseB, vUvB).rgb : uColorB);
  vec3 base = mix(colA, colB, uT);

  vec3 n = normalize(vNormalView);
  vec3 tangent = vTangentView.xyz - n * dot(n, vTangentView.xyz);
  if ((uHasNormalMapA || uHasNormalMapB) && length(tangent) > 1e-6) {
    vec3 nA = uHasNormalMapA ? 2.0 * texture(uNormalMapA, vUvA).rgb - 1.0 : vec3(0.0, 0.0, 1.0);
    vec3 nB = uHasNormalMapB ? 2.0 * texture(uNormalMapB, vUvB).rgb - 1.0 : vec3(0.0, 0.0, 1.0);
    vec3 tn = normalize(mix(nA, nB, uT));
    vec3 t = normalize(tangent);
    vec3 b = cross(n, t) * vTangentView.w;
    n = normalize(mat3(t, b, n) * tn);
  }
  if (!gl_FrontFacing) base = uBackColor;

  vec3 v = normalize(-vPositionView);
  vec3 l = normalize(vec3(0.35, 0.45, 1.0));
  if (dot(n, v) < 0.0) n = -n;
  float diffuse = max(dot(n, l), 0.0);
  float specular = pow(max(dot(n, normalize(l + v)), 0.0), 48.0);
  fragColor = vec4(base * (0.22 + 0.78 * diffuse) + vec3(0.18 * specular), 1.0);
}
