// The contract between C++ and every shader: std140 uniform blocks, mirrored member for member
// by src/raster/blocks.h (offsets checked there at compile time and against each linked
// program by tests/gl/test_gl_blocks.cpp). The renderer fills each once per view (View, Lights)
// or per material and binds it by binding point; shaders only read.
#define MAX_LIGHTS 8

layout(std140) uniform ViewBlock {  // binding 0: the direct view, or a mirror's
  mat4 viewMatrix;    // world to eye space
  mat4 projection;    // eye to clip space
  mat4 viewProj;      // world to clip space
  mat4 skyTransform;  // clip space to world direction: inverse(projection * the view's rotation)
  vec4 clipPlane;     // world space; the mirror pass cuts what lies in front of the mirror
  vec3 cameraPos;     // the eye, world space
  float time;         // seconds: the time the scene was posed at
  vec2 viewportSize;  // pixels
  float environmentIntensity;  // multiplies the sky (0: no sky)
  float environmentSize;       // texels a cube face side
  int debugView;               // 0 shaded, 1 normals, 2 tangents, 3 handedness, 4 UVs
};

struct Light {
  vec3 position;   // world space (mirrored in a mirror's view); point and spot lights
  int type;        // 0 point, 1 spot, 2 directional (common/lights.glsl: lightIncidence)
  vec3 color;      // diffuse intensity, the scene's exposure included
  float cosOuter;  // spot: cos of the cone's outer half-angle
  vec3 specular;   // specular intensity (slide 34), exposure included
  float cosInner;  // spot: cos of the angle within which the cone is whole
  vec3 direction;  // unit, world space: a spot's axis, or where a directional light travels
};

layout(std140) uniform LightsBlock {  // binding 1
  Light lights[MAX_LIGHTS];  // the lights that are on; lights[0] is black when none is
  vec3 ambient;              // the ambient light; a surface reflects it with its diffuse color
  int lightCount;
};

layout(std140) uniform MaterialBlock {  // binding 2: the drawn node's material
  vec3 materialColor;  // diffuse color; multiplies the texture
  float shininess;     // Phong's alpha
  vec3 specularColor;  // Phong's specular color
  float reflectivity;  // reflectance at normal incidence (F0)
  vec3 furGravity;     // fur: world-space bend at the tips (h = 1), growing as h^2
  float shellOffset;   // fur: model-space distance between shells
  float transmission;  // 0: opaque, 1: all the unreflected light is refracted sky
  float ior;           // index of refraction
  float glossiness;    // 0: sharp; else the exponent of the reflection's lobe
  int blinnPhong;      // 1: (N.H)^alpha instead of (L.R)^alpha
  int fresnel;         // 1: Schlick's Fresnel from reflectivity
  int hasNormalMap;
  int normalMapChannels;  // 3, or 2 with z rebuilt (slide 48)
  int normalDecode;       // 0: x/127.5 - 1 (exact), 1: x/128 - 1 (slide 47)
  int normalGreenDown;    // 1: DirectX maps, green points down the image
  float normalStrength;   // scales the map's x and y
  int shellCount;         // fur: shells, skin included
  int lagShells;          // fur: shell i takes the pose i / lagShells steps ago
  float strandScale;      // fur: strand texture repeats per UV unit
  float rootShade;        // fur: brightness at the roots
  vec3 emissiveColor;     // light given off (diffuse, phong, normalmap, envmap); times the map
  int hasEmissiveMap;     // 1: emissiveMap is bound
};
