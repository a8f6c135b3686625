// glslViewer's passes in one file, as its users write them: `shadelab render
// examples/dialects/glslviewer-buffers.frag --frames 60`. The file runs three times a frame —
// with BUFFER_0 defined (a moving dot), with DOUBLE_BUFFER_0 (its trail: the last frame, faded,
// plus the dot), then plainly (the picture, reading both).
#ifdef GL_ES
precision mediump float;
#endif

uniform sampler2D u_buffer0;
uniform sampler2D u_doubleBuffer0;
uniform vec2 u_resolution;
uniform float u_time;

void main() {
  vec2 st = gl_FragCoord.xy / u_resolution.xy;
  vec3 color = vec3(0.0);
#if defined(BUFFER_0)
  vec2 center = vec2(0.5) + 0.3 * vec2(cos(u_time * 2.0), sin(u_time * 3.0));
  color = vec3(smoothstep(0.06, 0.04, distance(st, center)));
#elif defined(DOUBLE_BUFFER_0)
  color = texture2D(u_doubleBuffer0, st).rgb * 0.96 + texture2D(u_buffer0, st).rgb * vec3(0.9, 0.5, 0.2);
#else
  color = max(texture2D(u_buffer0, st).rgb, texture2D(u_doubleBuffer0, st).rgb);
  color = mix(vec3(0.05, 0.07, 0.1) + 0.1 * st.y, color, clamp(color * 2.0, 0.0, 1.0));
#endif
  gl_FragColor = vec4(color, 1.0);
}
