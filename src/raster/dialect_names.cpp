// The dialects' names (raster/dialect_names.h), each from its tool's own definition.
#include "raster/dialect_names.h"

namespace shadelab {

namespace {

// glslViewer's frame inputs (UNIFORMS.md), a surface's and a screen pass's alike, and `more`.
std::vector<DialectName> glslViewerFrame(std::vector<DialectName> more) {
  std::vector<DialectName> names = {
      {"u_time", "time"}, {"u_delta", "timeDelta"},       {"u_frame", "frame"},
      {"u_date", "date"}, {"u_resolution", "resolution"}, {"u_mouse", "mouse"}};
  names.insert(names.end(), more.begin(), more.end());
  return names;
}

// The lecture's names (slides 27-34).
Dialect lecture() {
  return {"lecture",
          {{"transform", "transform"},
           {"toWorld", "toWorld"},
           {"normalToWorld", "normalToWorld"},
           {"lightPos", "light0.position"},
           {"lightColor", "light0.color"}}};
}

// LearnOpenGL's lighting chapters: its structs with the constants that make its attenuation the
// lab's 1/d^2 (constant 0, linear 0, quadratic 1).
Dialect learnOpenGl() {
  return {"LearnOpenGL",
          {{"model", "toWorld"},
           {"view", "view"},
           {"projection", "projection"},
           {"viewPos", "camera.eye"},
           {"objectColor", "material.color"},
           {"material.ambient", "material.color"},
           {"material.diffuse", "texture|material.color"},
           {"material.specular", "white|material.specular"},
           {"material.shininess", "material.shininess"},
           {"texture_diffuse1", "texture"},
           {"texture_specular1", "white"},
           {"texture_normal1", "normal_map"},
           {"light.position", "light0.position"},
           {"light.direction", "light0.direction"},
           {"light.ambient", "ambient"},
           {"light.diffuse", "light0.color"},
           {"light.specular", "light0.specular"},
           {"light.color", "light0.color"},
           {"light.constant", "0"},
           {"light.linear", "0"},
           {"light.quadratic", "1"},
           {"light.cutOff", "light0.cos_inner"},
           {"light.outerCutOff", "light0.cos_outer"},
           {"pointLights[].position", "lights[].position"},
           {"pointLights[].ambient", "ambient"},
           {"pointLights[].diffuse", "lights[].color"},
           {"pointLights[].specular", "lights[].specular"},
           {"pointLights[].constant", "0"},
           {"pointLights[].linear", "0"},
           {"pointLights[].quadratic", "1"},
           {"dirLight.direction", "light0.direction"},
           {"dirLight.ambient", "ambient"},
           {"dirLight.diffuse", "light0.color"},
           {"dirLight.specular", "light0.specular"},
           {"spotLight.position", "light0.position"},
           {"spotLight.direction", "light0.direction"},
           {"spotLight.cutOff", "light0.cos_inner"},
           {"spotLight.outerCutOff", "light0.cos_outer"},
           {"spotLight.ambient", "ambient"},
           {"spotLight.diffuse", "light0.color"},
           {"spotLight.specular", "light0.specular"},
           {"spotLight.constant", "0"},
           {"spotLight.linear", "0"},
           {"spotLight.quadratic", "1"},
           // The shadow-mapping chapter's depth map and matrix, the cube-map chapter's sky.
           {"shadowMap", "light0.shadowMap"},
           {"depthMap", "light0.shadowMap"},
           {"lightSpaceMatrix", "light0.lightSpace"},
           {"skybox", "environment"}}};
}

// glslViewer's UNIFORMS.md, on a surface.
Dialect glslViewerSurface() {
  return {"glslViewer", glslViewerFrame({{"u_camera", "camera.eye"},
                                         {"u_cameraDistance", "camera.distance"},
                                         {"u_cameraNearClip", "camera.near"},
                                         {"u_cameraFarClip", "camera.far"},
                                         {"u_normalMatrix", "normalMatrix"},
                                         {"u_modelMatrix", "toWorld"},
                                         {"u_viewMatrix", "view"},
                                         {"u_projectionMatrix", "projection"},
                                         {"u_modelViewProjectionMatrix", "transform"},
                                         {"u_light", "light0.position"},
                                         {"u_lightColor", "light0.color"},
                                         {"u_tex0", "texture"}})};
}

// three.js's (WebGLProgram's prefix; a RawShaderMaterial declares them itself). Its camera is a
// perspective one.
Dialect three() {
  return {"three.js",
          {{"modelMatrix", "toWorld"},
           {"modelViewMatrix", "modelView"},
           {"projectionMatrix", "projection"},
           {"viewMatrix", "view"},
           {"normalMatrix", "normalMatrix"},
           {"cameraPosition", "camera.eye"},
           {"isOrthographic", "0"}}};
}

// Shadertoy's inputs (its "Shader Inputs").
Dialect shadertoy() {
  return {"Shadertoy",
          {{"iResolution", "resolution"},
           {"iTime", "time"},
           {"iTimeDelta", "timeDelta"},
           {"iFrameRate", "frameRate"},
           {"iFrame", "frame"},
           {"iMouse", "mouse"},
           {"iDate", "date"},
           {"iSampleRate", "sampleRate"},
           {"iChannel0", "channel0"},
           {"iChannel1", "channel1"},
           {"iChannel2", "channel2"},
           {"iChannel3", "channel3"},
           {"iChannelResolution[]", "channels[].resolution"},
           {"iChannelTime[]", "time"},
           {"iKeyboard", "keyboard"}}};  // the shader-toy extension's
}

// glslViewer's on a screen pass: its u_tex0-3 as the channels.
Dialect glslViewerScreen() {
  return {"glslViewer", glslViewerFrame({{"u_tex0", "channel0"},
                                         {"u_tex1", "channel1"},
                                         {"u_tex2", "channel2"},
                                         {"u_tex3", "channel3"},
                                         {"u_tex0Resolution", "channel0.resolution"},
                                         {"u_tex1Resolution", "channel1.resolution"},
                                         {"u_tex2Resolution", "channel2.resolution"},
                                         {"u_tex3Resolution", "channel3.resolution"}})};
}

// GLSL Sandbox's (its index.html): time, resolution, the pointer from 0 to 1, the surface's
// size; its backbuffer is the pass's own previous frame, channel 0 (scenefile/scene_file.cpp).
// The vertex stage's surfacePosition takes the resolution under a name of the lab's.
Dialect glslSandbox() {
  return {"GLSL Sandbox",
          {{"time", "time"},
           {"resolution", "resolution"},
           {"mouse", "mouse.uv"},
           {"surfaceSize", "surfaceSize"},
           {"backbuffer", "channel0"},
           {"shadelab_resolution", "resolution"}}};
}

}  // namespace

const std::vector<Dialect>& surfaceDialects() {
  static const std::vector<Dialect> d = {lecture(), learnOpenGl(), glslViewerSurface(), three()};
  return d;
}

const std::vector<Dialect>& screenDialects() {
  static const std::vector<Dialect> d = {shadertoy(), glslViewerScreen(), glslSandbox()};
  return d;
}

const std::map<std::string, std::string>& dialectAttributes() {
  static const std::map<std::string, std::string> known = {{"vPosition", "position"},
                                                           {"vNormal", "normal"},
                                                           {"vUV", "uv"},
                                                           {"vTangent", "tangent"},
                                                           {"vColor", "color"},
                                                           {"aPos", "position"},
                                                           {"aNormal", "normal"},
                                                           {"aTexCoords", "uv"},
                                                           {"aTexCoord", "uv"},
                                                           {"aTangent", "tangent"},
                                                           {"aBitangent", "bitangent"},
                                                           {"aColor", "color"},
                                                           {"a_position", "position"},
                                                           {"a_normal", "normal"},
                                                           {"a_texcoord", "uv"},
                                                           {"a_tangent", "tangent"},
                                                           {"a_color", "color"},
                                                           {"position", "position"},
                                                           {"normal", "normal"},
                                                           {"uv", "uv"},
                                                           {"color", "color"},
                                                           {"tangent", "tangent"}};
  return known;
}

}  // namespace shadelab
