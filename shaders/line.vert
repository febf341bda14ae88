#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec4 color;

uniform mat4 viewProj;

out vec4 vertexColor;

void main() {
  vertexColor = color;
  gl_Position = viewProj * vec4(position, 1.0);
}
