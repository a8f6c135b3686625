#version 330
// The lecture's slide 27, typed in as printed, but for one word: the slide's L.length() is
// GLSL's component count (3), not the distance; length(L) is. (The lab compiles the printed
// line too, where the driver has ARB_shading_language_420pack: try it, and see the falloff go.)
in vec2 uv; // interpolated texture coordinates
in vec4 normal; // interpolated normal, world space
in vec4 worldPos; // world space position of fragment
uniform sampler2D pixels; // texture sampler
out vec4 outputColor; // shader output
uniform vec3 lightPos; // light position in world space
void main() // fragment shader
{
vec3 L = lightPos - worldPos.xyz;
float dist = length(L);
L = normalize( L );
vec3 lightColor = vec3( 10, 10, 8 );
vec3 materialColor = texture( pixels, uv ).xyz;
float attenuation = 1.0f / (dist * dist);
outputColor = vec4( materialColor * max( 0.0f, dot( L, normal.xyz ) ) * attenuation * lightColor, 1 );
}
