// The fur programs' uniform blocks (render/gl/uniform_blocks.hpp): the
// structs the renderer writes are laid out as the driver lays out the
// blocks, and a block is written only when what it holds changes.

#include "render/gl/shell_programs.hpp"
#include "render/gl/state_guard.hpp"
#include "render/gl/uniform_blocks.hpp"

#include <furtest/gl_fixture.hpp>

#include <fur/preset/builtin_presets.hpp>

#include <gtest/gtest.h>

#include <string>

using furtest::GlTest;

namespace {

// Each member's offset and array stride as the driver reports them, against
// the struct's; and the block's size against the struct's.
void expectLayout(GLuint program, const char* block, std::span<const fur::gl::BlockMember> members,
                  std::size_t structSize)
{
    const GLuint index = glGetUniformBlockIndex(program, block);
    ASSERT_NE(index, GL_INVALID_INDEX) << block;
    GLint size = 0;
    glGetActiveUniformBlockiv(program, index, GL_UNIFORM_BLOCK_DATA_SIZE, &size);
    EXPECT_EQ(std::size_t(size), structSize) << block;
    GLint active = 0;
    glGetActiveUniformBlockiv(program, index, GL_UNIFORM_BLOCK_ACTIVE_UNIFORMS, &active);
    EXPECT_EQ(std::size_t(active), members.size()) << block << ": every member in the struct's table";
    for (const fur::gl::BlockMember& m : members) {
        GLuint uniform = GL_INVALID_INDEX;
        glGetUniformIndices(program, 1, &m.name, &uniform);
        ASSERT_NE(uniform, GL_INVALID_INDEX) << block << " has no " << m.name;
        GLint offset = -1, stride = -1;
        glGetActiveUniformsiv(program, 1, &uniform, GL_UNIFORM_OFFSET, &offset);
        glGetActiveUniformsiv(program, 1, &uniform, GL_UNIFORM_ARRAY_STRIDE, &stride);
        EXPECT_EQ(std::size_t(offset), m.offset) << block << "." << m.name;
        EXPECT_EQ(std::size_t(stride), m.arrayStride) << block << "." << m.name;
    }
}

} // namespace

TEST_F(GlTest, TheUniformBlockStructsAreLaidOutAsTheDriverLaysOutTheBlocks)
{
    const fur::gl::StateGuard guard;
    fur::gl::ShellPrograms programs;
    // A lit, grouped, shaped shell variant and the plain base: std140 keeps
    // every member of a block in every variant, at the same offsets.
    fur::gl::ShellFeatures lit;
    lit.shells = lit.lit = lit.shellGroups = lit.strandShape = lit.wind = true;
    lit.lights = 3;
    for (const fur::gl::ShellFeatures& f : {fur::gl::ShellFeatures{}, lit}) {
        const GLuint id = programs.get(f).program.id();
        expectLayout(id, "FurFrame", fur::gl::frameBlockMembers(), sizeof(fur::gl::FrameBlock));
        expectLayout(id, "FurMaterial", fur::gl::materialBlockMembers(), sizeof(fur::gl::MaterialBlock));
        expectLayout(id, "FurPass", fur::gl::passBlockMembers(), sizeof(fur::gl::PassBlock));
    }
}

TEST_F(GlTest, AUniformBlockIsWrittenOnlyWhenItsContentsChange)
{
    fur::Preset preset = *fur::findBuiltinPreset("leopard");
    load(preset);
    fur::FrameParams frame;
    frame.camera = fur::demoCamera();
    frame.model = fur::turntable(0.4);
    render(frame);
    const std::size_t first = fur::uploadCounts(*m_renderer).uniformBlockBytes;
    EXPECT_GE(first,
              sizeof(fur::gl::FrameBlock) + sizeof(fur::gl::MaterialBlock) + 2 * sizeof(fur::gl::PassBlock))
        << "the first frame writes the frame, the material and the base's and shells' passes";
    render(frame);
    EXPECT_EQ(fur::uploadCounts(*m_renderer).uniformBlockBytes, first)
        << "the same frame again writes nothing";
    frame.timeSeconds += 0.25; // the wind moves: the frame block alone
    render(frame);
    EXPECT_EQ(fur::uploadCounts(*m_renderer).uniformBlockBytes, first + sizeof(fur::gl::FrameBlock));
    preset.length.scale *= 0.5; // the material block alone
    m_renderer->setPreset(preset);
    render(frame);
    EXPECT_EQ(fur::uploadCounts(*m_renderer).uniformBlockBytes,
              first + sizeof(fur::gl::FrameBlock) + sizeof(fur::gl::MaterialBlock));
}
