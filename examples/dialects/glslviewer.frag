// A glslViewer model shader as its users write one, for its default vertex stage: GLSL 1.20
// style without a version line, its u_* names and v_* varyings, MODEL_VERTEX_* to say what the
// mesh has. Lambert with the lab's 1/d^2 (glslViewer's own default light has no falloff).
#ifdef GL_ES
precision mediump float;
#endif

uniform vec3 u_light;
uniform vec3 u_lightColor;
uniform vec3 u_camera;

varying vec4 v_position;
#ifdef MODEL_VERTEX_NORMAL
varying vec3 v_normal;
#endif
#ifdef MODEL_VERTEX_COLOR
varying vec4 v_color;
#endif

void main(void) {
  vec3 color = vec3(0.8);
#ifdef MODEL_VERTEX_COLOR
  color *= v_color.rgb;
#endif
  vec3 n = vec3(0.0, 1.0, 0.0);
#ifdef MODEL_VERTEX_NORMAL
  n = normalize(v_normal);
#endif
  vec3 L = u_light - v_position.xyz;
  if (dot(n, u_camera - v_position.xyz) < 0.0) n = -n;  // both sides lit, as the lab's
  float lambert = max(0.0, dot(n, normalize(L))) / dot(L, L);
  gl_FragColor = vec4(color * u_lightColor * lambert, 1.0);
}
