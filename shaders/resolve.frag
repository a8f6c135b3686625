#version 330 core
// The MSAA resolve as a pass of our own: each pixel the mean of its samples (in linear light:
// an sRGB target's samples are decoded as they are fetched, the mean encoded as it is written).
// llvmpipe compiles the driver's blit for a resolve at its first use in every process; this
// shader comes from its shader cache. SHADELAB_SAMPLES: the target's samples.
uniform sampler2DMS sceneSamples;  // the multisampled target
out vec4 outputColor;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 sum = vec4(0.0);
  for (int i = 0; i < SHADELAB_SAMPLES; ++i) sum += texelFetch(sceneSamples, p, i);
  outputColor = sum / float(SHADELAB_SAMPLES);
}
