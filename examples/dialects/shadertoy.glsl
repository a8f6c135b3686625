// A Shadertoy shader as the site shows it (no version line, mainImage): `shadelab render
// examples/dialects/shadertoy.glsl --time 2`. Rings that travel out from the mouse's click.
void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    vec2 uv = (fragCoord - 0.5 * iResolution.xy) / iResolution.y;
    vec2 m = iMouse.z > 0.0 ? (iMouse.zw - 0.5 * iResolution.xy) / iResolution.y : vec2(0.0);
    float d = length(uv - m);
    vec3 col = 0.5 + 0.5 * cos(iTime + uv.xyx * 3.0 + vec3(0, 2, 4));
    col *= 0.6 + 0.4 * sin(30.0 * d - 4.0 * iTime);
    fragColor = vec4(col, 1.0);
}
