// Phong's brdf for the surface entry point (common/entry.glsl): slide 34's diffuse and specular
// terms of one light; the entry point divides by d^2 and applies the cone and the shadow.
// Shared by the built-in techniques phong, blinn-phong, envmap, normalmap and mirror.
vec3 brdf(Surface s, LightSample l) {
  return phongTerm(s.normal, l.L, s.view, s.albedo, l.color, l.specular);
}
