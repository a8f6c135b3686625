// The picture of examples/dialects/passes.json: the trail (channel 0) over the 3D scene
// (channel 1, linear light), encoded for the display by the shader itself.
void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    vec2 uv = fragCoord / iResolution.xy;
    vec3 scene = texture(iChannel1, uv).rgb;
    vec3 trail = texture(iChannel0, uv).rgb * vec3(1.0, 0.6, 0.2);
    fragColor = vec4(pow(scene + trail, vec3(1.0 / 2.2)), 1.0);
}
