// The uniform blocks' contract: every linked program lays each block out as the C++ struct.
#include <gtest/gtest.h>

#include <string>

#include "gl/gl_environment.h"
#include "raster/blocks.h"
#include "raster/renderer.h"

namespace shadelab {
namespace {

class Blocks : public test::GlTest {};

// Catches a block member added, moved or retyped on one side only (GLSL or src/raster/blocks.h), in
// any program and with any feature define; not what a shader computes.
TEST_F(Blocks, EveryProgramLaysOutEveryBlockAsTheCppStruct) {
  int seen = 0, shadowBlocks = 0;
  // Each program as drawn without and with every feature compiled in (the shadow block is
  // only read with SHADELAB_SHADOWS).
  const std::vector<std::string> featureSets[] = {
      {},
      {"SHADELAB_SHADOWS", "SHADELAB_LIGHT_TYPES", "SHADELAB_SOFT_SHADOWS", "SHADELAB_EMISSION"}};
  // The built-in techniques' programs as the renderer names them, and the sky's and post's.
  std::vector<ProgramFiles> programs = {{"sky.vert", "sky.frag"}, {"post.vert", "post.frag"}};
  for (Technique t : {Technique::Diffuse, Technique::Phong, Technique::EnvironmentMap,
                      Technique::PlanarMirror, Technique::NormalMap, Technique::Fur})
    programs.push_back(programFiles(Material{.technique = t}));
  for (const std::vector<std::string>& defines : featureSets)
    for (const ProgramFiles& files : programs) {
      std::vector<std::string> all = files.defines;
      all.insert(all.end(), defines.begin(), defines.end());
      const std::string& name = files.fragment;
      auto program = Program::create({.shaderDir = test::shaderDir(),
                                      .vertex = files.vertex,
                                      .fragment = files.fragment,
                                      .defines = all});
      ASSERT_TRUE(program) << program.error().message;
      GLuint id = program->id();
      for (const BlockLayout& layout : blockLayouts()) {
        GLuint index = glGetUniformBlockIndex(id, layout.name);
        if (index == GL_INVALID_INDEX) continue;  // this program does not read the block
        ++seen;
        shadowBlocks += std::string(layout.name) == "ShadowBlock";
        GLint size = 0;
        glGetActiveUniformBlockiv(id, index, GL_UNIFORM_BLOCK_DATA_SIZE, &size);
        EXPECT_EQ(size_t(size), layout.size) << name << ": " << layout.name;
        for (const BlockMember& member : layout.members) {
          GLuint u = GL_INVALID_INDEX;
          glGetUniformIndices(id, 1, &member.name, &u);
          ASSERT_NE(u, GL_INVALID_INDEX) << name << ": " << layout.name << "." << member.name
                                         << " is not in the program's block";
          GLint offset = -1, block = -1;
          glGetActiveUniformsiv(id, 1, &u, GL_UNIFORM_OFFSET, &offset);
          glGetActiveUniformsiv(id, 1, &u, GL_UNIFORM_BLOCK_INDEX, &block);
          EXPECT_EQ(GLuint(block), index) << name << ": " << member.name;
          EXPECT_EQ(size_t(offset), member.offset)
              << name << ": " << layout.name << "." << member.name;
        }
      }
    }
  EXPECT_GE(seen, 30) << "the lit programs each read the view, lights and material blocks";
  EXPECT_GE(shadowBlocks, 6) << "every lit program reads the shadow block with shadows";
}

}  // namespace
}  // namespace shadelab
