#include "gl/gpu_mesh.hpp"
#include "gl/gpu_texture.hpp"
#include "gl/shell_programs.hpp"
#include "gl/state_guard.hpp"

#include <fur/error.hpp>
#include <fur/renderer.hpp>
#include <fur/shell_model.hpp>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <optional>

namespace fur {

namespace {

constexpr float kWhite[4] = {1.0f, 1.0f, 1.0f, 1.0f};

float maxValue(const Image& image)
{
    if (image.empty())
        return 1.0f;
    float m = 0.0f;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            m = std::max(m, image.at(x, y, 0));
    return m;
}

} // namespace

struct Renderer::Impl {
    Preset preset;
    std::optional<gl::GpuMesh> mesh;
    gl::Texture diffuse, alpha, length;
    bool hasLengthTexture = false;
    float maxLengthTexture = 1.0f;
    bool texturesMipmapped = false;
    gl::ShellPrograms programs;
    bool separateDraws = false;
    bool countFragments = false;
    gl::Query fragmentQuery;
    UploadCounts uploads;

    void uploadTextures(const MaterialTextures& t)
    {
        const bool mip = preset.textures.mipmaps;
        // All three or none: a failed upload leaves the previous set in place.
        gl::Texture newDiffuse = gl::uploadTexture(t.diffuse, mip, kWhite);
        gl::Texture newAlpha = gl::uploadTexture(t.alpha, mip, kWhite);
        gl::Texture newLength = gl::uploadTexture(t.length, mip, kWhite);
        diffuse = std::move(newDiffuse);
        alpha = std::move(newAlpha);
        length = std::move(newLength);
        hasLengthTexture = !t.length.empty();
        maxLengthTexture = maxValue(t.length);
        texturesMipmapped = mip;
        uploads.textures += 3;
    }

    float lengthFactorBound() const
    {
        switch (preset.length.source) {
        case LengthSource::Vertex:
            return mesh && mesh->hasLengthFactors ? mesh->maxLengthFactor : 1.0f;
        case LengthSource::Texture:
            return hasLengthTexture ? maxLengthTexture : 1.0f;
        case LengthSource::None:
            break;
        }
        return 1.0f;
    }

    void setCommonUniforms(const gl::ShellProgram& p, const glm::mat4& mvp) const
    {
        glUniformMatrix4fv(p.modelViewProjection, 1, GL_FALSE, glm::value_ptr(mvp));
        glUniform2f(p.uvScale, float(preset.textures.uvScale.x), float(preset.textures.uvScale.y));
        glUniform2f(p.uvOffset, float(preset.textures.uvOffset.x), float(preset.textures.uvOffset.y));
        const std::vector<ColourStop> stops = preset.ramp.sortedStops();
        const int count = std::clamp(int(stops.size()), 0, kMaxRampStops);
        float positions[kMaxRampStops] = {};
        float colours[kMaxRampStops * 4] = {};
        for (int i = 0; i < count; ++i) {
            positions[i] = float(stops[std::size_t(i)].position);
            for (int c = 0; c < 4; ++c)
                colours[i * 4 + c] = float(stops[std::size_t(i)].rgba[c]);
        }
        if (count == 0) { // no stops: white, as ColourRamp::sample
            std::fill(colours, colours + 4, 1.0f);
        }
        glUniform1i(p.rampCount, std::max(count, 1));
        glUniform1i(p.rampMode, int(preset.ramp.interpolation));
        glUniform1fv(p.rampPosition, kMaxRampStops, positions);
        glUniform4fv(p.rampColour, kMaxRampStops, colours);
    }
};

Renderer::Renderer() : m_impl(std::make_unique<Impl>())
{
    if (!epoxy_is_desktop_gl() || epoxy_gl_version() < 33)
        throw Error::at("renderer", "OpenGL context",
                        "OpenGL 3.3 core or newer is required, the current context is " +
                            contextDescription());
    // Fail early (at start-up, not mid-frame) if the shaders do not build.
    const gl::StateGuard guard;
    m_impl->programs.get({});
    m_impl->programs.get({true, false, false, false, false});
    m_impl->uploadTextures({});
    m_impl->uploads = {};
}

Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

void Renderer::setMesh(const Mesh& mesh)
{
    validateMesh(mesh, "renderer mesh");
    const gl::StateGuard guard; // may run inside a host's paint call
    m_impl->mesh = gl::GpuMesh::upload(mesh);
    ++m_impl->uploads.meshes;
}

void Renderer::setTextures(const MaterialTextures& textures)
{
    const gl::StateGuard guard;
    m_impl->uploadTextures(textures);
}

void Renderer::setPreset(const Preset& preset)
{
    m_impl->preset = preset;
    if (preset.textures.mipmaps != m_impl->texturesMipmapped) {
        const gl::StateGuard guard;
        for (const gl::Texture* t : {&m_impl->diffuse, &m_impl->alpha, &m_impl->length})
            gl::setMipmapped(*t, preset.textures.mipmaps);
        m_impl->texturesMipmapped = preset.textures.mipmaps;
    }
}

const Preset& Renderer::preset() const
{
    return m_impl->preset;
}

Bounds Renderer::meshBounds() const
{
    return m_impl->mesh ? m_impl->mesh->bounds : Bounds{};
}

Bounds Renderer::furBounds() const
{
    const double reach =
        maxFurReach(m_impl->preset) * m_impl->preset.length.scale * m_impl->lengthFactorBound();
    return meshBounds().grown(reach);
}

void Renderer::setCountShellFragments(bool count)
{
    m_impl->countFragments = count;
    if (count && !m_impl->fragmentQuery) {
        GLuint q = 0;
        glGenQueries(1, &q);
        m_impl->fragmentQuery = gl::Query(q);
    }
}

void Renderer::finish()
{
    glFinish();
}

void Renderer::setSeparateShellDraws(bool separate)
{
    m_impl->separateDraws = separate;
}

Renderer::UploadCounts Renderer::uploadCounts() const
{
    return m_impl->uploads;
}

std::string Renderer::contextDescription()
{
    const auto str = [](GLenum e) {
        const auto* s = reinterpret_cast<const char*>(glGetString(e));
        return std::string(s ? s : "?");
    };
    return str(GL_VENDOR) + " " + str(GL_RENDERER) + " " + str(GL_VERSION);
}

int Renderer::maxTextureSize()
{
    GLint size = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &size);
    return size;
}

