#version 330 core
// Core profiles do not promise wide lines: each segment becomes a screen-aligned quad of the
// requested width in pixels, still depth-tested against the membrane.
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;
uniform vec2 viewport;   // pixels
uniform float width_px;
void main() {
  vec4 a = gl_in[0].gl_Position, b = gl_in[1].gl_Position;
  // Keep both ends in front of the camera (a segment crossing the eye plane is clipped to it).
  if (a.w <= 0.0 && b.w <= 0.0) return;
  if (a.w <= 0.0) a = mix(a, b, (1e-4 - a.w) / (b.w - a.w));
  if (b.w <= 0.0) b = mix(b, a, (1e-4 - b.w) / (a.w - b.w));
  vec2 sa = a.xy / a.w * viewport, sb = b.xy / b.w * viewport;
  vec2 d = sb - sa;
  if (dot(d, d) < 1e-12) d = vec2(1.0, 0.0);
  vec2 n = normalize(vec2(-d.y, d.x)) * width_px / viewport;  // NDC spans 2: half width each side
  gl_Position = vec4(a.xy + n * a.w, a.zw); EmitVertex();
  gl_Position = vec4(a.xy - n * a.w, a.zw); EmitVertex();
  gl_Position = vec4(b.xy + n * b.w, b.zw); EmitVertex();
  gl_Position = vec4(b.xy - n * b.w, b.zw); EmitVertex();
  EndPrimitive();
}
