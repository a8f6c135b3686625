// Buffer A of examples/dialects/passes.json: a dot circling, drawn over last frame's picture
// faded a little — feedback, as a Shadertoy buffer that reads itself.
void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    vec2 uv = fragCoord / iResolution.xy;
    vec4 last = texture(iChannel0, uv) * 0.96;
    vec2 dot = 0.5 + 0.3 * vec2(cos(iTime * 2.0), sin(iTime * 3.0));
    float d = length((uv - dot) * iResolution.xy / iResolution.y);
    fragColor = max(last, vec4(vec3(smoothstep(0.03, 0.0, d)), 1.0));
}
