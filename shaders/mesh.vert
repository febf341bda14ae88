layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 color;

uniform mat4 model;
uniform mat3 normalMatrix;  // inverse transpose of the model's 3×3 part
uniform mat4 viewProj;

out vec3 worldPosition;
out vec3 worldNormal;
out vec3 vertexColor;

void main() {
  vec4 world = model * vec4(position, 1.0);
  worldPosition = world.xyz;
  worldNormal = normalMatrix * normal;
  vertexColor = color;
  gl_Position = viewProj * world;
}
