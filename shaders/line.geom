#version 330 core
// Expands each segment into a screen-space quad `widthPx` wide (core GL has no wide lines).
// Segments are clipped to the near plane first: an endpoint at or behind the camera plane
// (w <= 0) has no usable screen position to widen around. Square caps, half a width long,
// close the gaps at polyline joints.
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;

in vec4 vertexColor[];
out vec4 ribbonColor;

uniform vec2 viewportSize;  // pixels
uniform float widthPx;

void emitCorner(vec4 clip, vec2 offsetPx, vec4 color) {
  vec2 ndcOffset = offsetPx * 2.0 / viewportSize;
  gl_Position = vec4(clip.xy + ndcOffset * clip.w, clip.zw);
  ribbonColor = color;
  EmitVertex();
}

void main() {
  vec4 a = gl_in[0].gl_Position;
  vec4 b = gl_in[1].gl_Position;
  vec4 colorA = vertexColor[0];
  vec4 colorB = vertexColor[1];
  float nearA = a.z + a.w;  // >= 0 in front of the near plane
  float nearB = b.z + b.w;
  if (nearA < 0.0 && nearB < 0.0) return;
  if (nearA < 0.0) {
    float t = nearA / (nearA - nearB);
    a = mix(a, b, t);
    colorA = mix(colorA, colorB, t);
  } else if (nearB < 0.0) {
    float t = nearB / (nearB - nearA);
    b = mix(b, a, t);
    colorB = mix(colorB, colorA, t);
  }
  vec2 pixelA = a.xy / a.w * 0.5 * viewportSize;
  vec2 pixelB = b.xy / b.w * 0.5 * viewportSize;
  vec2 along = pixelB - pixelA;
  float alongLength = length(along);
  vec2 direction = alongLength > 1e-4 ? along / alongLength : vec2(1.0, 0.0);
  vec2 side = vec2(-direction.y, direction.x) * (0.5 * widthPx);
  vec2 cap = direction * (0.5 * widthPx);
  emitCorner(a, -cap - side, colorA);
  emitCorner(a, -cap + side, colorA);
  emitCorner(b, cap - side, colorB);
  emitCorner(b, cap + side, colorB);
  EndPrimitive();
}
