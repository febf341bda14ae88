// Widens each segment into a screen-space quad `widthPx` wide (core GL has no wide lines,
// and WebGL2 no geometry shaders): one instance per segment, its four corners a triangle
// strip picked by gl_VertexID. Segments are clipped to the near plane first: an endpoint at
// or behind the camera plane (w <= 0) has no usable screen position to widen around. Square
// caps, half a width long, close the gaps at polyline joints.
layout(location = 0) in vec3 startPosition;
layout(location = 1) in vec4 startColor;
layout(location = 2) in vec3 endPosition;
layout(location = 3) in vec4 endColor;

uniform mat4 viewProj;
uniform vec2 viewportSize;  // pixels
uniform float widthPx;

out vec4 ribbonColor;

void main() {
  vec4 a = viewProj * vec4(startPosition, 1.0);
  vec4 b = viewProj * vec4(endPosition, 1.0);
  vec4 colorA = startColor;
  vec4 colorB = endColor;
  float nearA = a.z + a.w;  // >= 0 in front of the near plane
  float nearB = b.z + b.w;
  if (nearA < 0.0 && nearB < 0.0) {
    gl_Position = vec4(0.0, 0.0, 2.0, 1.0);  // beyond the far plane: the quad is clipped away
    ribbonColor = vec4(0.0);
    return;
  }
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
  // Corners 0, 1 at the start and 2, 3 at the end, alternating from one side to the other.
  bool atEnd = gl_VertexID >= 2;
  vec2 offsetPx = (atEnd ? cap : -cap) + ((gl_VertexID & 1) == 0 ? -side : side);
  vec4 clip = atEnd ? b : a;
  gl_Position = vec4(clip.xy + offsetPx * 2.0 / viewportSize * clip.w, clip.zw);
  ribbonColor = atEnd ? colorB : colorA;
}
