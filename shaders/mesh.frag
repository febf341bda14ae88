// Directional light + ambient + Blinn–Phong specular; `emissive` blends towards unlit and
// `opacity` is the alpha that translucent meshes are blended with.
in vec3 worldPosition;
in vec3 worldNormal;
in vec3 vertexColor;
out vec4 fragColor;

uniform vec3 lightDirection;  // the direction the light travels, normalised
uniform vec3 eye;
uniform float ambient;
uniform float specular;
uniform float shininess;
uniform float emissive;
uniform float opacity;

void main() {
  // Lit from both sides, so open surfaces (wings, rings) shade correctly from behind.
  vec3 n = normalize(gl_FrontFacing ? worldNormal : -worldNormal);
  vec3 toLight = -lightDirection;
  vec3 toEye = normalize(eye - worldPosition);
  float diffuse = max(dot(n, toLight), 0.0);
  float highlight = diffuse > 0.0 ? pow(max(dot(n, normalize(toLight + toEye)), 0.0), shininess)
                                  : 0.0;
  vec3 lit = vertexColor * (ambient + (1.0 - ambient) * diffuse) + vec3(specular * highlight);
  fragColor = vec4(mix(lit, vertexColor, emissive), opacity);
}
