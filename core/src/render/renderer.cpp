#include "render/gl/driver_pin.hpp"
#include "render/gl/state_guard.hpp"
#include "render/passes/backdrop_pass.hpp"
#include "render/passes/base_pass.hpp"
#include "render/passes/fin_pass.hpp"
#include "render/passes/frame_setup.hpp"
#include "render/passes/fur_shadow_pass.hpp"
#include "render/passes/shadow_pass.hpp"
#include "render/passes/shell_inputs.hpp"
#include "render/passes/shell_pass.hpp"
#include "render/renderer_state.hpp"

#include <fur/base/error.hpp>
#include <fur/image/colour_space.hpp>
#include <fur/material/base_colours.hpp>
#include <fur/preset/preset_fields.hpp>
#include <fur/render/content_hash.hpp>
#include <fur/render/renderer.hpp>
#include <fur/render/renderer_diagnostics.hpp>
#include <fur/render/shell_plan.hpp>

#include <cmath>
#include <exception>
#include <vector>

namespace fur {

namespace {

static_assert(gl::kPrefilteredUnit == GLuint(gl::StateGuard::kArrayTextureUnit),
              "the state guard saves the unit the prefiltered layers are bound on");

// Draws the frame into `target` (the caller's, or the float blend target)
// pass by pass; `callerTarget` and `asked` (the caller's parameters, whose
// background `params` may hold decoded) are what the frame is remembered by.
FrameStats renderInto(RendererState& state, const FrameParams& params, const std::optional<ShellPlan>& plan,
                      const RenderTarget& target, const RenderTarget& callerTarget, const FrameParams& asked)
{
    // Remember the frame only once it was drawn: after a throw (a shader
    // variant that fails to compile) the next frame must be tried again.
    struct RecordOnSuccess {
        RendererState& state;
        const FrameParams& params;
        const RenderTarget& target;
        int exceptions = std::uncaught_exceptions();
        ~RecordOnSuccess()
        {
            if (std::uncaught_exceptions() == exceptions)
                state.lastFrame = RendererState::LastFrame{state.revision, params, target};
        }
    } record{state, asked, callerTarget};

    FrameStats stats;
    state.lastShadows = {}; // a frame drawing no shadow pass has none
    beginTarget(params, target);
    // Behind everything, drawn even where the fur is out of view.
    if (showsBackdrop(state.preset, params, target, state.mesh.has_value()))
        drawBackdrop(state, params, target, stats);
    const std::optional<FrameSetup> frame = setUpFrame(state, params, target, plan, stats);
    if (!frame)
        return stats;
    state.blocks.bindFrame(frameBlock(state, *frame));
    state.blocks.bindMaterial(materialBlock(state));
    ShadowPass(state, *frame).draw(stats);
    FurShadowPass(state, *frame).draw(stats);
    BasePass(state, *frame).draw(stats);
    if (frame->bare)
        BarePartsPass(state, *frame).draw(stats);
    const gl::ShellFeatures shells = shellFeatures(state, *frame);
    beginShellBlending();
    if (const FinPass fins(state, *frame, shells); fins.wanted())
        fins.draw(stats);
    ShellPass(state, *frame, shells).draw(stats);
    return stats;
}

} // namespace

Renderer::Renderer() : m_state(std::make_unique<RendererState>())
{
    if (!epoxy_is_desktop_gl() || epoxy_gl_version() < 33)
        throw Error::at("renderer", "OpenGL context",
                        "OpenGL 3.3 core or newer is required, the current context is " +
                            contextDescription());
    gl::keepDriverLoadedUnderSanitizers();
    // Fail early (at start-up, not mid-frame) if the shaders do not build.
    const gl::StateGuard guard;
    m_state->programs.get({});
    m_state->programs.get({true, false, false, false, false});
    m_state->uploadTextures({});
    m_state->white = gl::uploadTexture({}, false, kWhiteTexel);
    m_state->uploads = {};
}

Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

void Renderer::setMesh(const Mesh& mesh)
{
    validateMesh(mesh, "renderer mesh");
    const std::uint64_t hash = contentHash(mesh);
    if (m_state->mesh && hash == m_state->meshHash)
        return;                 // already on the GPU
    const gl::StateGuard guard; // may run inside a host's paint call
    m_state->mesh = gl::GpuMesh::upload(mesh);
    m_state->fins.reset();
    m_state->factorTexels.clear();
    for (const MeshMaterial& material : mesh.materials)
        m_state->factorTexels.push_back(
            gl::uploadTexture(baseColourTexel(material), m_state->preset.textures.mipmaps, kWhiteTexel));
    m_state->linearColours = {};
    m_state->meshHash = hash;
    ++m_state->uploads.meshes;
    ++m_state->revision;
}

void Renderer::setTextures(const MaterialTextures& textures)
{
    const gl::StateGuard guard;
    m_state->uploadTextures(textures);
}

bool Renderer::updatePaintedMap(PaintableMap which, const Image& map, int x, int y, int width, int height)
{
    RendererState& d = *m_state;
    const int slot = which == PaintableMap::Length ? 2 : 3; // as in uploadTextures
    const RendererState::UploadedSize& size = d.uploadedSizes[slot];
    if (map.empty() || map.width != size.width || map.height != size.height ||
        map.channels != size.channels || map.highDynamicRange != size.highDynamicRange || x < 0 || y < 0 ||
        width <= 0 || height <= 0 || x + width > map.width || y + height > map.height)
        return false;
    const gl::StateGuard guard;
    gl::updateTextureRegion(which == PaintableMap::Length ? d.length : d.direction, map, x, y, width, height,
                            d.texturesMipmapped);
    // The map as it now is is what the GPU holds: handing it over again
    // uploads nothing.
    d.textureHashes[slot] = contentHash(map);
    // A lengthened map may reach further: the shell plan's bound follows.
    if (which == PaintableMap::Length)
        d.textureMax.lengthMap = textureMaxima(Image(), Image(), map).lengthMap;
    ++d.uploads.regions;
    ++d.revision;
    return true;
}

void Renderer::setPreset(const Preset& preset)
{
    if (preset == m_state->preset)
        return;
    // What a file may not say may not be drawn either: uvScale 0 would make
    // infinite coordinates, clumps 0 a division by zero in fur.frag.
    validatePreset(preset, "preset \"" + preset.name + "\"");
    m_state->preset = preset;
    ++m_state->revision;
    if (preset.textures.mipmaps != m_state->texturesMipmapped) {
        const gl::StateGuard guard;
        for (const gl::Texture* t : {&m_state->diffuse, &m_state->alpha, &m_state->length,
                                     &m_state->direction, &m_state->packedTexels})
            if (*t)
                gl::setMipmapped(*t, preset.textures.mipmaps);
        for (const std::vector<gl::Texture>* list : {&m_state->baseColours, &m_state->factorTexels})
            for (const gl::Texture& t : *list)
                gl::setMipmapped(t, preset.textures.mipmaps);
        m_state->texturesMipmapped = preset.textures.mipmaps;
        m_state->linearColours = {}; // their mipmaps are the decoded values'
    }
}

const Preset& Renderer::preset() const
{
    return m_state->preset;
}

Bounds Renderer::meshBounds() const
{
    return m_state->mesh ? m_state->mesh->bounds : Bounds{};
}

Bounds Renderer::furBounds() const
{
    return furBounds({}, 1.0);
}

Bounds Renderer::furBoundsAround(const Bounds& surface, double furScale) const
{
    if (!m_state->mesh || surface.empty())
        return surface;
    return fur::furBounds(m_state->preset, surface, m_state->maxima().length, furScale);
}

Bounds Renderer::furBounds(const Pose& pose, double furScale) const
{
    if (!m_state->mesh)
        return {};
    return fur::furBounds(m_state->preset, m_state->mesh->deformationBounds.at(pose),
                          m_state->maxima().length, furScale);
}

void Renderer::finish()
{
    glFinish();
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

bool Renderer::frameWouldChange(const FrameParams& params, const RenderTarget& target) const
{
    const RendererState& d = *m_state;
    if (!d.lastFrame || d.lastFrame->revision != d.revision || !(d.lastFrame->target == target))
        return true;
    FrameParams a = params, b = d.lastFrame->params;
    // The time moves nothing while the wind is still.
    if (d.preset.wind.still())
        a.timeSeconds = b.timeSeconds = 0.0;
    // The stage lights only lit presets and parts without fur.
    if (!d.preset.shading.lit() && params.bareParts.empty() && b.bareParts.empty())
        a.stage = b.stage = Stage{};
    return !(a == b);
}

FrameStats Renderer::render(const FrameParams& params, const RenderTarget& target)
{
    const gl::StateGuard guard;
    const std::optional<ShellPlan> plan = planFrame(*m_state, params, target);
    // Half float where asked or where a close-up adds shells; the float
    // target is the caller's size, so the plan holds for it too.
    const bool nonEmpty = target.width > 0 && target.height > 0;
    // A lit frame is lit in linear light (docs/shading.md, "Linear light"):
    // blended in the float target and encoded to sRGB at its resolve, so
    // the frame's shells never round to 8 bits in linear values. Its
    // exposure and tone curve apply there too, to a frame it clears (one
    // blended over what the target held would be graded twice). It is
    // cleared to the background's inverse of all that, so the background
    // comes out as the user's colour; what a frame that does not clear
    // blends over is decoded first.
    const bool linear = nonEmpty && m_state->preset.shading.lit();
    const bool graded = linear && params.clear && params.stage.graded();
    if (!nonEmpty || (!linear && params.precision == BlendPrecision::Target && !(plan && plan->added)))
        return renderInto(*m_state, params, plan, target, target, params);
    const RenderTarget blend = m_state->floatTarget.begin(target, !params.clear, linear);
    FrameParams inner = params;
    const double scale = graded ? std::exp2(params.stage.exposure) : 1.0;
    const ToneMapping curve = graded ? params.stage.toneMapping : ToneMapping::None;
    if (linear)
        for (int c = 0; c < 3; ++c)
            inner.background[c] = toneMappedInverse(srgbToLinear(params.background[c]), curve) / scale;
    FrameStats stats = renderInto(*m_state, inner, plan, blend, target, params);
    m_state->floatTarget.resolveInto(target, scale, curve, linear);
    stats.floatBlended = true;
    return stats;
}

void RendererDiagnostics::setSkipInvisible(bool skip)
{
    m_renderer.m_state->skipInvisible = skip;
}

namespace {

// A switch that changes the image: the next frame must be drawn again.
template <class T> void setImageSwitch(RendererState& state, T& field, const T& value)
{
    if (value == field)
        return;
    field = value;
    ++state.revision;
}

} // namespace

void RendererDiagnostics::setShaderChecks(const ShaderChecks& checks)
{
    setImageSwitch(*m_renderer.m_state, m_renderer.m_state->checks, checks);
}

void RendererDiagnostics::setShellPassProbe(const ShellPassProbe& probe)
{
    setImageSwitch(*m_renderer.m_state, m_renderer.m_state->probe, probe);
}

void RendererDiagnostics::setCountShellFragments(bool count)
{
    RendererState& d = *m_renderer.m_state;
    d.countFragments = count;
    if (count && !d.fragmentQuery) {
        GLuint q = 0;
        glGenQueries(1, &q);
        d.fragmentQuery = gl::Query(q);
    }
}

void RendererDiagnostics::setSeparateShellDraws(bool separate)
{
    m_renderer.m_state->separateDraws = separate;
}

double RendererDiagnostics::shadowMapTexel(int light) const
{
    const RendererState& d = *m_renderer.m_state;
    if (light < 0 || light >= kMaxStageLights || d.lastShadows.lights[std::size_t(light)].layer < 0)
        return 0.0;
    return d.lastShadows.lights[std::size_t(light)].texel;
}

Image RendererDiagnostics::shadowMap(int light, int size) const
{
    const RendererState& d = *m_renderer.m_state;
    if (light < 0 || light >= kMaxStageLights || size <= 0)
        return {};
    const int layer = d.lastShadows.lights[std::size_t(light)].layer;
    if (layer < 0 || layer >= d.shadowMaps.count || d.shadowMaps.size != d.lastShadows.size)
        return {};
    const gl::StateGuard guard;
    // Blitted (nearest) into a depth texture of the asked size, then read.
    glActiveTexture(GL_TEXTURE0);
    const gl::Texture small = gl::createTexture();
    glBindTexture(GL_TEXTURE_2D, small.id());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT32F, size, size, 0, GL_DEPTH_COMPONENT, GL_FLOAT,
                 nullptr);
    const gl::Framebuffer fbo = gl::createFramebuffer();
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo.id());
    glFramebufferTexture2D(GL_DRAW_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, small.id(), 0);
    glDrawBuffer(GL_NONE);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, d.shadowMaps.layers[std::size_t(layer)].id());
    glDisable(GL_SCISSOR_TEST);
    const int full = d.shadowMaps.size;
    glBlitFramebuffer(0, 0, full, full, 0, 0, size, size, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo.id());
    glReadBuffer(GL_NONE);
    GLint pack = 4;
    glGetIntegerv(GL_PACK_ALIGNMENT, &pack);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    std::vector<float> texels(std::size_t(size) * std::size_t(size));
    glReadPixels(0, 0, size, size, GL_DEPTH_COMPONENT, GL_FLOAT, texels.data());
    glPixelStorei(GL_PACK_ALIGNMENT, pack);
    Image image(size, size, 1);
    for (int y = 0; y < size; ++y) // GL's rows are bottom-up
        for (int x = 0; x < size; ++x)
            image.at(x, y, 0) = texels[std::size_t(size - 1 - y) * std::size_t(size) + std::size_t(x)];
    return image;
}

UploadCounts uploadCounts(const Renderer& renderer)
{
    UploadCounts counts = renderer.m_state->uploads;
    counts.uniformBlockBytes = renderer.m_state->blocks.bytesWritten();
    return counts;
}

} // namespace fur
