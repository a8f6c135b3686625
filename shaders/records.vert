#version 330 core
// The tracer's records pass (raster/pass_records.h): one triangle over the batch's target, so
// that every texel is a fragment, which reads its record (common/entry.glsl,
// SHADELAB_TRACE_RECORDS) at its own place.
void main() {
  vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