FrameStats Renderer::render(const FrameParams& params, const RenderTarget& target)
{
    Impl& d = *m_impl;
    FrameStats stats;
    const gl::StateGuard guard;

    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target.framebuffer);
    glViewport(target.x, target.y, target.width, target.height);
    if (params.clear) {
        // Scissor so a viewport inside a larger framebuffer clears only itself.
        glEnable(GL_SCISSOR_TEST);
        glScissor(target.x, target.y, target.width, target.height);
        glClearColor(float(params.background.r), float(params.background.g), float(params.background.b),
                     float(params.background.a));
        glClearDepth(1.0);
        glDepthMask(GL_TRUE);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glDisable(GL_SCISSOR_TEST);
    }
    if (!d.mesh || target.width <= 0 || target.height <= 0)
        return stats;

    const Preset& preset = d.preset;
    const ShellFrame frame = shellFrame(preset, params.timeSeconds, params.shellCount);
    stats.shellsAuthored = frame.authored;
    stats.shellsDrawn = frame.drawn;

    // Model, view and projection composed in double; the mesh's own origin
    // is folded in here so the float matrix only carries eye-relative values.
    const glm::dmat4 model = params.model * glm::translate(glm::dmat4(1.0), d.mesh->origin);
    const double aspect = double(target.width) / double(target.height);
    const glm::mat4 mvp(params.camera.projection(aspect) * params.camera.view() * model);
    const bool mirrored = glm::determinant(glm::dmat3(params.model)) < 0.0;

    glBindVertexArray(d.mesh->vertexArray.id());
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, d.diffuse.id());
    glBindSampler(0, 0);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, d.alpha.id());
    glBindSampler(1, 0);
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_2D, d.length.id());
    glBindSampler(2, 0);

    // Base mesh: diffuse * ramp(0), depth write on, back faces culled.
    const gl::ShellProgram& base = d.programs.get({});
    glUseProgram(base.program.id());
    d.setCommonUniforms(base, mvp);
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(mirrored ? GL_CW : GL_CCW);
    glDrawElements(GL_TRIANGLES, d.mesh->indexCount, GL_UNSIGNED_INT, nullptr);
    stats.drawCalls = 1;
    stats.triangles = std::size_t(d.mesh->indexCount / 3);

    // Shells: every one in one instanced draw, instance 0 innermost, blended
    // with the demo's glBlendFuncSeparate, culling off, depth LESS with
    // depth write left on, no sorting.
    gl::ShellFeatures features;
    features.shells = true;
    features.wind = frame.wind;
    features.lengthVertex = preset.length.source == LengthSource::Vertex && d.mesh->hasLengthFactors;
    features.lengthTexture = preset.length.source == LengthSource::Texture && d.hasLengthTexture;
    features.opacityCorrection = frame.opacityCorrected;
    const gl::ShellProgram& shell = d.programs.get(features);
    glUseProgram(shell.program.id());
    d.setCommonUniforms(shell, mvp);
    glUniform1f(shell.shellSpacing, float(frame.spacing));
    glUniform1f(shell.shellCount, float(frame.layerDivisor));
    glUniform1i(shell.firstShell, 0);
    glUniform1f(shell.lengthScale, float(preset.length.scale));
    if (features.wind) {
        glUniform1f(shell.phase, float(frame.phase));
        glUniform1f(shell.waveScale, float(frame.waveScaleNow));
        glUniform1f(shell.stiffness, float(preset.wind.stiffness));
        glUniform3f(shell.bend, float(frame.bend.x), float(frame.bend.y), float(frame.bend.z));
    }
    if (features.opacityCorrection)
        glUniform1f(shell.opacityExponent, float(frame.opacityExponent));
    glDisable(GL_CULL_FACE);
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    if (d.countFragments)
        glBeginQuery(GL_SAMPLES_PASSED, d.fragmentQuery.id());
    if (d.separateDraws) {
        for (int i = 0; i < frame.drawn; ++i) {
            glUniform1i(shell.firstShell, i);
            glDrawElements(GL_TRIANGLES, d.mesh->indexCount, GL_UNSIGNED_INT, nullptr);
            ++stats.drawCalls;
        }
    } else {
        glDrawElementsInstanced(GL_TRIANGLES, d.mesh->indexCount, GL_UNSIGNED_INT, nullptr, frame.drawn);
        ++stats.drawCalls;
        ++stats.instancedDrawCalls;
    }
    if (d.countFragments) {
        glEndQuery(GL_SAMPLES_PASSED);
        GLuint64 samples = 0;
        glGetQueryObjectui64v(d.fragmentQuery.id(), GL_QUERY_RESULT, &samples);
        stats.shellFragments = static_cast<long long>(samples);
    }
    stats.triangles += std::size_t(d.mesh->indexCount / 3) * std::size_t(frame.drawn);
    stats.variant = features.describe();
    return stats;
}

} // namespace fur
