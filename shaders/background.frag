// Sky gradient and an infinite ground plane z = 0 with a grid that fades into the horizon.
// Each pixel's view ray comes from the inverse view-projection (background.vert), so the
// horizon is exactly where the ground plane meets the sky. Ground pixels write their true
// depth, so meshes are hidden by the ground as they would be by real geometry.
in vec3 rayDirection;
out vec4 fragColor;

uniform mat4 viewProj;
uniform vec3 eye;
uniform vec3 skyZenith;
uniform vec3 skyHorizon;
uniform vec3 groundColor;
uniform bool drawGround;
uniform float gridSpacing;   // metres between grid lines
uniform float fadeDistance;  // metres at which the ground has mostly faded into the horizon

void main() {
  vec3 dir = normalize(rayDirection);

  // The square root keeps a pale band near the horizon and turns blue quickly above it.
  vec3 color = mix(skyHorizon, skyZenith, sqrt(clamp(dir.z, 0.0, 1.0)));
  float depth = 1.0;

  // The grid's derivatives must be taken outside the branch (uniform control flow).
  float distanceToGround = eye.z / max(-dir.z, 1e-4);
  vec2 cell = (eye.xy + distanceToGround * dir.xy) / gridSpacing;
  vec2 cellsPerPixel = fwidth(cell);
  vec2 pixelsToLine = abs(fract(cell - 0.5) - 0.5) / max(cellsPerPixel, vec2(1e-6));
  float line = 1.0 - min(min(pixelsToLine.x, pixelsToLine.y), 1.0);
  // Lines closer together than a few pixels would alias into moiré, so they fade out.
  line *= 1.0 - smoothstep(0.1, 0.4, max(cellsPerPixel.x, cellsPerPixel.y));

  if (drawGround && eye.z > 0.0 && dir.z < 0.0) {
    vec3 hit = eye + distanceToGround * dir;
    vec3 ground = mix(groundColor, groundColor * 0.55, line);
    float fade = 1.0 - exp(-distanceToGround / fadeDistance);
    color = mix(ground, skyHorizon, fade * fade);
    vec4 clip = viewProj * vec4(hit, 1.0);
    depth = clamp(clip.z / clip.w * 0.5 + 0.5, 0.0, 1.0);
  }
  gl_FragDepth = depth;
  fragColor = vec4(color, 1.0);
}
