// One triangle that covers the screen, carrying each corner's view ray. For a perspective
// projection the far-plane point's w is a positive constant, so its xyz alone is the ray
// direction, and it varies linearly across the screen: interpolating it is exact.
uniform mat4 rayFromNdc;  // inverse of projection × view rotation: NDC → world direction

out vec3 rayDirection;

void main() {
  vec2 ndc = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;
  rayDirection = (rayFromNdc * vec4(ndc, 1.0, 1.0)).xyz;
  gl_Position = vec4(ndc, 0.0, 1.0);
}
