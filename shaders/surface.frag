#version 330 core
// Headlight Blinn-Phong; back faces (seen from inside) get their own colour so an inside-out
// model is obvious. Flat mode takes the triangle normal from screen-space derivatives.
in vec3 vPositionView;
in vec3 vNormalView;
in vec3 vColor;
in vec2 vUV;

uniform bool uFlat;
uniform bool uTextured;      // the diffuse texture replaces the vertex colour on front faces
uniform sampler2D uDiffuse;
uniform vec3 uBackColor;

out vec4 fragColor;

vec3 shade(vec3 base, vec3 n, vec3 p) {
  vec3 v = normalize(-p);
  vec3 l = normalize(vec3(0.35, 0.45, 1.0));
  if (dot(n, v) < 0.0) n = -n;
  float diffuse = max(dot(n, l), 0.0);
  vec3 h = normalize(l + v);
  float specular = pow(max(dot(n, h), 0.0), 48.0);
  return base * (0.22 + 0.78 * diffuse) + vec3(0.18 * specular);
}

void main() {
  vec3 n = uFlat ? normalize(cross(dFdx(vPositionView), dFdy(vPositionView))) : normalize(vNormalView);
  vec3 front = uTextured ? texture(uDiffuse, vUV).rgb : vColor;
  vec3 base = gl_FrontFacing ? front : uBackColor;
  fragColor = vec4(shade(base, n, vPositionView), 1.0);
}
