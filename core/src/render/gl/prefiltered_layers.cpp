#include "prefiltered_layers.hpp"

#include "shader_program.hpp"
#include "shell_programs.hpp"

#include <fur/base/error.hpp>
#include <fur/render/shell_groups.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace fur::gl {

namespace {

std::size_t arrayBytes(int width, int height, int layers)
{
    std::size_t bytes = 0;
    for (int level = 0; level < PrefilteredLayers::levelCount(width, height); ++level)
        bytes += std::size_t(std::max(width >> level, 1)) * std::size_t(std::max(height >> level, 1)) * 4;
    return bytes * std::size_t(layers);
}

} // namespace

int PrefilteredLayers::levelCount(int width, int height)
{
    return int(std::floor(std::log2(double(std::max({width, height, 1}))))) + 1;
}

void PrefilteredLayers::layerSize(const PrefilterContent& content, int drawn, int& width, int& height)
{
    width = std::max(content.width, 1);
    height = std::max(content.height, 1);
    while (arrayBytes(width, height, drawn) > kByteLimit && (width > 1 || height > 1)) {
        width = std::max(width / 2, 1);
        height = std::max(height / 2, 1);
    }
}

std::size_t PrefilteredLayers::bytes() const
{
    std::size_t total = 0;
    for (const Array& a : m_arrays)
        total += a.bytes;
    return total;
}

const Texture& PrefilteredLayers::get(const PrefilterContent& content, int drawn, GLuint diffuse, GLuint mask,
                                      bool sourcesMipmapped, bool& made)
{
    made = false;
    if (!(content == m_content)) {
        m_arrays.clear();
        m_content = content;
    }
    ++m_uses;
    for (Array& a : m_arrays)
        if (a.drawn == drawn) {
            a.lastUse = m_uses;
            return a.texture;
        }
    Array fresh;
    fresh.drawn = drawn;
    fresh.lastUse = m_uses;
    make(fresh, content, diffuse, mask, sourcesMipmapped);
    made = true;
    // Drop the least recently used until the new one fits beside the rest.
    std::size_t total = bytes() + fresh.bytes;
    while (total > kByteLimit && !m_arrays.empty()) {
        const auto oldest =
            std::min_element(m_arrays.begin(), m_arrays.end(),
                             [](const Array& a, const Array& b) { return a.lastUse < b.lastUse; });
        total -= oldest->bytes;
        m_arrays.erase(oldest);
    }
    m_arrays.push_back(std::move(fresh));
    return m_arrays.back().texture;
}

void PrefilteredLayers::make(Array& array, const PrefilterContent& content, GLuint diffuse, GLuint mask,
                             bool sourcesMipmapped)
{
    if (!m_program) {
        m_program = buildProgram("prefiltered shell layers", embeddedShaderSource("viewport.vert"),
                                 embeddedShaderSource("prefilter.frag"));
        const GLuint id = m_program.id();
        m_levelSize = glGetUniformLocation(id, "uLevelSize");
        m_groupBegin = glGetUniformLocation(id, "uGroupBegin");
        m_groupEnd = glGetUniformLocation(id, "uGroupEnd");
        glUseProgram(id);
        glUniform1i(glGetUniformLocation(id, "uDiffuse"), 0);
        glUniform1i(glGetUniformLocation(id, "uAlphaMap"), 1);
        glUniformBlockBinding(id, glGetUniformBlockIndex(id, "ShellColours"), kShellColoursBinding);
        m_noVertices = createVertexArray();
        m_framebuffer = createFramebuffer();
        m_mipmapped = createSampler();
        glSamplerParameteri(m_mipmapped.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
        glSamplerParameteri(m_mipmapped.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glSamplerParameteri(m_mipmapped.id(), GL_TEXTURE_WRAP_S, GL_REPEAT);
        glSamplerParameteri(m_mipmapped.id(), GL_TEXTURE_WRAP_T, GL_REPEAT);
    }
    int width = 0, height = 0;
    layerSize(content, array.drawn, width, height);
    const int levels = levelCount(width, height);
    array.texture = createTexture();
    array.bytes = arrayBytes(width, height, array.drawn);
    glActiveTexture(GL_TEXTURE0 + kPrefilteredUnit);
    glBindTexture(GL_TEXTURE_2D_ARRAY, array.texture.id());
    for (int level = 0; level < levels; ++level)
        glTexImage3D(GL_TEXTURE_2D_ARRAY, level, GL_RGBA8, std::max(width >> level, 1),
                     std::max(height >> level, 1), array.drawn, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_BASE_LEVEL, 0);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAX_LEVEL, levels - 1);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    // The sources' own levels, generated here only where the preset does
    // not mipmap them (then the shells never read past level 0), read
    // through a trilinear sampler: their own filter stays.
    const GLuint sources[2] = {diffuse, mask};
    for (GLuint unit = 0; unit < 2; ++unit) {
        glActiveTexture(GL_TEXTURE0 + unit);
        glBindTexture(GL_TEXTURE_2D, sources[unit]);
        if (!sourcesMipmapped)
            glGenerateMipmap(GL_TEXTURE_2D);
        glBindSampler(unit, m_mipmapped.id());
    }
    glActiveTexture(GL_TEXTURE0);

    glUseProgram(m_program.id());
    glBindVertexArray(m_noVertices.id());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, m_framebuffer.id());
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_SCISSOR_TEST);
    const int authored = content.authored();
    for (int k = 0; k < array.drawn; ++k) {
        glUniform1i(m_groupBegin, shellGroupBegin(k, authored, array.drawn));
        glUniform1i(m_groupEnd, shellGroupBegin(k + 1, authored, array.drawn));
        for (int level = 0; level < levels; ++level) {
            const int w = std::max(width >> level, 1), h = std::max(height >> level, 1);
            glFramebufferTextureLayer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, array.texture.id(), level,
                                      k);
            const GLenum status = glCheckFramebufferStatus(GL_DRAW_FRAMEBUFFER);
            if (status != GL_FRAMEBUFFER_COMPLETE)
                throw Error::at("prefiltered shells",
                                "layer " + std::to_string(k) + " level " + std::to_string(level),
                                "framebuffer incomplete, status " + std::to_string(status));
            glViewport(0, 0, w, h);
            glUniform2f(m_levelSize, float(w), float(h));
            glDrawArrays(GL_TRIANGLES, 0, 3);
        }
    }
    glFramebufferTextureLayer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, 0, 0, 0);
    glBindSampler(0, 0);
    glBindSampler(1, 0);
}

} // namespace fur::gl
