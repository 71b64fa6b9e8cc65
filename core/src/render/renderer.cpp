#include "render/float_blend_target.hpp"
#include "render/gl/driver_pin.hpp"
#include "render/gl/gpu_fins.hpp"
#include "render/gl/gpu_mesh.hpp"
#include "render/gl/gpu_texture.hpp"
#include "render/gl/prefiltered_layers.hpp"
#include "render/gl/shell_programs.hpp"
#include "render/gl/state_guard.hpp"
#include "render/packed_shell_texels.hpp"

#include <fur/base/error.hpp>
#include <fur/material/base_colours.hpp>
#include <fur/preset/preset_fields.hpp>
#include <fur/render/content_hash.hpp>
#include <fur/render/hidden_shells.hpp>
#include <fur/render/prefiltered_shells.hpp>
#include <fur/render/renderer.hpp>
#include <fur/render/shell_groups.hpp>
#include <fur/render/shell_model.hpp>
#include <fur/render/shell_plan.hpp>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <exception>
#include <numbers>
#include <optional>

namespace fur {

namespace {

static_assert(gl::kPrefilteredUnit == GLuint(gl::StateGuard::kArrayTextureUnit),
              "the state guard saves the unit the prefiltered layers are bound on");

constexpr float kWhite[4] = {1.0f, 1.0f, 1.0f, 1.0f};
constexpr float kNoDirection[4] = {0.5f, 0.5f, 0.0f, 1.0f}; // a direction map's "no bend"

} // namespace

struct Renderer::Impl {
    Preset preset;
    std::optional<gl::GpuMesh> mesh;
    // Made from the mesh on the first frame with fins (gl/gpu_fins.hpp).
    std::optional<gl::GpuFins> fins;
    gl::Texture diffuse, alpha, length, direction;
    // The diffuse's RGB and the mask's red in one texture where that is
    // exact (render/packed_shell_texels.hpp): plain, lit and grouped shells
    // read it once.
    // Empty (id 0) otherwise.
    gl::Texture packedTexels;
    // The mesh's material colours (MaterialTextures::baseColours), and for
    // materials past their end the factor alone (made with the mesh).
    std::vector<gl::Texture> baseColours;
    std::vector<std::uint64_t> baseColourHashes;
    std::vector<gl::Texture> factorTexels;
    gl::Texture white; // glTF's default material
    std::uint64_t meshHash = 0;
    std::uint64_t textureHashes[4] = {0, 0, 0, 0};
    // Each slot's image as uploaded (0 x 0 for an empty slot's neutral texel).
    struct UploadedSize {
        int width = 0, height = 0, channels = 0;
        bool highDynamicRange = false; // a float texture, not 8-bit
    };
    UploadedSize uploadedSizes[4];
    bool texturesUploaded = false;
    // Bumped whenever something that shapes the image changes; the last
    // frame remembers the revision, parameters and target it was drawn with.
    std::uint64_t revision = 1;
    struct LastFrame {
        std::uint64_t revision = 0;
        FrameParams params;
        RenderTarget target;
    };
    std::optional<LastFrame> lastFrame;
    TextureMaxima textureMax;
    bool texturesMipmapped = false;
    gl::ShellPrograms programs;
    bool separateDraws = false;
    bool countFragments = false;
    bool skipInvisible = true;
    ShellPassProbe probe;
    ShaderChecks checks;
    gl::Query fragmentQuery;
    UploadCounts uploads;
    // The authored shells' ramp colours for grouped frames (fewer shells
    // than authored), a uniform block, and what they were made from:
    // uploaded again only when the ramp or the authored count change.
    std::optional<std::pair<ColourRamp, int>> shellColoursKey;
    std::vector<float> authoredColours; // what the block holds, unpadded (authoredShellColours)
    gl::Buffer shellColours;
    // Far fur's layers (fur/render/prefiltered_shells.hpp), per drawn count.
    gl::PrefilteredLayers prefilteredLayers;
    FloatBlendTarget floatTarget; // BlendPrecision::Float frames blend here

    static_assert(limits::kMaxLayers == 256, "fur.frag's ShellColours block holds vec4 uShellColour[256]");

    void prepareShellColours(int authored)
    {
        if (shellColoursKey && shellColoursKey->first == preset.ramp && shellColoursKey->second == authored)
            return;
        // std140 vec4[kMaxLayers]: tightly packed RGBA floats, the rest zero.
        authoredColours = authoredShellColours(preset.ramp, authored);
        std::vector<float> block = authoredColours;
        block.resize(std::size_t(limits::kMaxLayers) * 4, 0.0f);
        if (!shellColours)
            shellColours = gl::createBuffer();
        glBindBuffer(GL_UNIFORM_BUFFER, shellColours.id());
        glBufferData(GL_UNIFORM_BUFFER, GLsizeiptr(block.size() * sizeof(float)), block.data(),
                     GL_DYNAMIC_DRAW);
        shellColoursKey.emplace(preset.ramp, authored);
        ++uploads.shellColours;
    }

    void uploadTextures(const MaterialTextures& t)
    {
        const bool mip = preset.textures.mipmaps;
        const Image* images[4] = {&t.diffuse, &t.alpha, &t.length, &t.direction};
        gl::Texture* slots[4] = {&diffuse, &alpha, &length, &direction};
        const float* fallbacks[4] = {kWhite, kWhite, kWhite, kNoDirection};
        std::uint64_t hashes[4];
        // Upload every changed one first: a failure leaves the previous set.
        std::optional<gl::Texture> fresh[4];
        for (int i = 0; i < 4; ++i) {
            hashes[i] = contentHash(*images[i]);
            if (!texturesUploaded || hashes[i] != textureHashes[i])
                fresh[i] = gl::uploadTexture(*images[i], mip, fallbacks[i]);
        }
        // The packed texels follow the diffuse and the mask.
        std::optional<gl::Texture> freshPacked;
        if (fresh[0] || fresh[1]) {
            const std::optional<Image> packed = packDiffuseAndMask(t.diffuse, t.alpha);
            freshPacked = packed ? gl::uploadTexture(*packed, mip, kWhite) : gl::Texture();
        }
        bool changed = false;
        if (freshPacked) {
            packedTexels = std::move(*freshPacked);
            if (packedTexels)
                ++uploads.packedTexels;
        }
        for (int i = 0; i < 4; ++i) {
            if (fresh[i]) {
                *slots[i] = std::move(*fresh[i]);
                uploadedSizes[i] = {images[i]->width, images[i]->height, images[i]->channels,
                                    images[i]->highDynamicRange};
                textureHashes[i] = hashes[i];
                ++uploads.textures;
                changed = true;
            }
        }
        // The mesh's colours: the same rule, one texture per material.
        std::vector<std::optional<gl::Texture>> freshColours(t.baseColours.size());
        std::vector<std::uint64_t> colourHashes(t.baseColours.size());
        for (std::size_t i = 0; i < t.baseColours.size(); ++i) {
            colourHashes[i] = contentHash(t.baseColours[i]);
            if (i >= baseColours.size() || colourHashes[i] != baseColourHashes[i])
                freshColours[i] = gl::uploadTexture(t.baseColours[i], mip, kWhite);
        }
        baseColours.resize(t.baseColours.size());
        for (std::size_t i = 0; i < t.baseColours.size(); ++i)
            if (freshColours[i]) {
                baseColours[i] = std::move(*freshColours[i]);
                ++uploads.textures;
                changed = true;
            }
        if (baseColourHashes.size() != colourHashes.size())
            changed = true;
        baseColourHashes = std::move(colourHashes);
        if (changed) {
            textureMax = textureMaxima(t.diffuse, t.alpha, t.length);
            ++revision;
        }
        texturesMipmapped = mip;
        texturesUploaded = true;
    }

    // What unit 0 holds for a material's colour.
    GLuint materialColour(int material) const
    {
        if (material < 0)
            return white.id();
        if (std::size_t(material) < baseColours.size())
            return baseColours[std::size_t(material)].id();
        return std::size_t(material) < factorTexels.size() ? factorTexels[std::size_t(material)].id()
                                                           : white.id();
    }

    // Binds drawn shells' prefiltered layers on their unit, made first when
    // the textures or the ramp changed or the count is new.
    // Leaves the draw framebuffer and viewport unset when it made any.
    void bindPrefilteredLayers(int authored, int drawn)
    {
        prepareShellColours(authored);
        glBindBufferBase(GL_UNIFORM_BUFFER, gl::kShellColoursBinding, shellColours.id());
        gl::PrefilterContent content;
        content.diffuseHash = textureHashes[0];
        content.maskHash = textureHashes[1];
        content.width = std::max({uploadedSizes[0].width, uploadedSizes[1].width, 1});
        content.height = std::max({uploadedSizes[0].height, uploadedSizes[1].height, 1});
        content.colours = authoredColours; // the ramp at j / N, made by prepareShellColours
        bool made = false;
        const gl::Texture& layers = prefilteredLayers.get(content, drawn, diffuse.id(), alpha.id(), made);
        if (made)
            ++uploads.prefilteredLayers;
        glActiveTexture(GL_TEXTURE0 + gl::kPrefilteredUnit);
        glBindTexture(GL_TEXTURE_2D_ARRAY, layers.id());
        glBindSampler(gl::kPrefilteredUnit, 0); // a host's sampler there would filter otherwise
        glActiveTexture(GL_TEXTURE0);
    }

    ContentMaxima maxima() const
    {
        return contentMaxima(preset, textureMax, mesh && mesh->hasLengthFactors,
                             mesh ? mesh->maxLengthFactor : 1.0);
    }

    // The stage and the shading block as a lit program's uniform values:
    // light directions in world space for this camera, the model's linear
    // part and the eye relative to the mesh origin, composed in double once
    // a frame for the base and the shell programs.
    struct LightingUniforms {
        glm::mat3 linear{1.0f}, normalMatrix{1.0f};
        glm::vec3 eyeFromOrigin{0.0f};
        float ambient[27] = {};
        float directions[kMaxStageLights * 3] = {};
        float radiance[kMaxStageLights * 3] = {};
    };

    static LightingUniforms lightingUniforms(const FrameParams& params, const glm::dmat4& model)
    {
        LightingUniforms u;
        const glm::dmat3 linear(model);
        const double det = glm::determinant(linear);
        u.linear = glm::mat3(linear);
        u.normalMatrix = glm::mat3(std::abs(det) > 1e-300 ? glm::transpose(glm::inverse(linear)) : linear);
        u.eyeFromOrigin = glm::vec3(params.camera.eye - glm::dvec3(model[3]));
        const IrradianceSH sh = params.stage.ambient.irradiance();
        for (int i = 0; i < 9; ++i)
            for (int c = 0; c < 3; ++c)
                u.ambient[i * 3 + c] = float(sh.coefficients[std::size_t(i)][c]);
        const int lights = std::min(int(params.stage.lights.size()), kMaxStageLights);
        for (int i = 0; i < lights; ++i) {
            const DirectionalLight& light = params.stage.lights[std::size_t(i)];
            const glm::dvec3 l =
                lightDirection(light, params.camera.eye, params.camera.target, params.camera.up);
            const glm::dvec3 e = light.colour * light.intensity;
            for (int c = 0; c < 3; ++c) {
                u.directions[i * 3 + c] = float(l[c]);
                u.radiance[i * 3 + c] = float(e[c]);
            }
        }
        return u;
    }

    void setLightingUniforms(const gl::ShellProgram& p, const LightingUniforms& u) const
    {
        glUniformMatrix3fv(p.modelLinear, 1, GL_FALSE, glm::value_ptr(u.linear));
        glUniformMatrix3fv(p.normalMatrix, 1, GL_FALSE, glm::value_ptr(u.normalMatrix));
        glUniform3f(p.eyeFromOrigin, u.eyeFromOrigin.x, u.eyeFromOrigin.y, u.eyeFromOrigin.z);
        glUniform3fv(p.ambientSH, 9, u.ambient);
        glUniform3fv(p.lightDirection, kMaxStageLights, u.directions);
        glUniform3fv(p.lightRadiance, kMaxStageLights, u.radiance);
        const ShadingSettings& s = preset.shading;
        glUniform1f(p.occlusion, float(s.occlusion));
        glUniform1f(p.occlusionCurve, float(s.occlusionCurve));
        glUniform1f(p.normalBlend, float(s.normalBlend));
        glUniform1f(p.wrap, float(s.wrap));
        const auto lobe = [](GLint colour, GLint exponent, GLint shift, const SpecularLobe& l) {
            const glm::vec3 c(l.colour * l.strength);
            glUniform3f(colour, c.r, c.g, c.b);
            glUniform1f(exponent, float(l.exponent));
            glUniform1f(shift, float(l.shift));
        };
        lobe(p.primaryColour, p.primaryExponent, p.primaryShift, s.primary);
        lobe(p.secondaryColour, p.secondaryExponent, p.secondaryShift, s.secondary);
        const glm::vec3 rim(s.rimColour * s.rimStrength);
        glUniform3f(p.rimColour, rim.r, rim.g, rim.b);
        glUniform1f(p.rimPower, float(s.rimPower));
        glUniform1f(p.rimFocus, float(s.rimFocus));
        glUniform1f(p.maskScale, float(s.maskScale));
        glUniform1ui(p.maskSeed, s.maskSeed);
    }

    void setCommonUniforms(const gl::ShellProgram& p, const glm::mat4& mvp) const
    {
        glUniformMatrix4fv(p.modelViewProjection, 1, GL_FALSE, glm::value_ptr(mvp));
        glUniform2f(p.uvScale, float(preset.textures.uvScale.x), float(preset.textures.uvScale.y));
        glUniform2f(p.uvOffset, float(preset.textures.uvOffset.x), float(preset.textures.uvOffset.y));
        if (p.meshUvScale >= 0) {
            // The tiling undone in double: mesh UV = (uv - offset) / scale.
            const glm::dvec2 scale = 1.0 / preset.textures.uvScale;
            const glm::dvec2 offset = -preset.textures.uvOffset * scale;
            glUniform2f(p.meshUvScale, float(scale.x), float(scale.y));
            glUniform2f(p.meshUvOffset, float(offset.x), float(offset.y));
        }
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
    gl::keepDriverLoadedUnderSanitizers();
    // Fail early (at start-up, not mid-frame) if the shaders do not build.
    const gl::StateGuard guard;
    m_impl->programs.get({});
    m_impl->programs.get({true, false, false, false, false});
    m_impl->uploadTextures({});
    m_impl->white = gl::uploadTexture({}, false, kWhite);
    m_impl->uploads = {};
}

Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

void Renderer::setMesh(const Mesh& mesh)
{
    validateMesh(mesh, "renderer mesh");
    const std::uint64_t hash = contentHash(mesh);
    if (m_impl->mesh && hash == m_impl->meshHash)
        return;                 // already on the GPU
    const gl::StateGuard guard; // may run inside a host's paint call
    m_impl->mesh = gl::GpuMesh::upload(mesh);
    m_impl->fins.reset();
    m_impl->factorTexels.clear();
    for (const MeshMaterial& material : mesh.materials)
        m_impl->factorTexels.push_back(
            gl::uploadTexture(baseColourTexel(material), m_impl->preset.textures.mipmaps, kWhite));
    m_impl->meshHash = hash;
    ++m_impl->uploads.meshes;
    ++m_impl->revision;
}

void Renderer::setTextures(const MaterialTextures& textures)
{
    const gl::StateGuard guard;
    m_impl->uploadTextures(textures);
}

bool Renderer::updatePaintedMap(PaintableMap which, const Image& map, int x, int y, int width, int height)
{
    Impl& d = *m_impl;
    const int slot = which == PaintableMap::Length ? 2 : 3; // as in uploadTextures
    const Impl::UploadedSize& size = d.uploadedSizes[slot];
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
    if (preset == m_impl->preset)
        return;
    // What a file may not say may not be drawn either: uvScale 0 would make
    // infinite coordinates, clumps 0 a division by zero in fur.frag.
    validatePreset(preset, "preset \"" + preset.name + "\"");
    m_impl->preset = preset;
    ++m_impl->revision;
    if (preset.textures.mipmaps != m_impl->texturesMipmapped) {
        const gl::StateGuard guard;
        for (const gl::Texture* t :
             {&m_impl->diffuse, &m_impl->alpha, &m_impl->length, &m_impl->direction, &m_impl->packedTexels})
            if (*t)
                gl::setMipmapped(*t, preset.textures.mipmaps);
        for (const std::vector<gl::Texture>* list : {&m_impl->baseColours, &m_impl->factorTexels})
            for (const gl::Texture& t : *list)
                gl::setMipmapped(t, preset.textures.mipmaps);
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
    return furBounds({}, 1.0);
}

Bounds Renderer::furBounds(const Pose& pose, double furScale) const
{
    if (!m_impl->mesh)
        return {};
    return fur::furBounds(m_impl->preset, m_impl->mesh->deformationBounds.at(pose), m_impl->maxima().length,
                          furScale);
}

void Renderer::setSkipInvisible(bool skip)
{
    m_impl->skipInvisible = skip;
}

void Renderer::setShaderChecks(const ShaderChecks& checks)
{
    if (checks == m_impl->checks)
        return;
    m_impl->checks = checks;
    ++m_impl->revision;
}

void Renderer::setShellPassProbe(const ShellPassProbe& probe)
{
    if (probe == m_impl->probe)
        return;
    m_impl->probe = probe;
    ++m_impl->revision;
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

bool Renderer::frameWouldChange(const FrameParams& params, const RenderTarget& target) const
{
    const Impl& d = *m_impl;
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
    if (params.precision == BlendPrecision::Target || target.width <= 0 || target.height <= 0)
        return renderInto(params, target, target);
    const RenderTarget blend = m_impl->floatTarget.begin(target, !params.clear);
    const FrameStats stats = renderInto(params, blend, target);
    m_impl->floatTarget.resolveInto(target);
    return stats;
}

FrameStats Renderer::renderInto(const FrameParams& params, const RenderTarget& target,
                                const RenderTarget& callerTarget)
{
    Impl& d = *m_impl;
    // Remember the frame only once it was drawn: after a throw (a shader
    // variant that fails to compile) the next frame must be tried again.
    struct RecordOnSuccess {
        Impl& d;
        const FrameParams& params;
        const RenderTarget& target;
        int exceptions = std::uncaught_exceptions();
        ~RecordOnSuccess()
        {
            if (std::uncaught_exceptions() == exceptions)
                d.lastFrame = Impl::LastFrame{d.revision, params, target};
        }
    } record{d, params, callerTarget};
    FrameStats stats;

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
    gl::GpuMesh& mesh = *d.mesh;
    const bool posed = !params.pose.empty() && (mesh.skinned || mesh.morphed);
    if (posed && ((mesh.skinned && params.pose.palette.size() != mesh.paletteSize) ||
                  (mesh.morphed && params.pose.morphWeights.size() != mesh.morphWeightCount)))
        throw Error::at("renderer", "pose",
                        std::to_string(params.pose.palette.size()) + " palette transforms and " +
                            std::to_string(params.pose.morphWeights.size()) +
                            " morph weights for a mesh with " + std::to_string(mesh.paletteSize) + " and " +
                            std::to_string(mesh.morphWeightCount));
    if (!(params.furScale > 0.0 && std::isfinite(params.furScale)))
        throw Error::at("renderer", "fur scale",
                        std::to_string(params.furScale) + " is not a finite value > 0");
    // The posed mesh's bounds decide culling and the LOD's shell count.
    const Bounds bounds = posed ? mesh.deformationBounds.at(params.pose) : mesh.bounds;
    ShellPlan plan = planShells(preset, params, bounds, d.maxima(), target.width, target.height);
    if (!d.skipInvisible) {
        plan.culled = false;
        plan.instances = plan.drawn;
    }
    const ShellFrame frame = shellFrame(preset, params.timeSeconds, plan.drawn);
    stats.shellsAuthored = frame.authored;
    stats.shellCount = frame.drawn;
    stats.shellsTrimmed = plan.culled ? 0 : frame.drawn - plan.instances;
    stats.adaptive = plan.adaptive;
    // Planned only for a prefilterable preset, so always with fewer shells grouped.
    const bool prefiltered = plan.prefiltered && frame.grouped;
    stats.prefiltered = prefiltered;
    // Stacked, the M layers are one drawn shell's reads: one instance.
    const bool stacked = prefiltered && plan.prefilteredStack;
    stats.prefilteredStack = stacked;
    if (stacked)
        plan.instances = std::min(plan.instances, 1);
    stats.shellsDrawn = plan.instances;
    stats.culled = plan.culled;
    stats.furDepthPixels = plan.furDepthPixels;
    if (plan.culled)
        return stats; // nothing of the fur or its mesh is in view
    if (prefiltered && plan.instances > 0) {
        d.bindPrefilteredLayers(frame.authored, frame.drawn);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target.framebuffer);
        glViewport(target.x, target.y, target.width, target.height);
    }

    // Model, view and projection composed in double; the mesh's own origin
    // is folded in here so the float matrix only carries eye-relative values.
    // The fur is grown in preset units: the mesh is taken there by
    // 1 / furScale in fur.vert and brought back by the model matrix.
    const glm::dmat4 model = params.model * glm::translate(glm::dmat4(1.0), d.mesh->origin) *
                             glm::scale(glm::dmat4(1.0), glm::dvec3(params.furScale));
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
    glActiveTexture(GL_TEXTURE3);
    glBindTexture(GL_TEXTURE_2D, d.direction.id());
    glBindSampler(3, 0);
    const bool skin = posed && mesh.skinned;
    const bool morph = posed && mesh.morphed;
    // The motion bend needs the pose a moment ago, of the same shape.
    const bool motion =
        posed && preset.motion.on() && params.pastPose.palette.size() == params.pose.palette.size() &&
        params.pastPose.morphWeights.size() == params.pose.morphWeights.size() && !params.pastPose.empty();
    if (posed) {
        // The palette and weights only: the mesh stays on the GPU.
        mesh.uploadPose(params.pose, motion ? &params.pastPose : nullptr);
        const auto bindBuffer = [](GLuint unit, const gl::Texture& t) {
            glActiveTexture(GL_TEXTURE0 + unit);
            glBindTexture(GL_TEXTURE_BUFFER, t.id());
        };
        if (skin)
            bindBuffer(gl::kPaletteUnit, mesh.paletteTexture);
        if (morph) {
            bindBuffer(gl::kMorphDeltaUnit, mesh.morphDeltaTexture);
            bindBuffer(gl::kMorphWeightUnit, mesh.morphWeightTexture);
        }
        glActiveTexture(GL_TEXTURE0);
    }

    // Base mesh: diffuse * ramp(0) (lit: by Lambert), depth write on, back
    // faces culled.
    const bool lit = preset.shading.lit();
    // Parts without fur: the index buffer arranged with the furred
    // triangles first (uploaded only when the choice changes).
    if (mesh.arrangeParts(params.bareParts))
        ++d.uploads.partArrangements;
    const bool bare = !mesh.bareRanges.empty();
    // The shells hidden behind a closed mesh's near side are clipped away
    // (fur/render/hidden_shells.hpp), as every shell pass variant allows.
    HiddenShellScene hiddenScene;
    // Parts may leave triangles out; with bare parts the base draws only theirs and the fur's.
    hiddenScene.clippableMesh =
        mesh.hiddenShellMesh && mesh.arrangedIndices.size() == mesh.storedIndices.size();
    hiddenScene.bendRadius = mesh.bendRadius;
    // The fur's reach (its longest strand and the wind's sway, as its bounds
    // grow by) in the mesh's units: the fur grows in preset units, furScale
    // of the mesh's each.
    hiddenScene.furLength = furReach(preset, d.maxima().length, params.furScale);
    hiddenScene.posed = posed;
    hiddenScene.bent = preset.groom.combs() || preset.groom.hangs() || preset.wind.strength > 0.0;
    hiddenScene.model = glm::dmat3(model);
    hiddenScene.eyeOutsideFur = plan.eyeOutsideFur;
    hiddenScene.depthTested = !d.probe.noDepthTest;
    const bool clipHidden = hiddenShellsClippable(hiddenScene) && !d.probe.drawHiddenShells;
    // The fins' fade and the hidden shells' clip need the eye and the
    // normal matrix, lit or not.
    const std::optional<Impl::LightingUniforms> lighting =
        lit || bare || preset.fins.on() || clipHidden ? std::optional(Impl::lightingUniforms(params, model))
                                                      : std::nullopt;
    // A diffuse slot of source "mesh": each run of one material's furred
    // triangles with that material's colour (its own draws, shells and
    // all); otherwise one run, the preset's diffuse.
    const bool meshColour = preset.textures.diffuse.kind == TextureSlot::Kind::Mesh;
    std::vector<gl::GpuMesh::MaterialRange> furRuns;
    if (meshColour)
        furRuns = mesh.furRanges;
    else if (mesh.furIndexCount > 0)
        furRuns.push_back({0, mesh.furIndexCount, -1});
    const auto bindRun = [&](const gl::GpuMesh::MaterialRange& run) {
        if (meshColour) {
            glActiveTexture(GL_TEXTURE0);
            glBindTexture(GL_TEXTURE_2D, d.materialColour(run.material));
        }
    };
    const auto at = [](const gl::GpuMesh::MaterialRange& run) {
        return reinterpret_cast<const void*>(std::size_t(run.first) * sizeof(std::uint32_t));
    };
    gl::ShellFeatures baseFeatures;
    baseFeatures.checkNonFinite = d.checks.flagNonFinite;
    baseFeatures.injectNaN = d.checks.injectNaN;
    baseFeatures.meshColour = meshColour;
    baseFeatures.lit = lit;
    baseFeatures.lights = lit ? std::min(int(params.stage.lights.size()), kMaxStageLights) : 0;
    baseFeatures.skin = skin;
    baseFeatures.morph = morph;
    const gl::ShellProgram& base = d.programs.get(baseFeatures);
    glUseProgram(base.program.id());
    d.setCommonUniforms(base, mvp);
    glUniform1f(base.meshToFur, float(1.0 / params.furScale));
    if (lit)
        d.setLightingUniforms(base, *lighting);
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(mirrored ? GL_CW : GL_CCW);
    for (const gl::GpuMesh::MaterialRange& run : furRuns) {
        bindRun(run);
        glDrawElements(GL_TRIANGLES, run.count, GL_UNSIGNED_INT, at(run));
        ++stats.drawCalls;
    }
    stats.triangles = std::size_t(mesh.indexCount / 3);
    if (bare) {
        // Lambert and ambient under the stage whatever the fur's shading;
        // the root's occlusion is the fur's, not theirs.
        gl::ShellFeatures bareFeatures = baseFeatures;
        bareFeatures.lit = true;
        bareFeatures.bare = true;
        bareFeatures.meshColour = true; // its material's colour in uDiffuse
        bareFeatures.lights = std::min(int(params.stage.lights.size()), kMaxStageLights);
        const gl::ShellProgram& program = d.programs.get(bareFeatures);
        glUseProgram(program.program.id());
        d.setCommonUniforms(program, mvp);
        glUniform1f(program.meshToFur, float(1.0 / params.furScale));
        d.setLightingUniforms(program, *lighting);
        glUniform1f(program.occlusion, 0.0f);
        for (const gl::GpuMesh::MaterialRange& range : mesh.bareRanges) {
            glActiveTexture(GL_TEXTURE0);
            glBindTexture(GL_TEXTURE_2D, d.materialColour(range.material));
            glDrawElements(GL_TRIANGLES, range.count, GL_UNSIGNED_INT, at(range));
            ++stats.drawCalls;
        }
        if (!meshColour) { // the shells read the preset's diffuse again
            glActiveTexture(GL_TEXTURE0);
            glBindTexture(GL_TEXTURE_2D, d.diffuse.id());
        }
    }

    // Shells: every one in one instanced draw, instance 0 innermost, blended
    // with the demo's glBlendFuncSeparate, culling off, depth LESS with
    // depth write left on, no sorting; on a closed mesh the surface turned
    // well away clipped (clipHidden above).
    gl::ShellFeatures features;
    features.checkNonFinite = d.checks.flagNonFinite;
    features.injectNaN = d.checks.injectNaN;
    features.shells = true;
    features.meshColour = meshColour;
    features.wind = frame.wind && !d.probe.noVertexWind;
    features.lengthVertex = preset.length.source == LengthSource::Vertex && d.mesh->hasLengthFactors;
    features.lengthTexture = preset.length.source == LengthSource::Texture && d.textureMax.hasLengthMap;
    features.lengthMeshUv = features.lengthTexture && preset.length.mapSpace == LengthMapSpace::Mesh;
    features.opacityCorrection = frame.powerCorrected();
    features.shellGroups = frame.grouped && !prefiltered;
    features.prefiltered = prefiltered;
    features.stackedLayers = stacked ? frame.drawn : 0;
    features.lit = lit;
    features.lights = baseFeatures.lights;
    features.skin = skin;
    features.morph = morph;
    features.motion = motion;
    // Grooming: gravity, or the direction map's bend where there is a map.
    const GroomSettings& groom = preset.groom;
    const bool combs = groom.combs() && d.uploadedSizes[3].width > 0;
    features.groom = combs || groom.hangs();
    features.strandShape = preset.strand.shaped();
    features.hiddenShellCull = clipHidden;
    // Terms switched off (strength 0) and absent lights compile away.
    const ShadingSettings& shading = preset.shading;
    features.lobes =
        lit && features.lights > 0 && (shading.primary.strength > 0.0 || shading.secondary.strength > 0.0);
    features.rim = lit && features.lights > 0 && shading.rimStrength > 0.0;
    features.maskStrand = features.lobes && shading.secondaryMask == SpecularMask::Strand;
    features.maskNoise = features.lobes && shading.secondaryMask == SpecularMask::Noise;
    if (features.shellGroups && plan.instances > 0) {
        d.prepareShellColours(frame.authored);
        glBindBufferBase(GL_UNIFORM_BUFFER, gl::kShellColoursBinding, d.shellColours.id());
    }
    // What the shell pass and the fin pass share: where a vertex goes at a
    // height, and how it is shaded.
    const auto setShellUniforms = [&](const gl::ShellProgram& shell) {
        glUseProgram(shell.program.id());
        d.setCommonUniforms(shell, mvp);
        glUniform1f(shell.meshToFur, float(1.0 / params.furScale));
        if (lighting)
            d.setLightingUniforms(shell, *lighting);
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
        if (features.motion) {
            glUniform1f(shell.stiffness, float(preset.wind.stiffness));
            glUniform1f(shell.motionScale, float(-preset.motion.strength / kMotionSampleSeconds));
            glUniform1f(shell.motionMaxBend, float(preset.motion.maxBend));
            glUniform1i(shell.paletteSize, GLint(mesh.paletteSize));
            glUniform1i(shell.morphWeightCount, GLint(mesh.morphWeightCount));
        }
        if (features.strandShape) {
            const StrandSettings& s = preset.strand;
            glUniform1f(shell.strandDensity, float(s.density));
            glUniform2f(shell.taper, float(s.rootThickness), float(s.tipThickness));
            glUniform1f(shell.lengthVariation, float(s.lengthVariation));
            glUniform2f(shell.curl, float(s.curlRadius), float(s.curlTurns));
            glUniform1f(shell.clumping, float(s.clumping));
            glUniform1f(shell.clumps, float(s.clumps));
        }
        if (features.groom) {
            glUniform1f(shell.stiffness, float(preset.wind.stiffness));
            glUniform1f(shell.groomAngle, float(combs ? groom.strength * std::numbers::pi / 2.0 : 0.0));
            glUniform1f(shell.groomProfile, float(groom.profile));
            // Gravity is a world direction (the mesh's down by default), taken
            // into the mesh's space through the model matrix: fur hangs down as
            // the model turns.
            const glm::dvec3 world =
                groom.gravityDirection == glm::dvec3(0.0) ? -mesh.up : glm::normalize(groom.gravityDirection);
            const glm::dmat3 linear(model);
            const glm::dvec3 local = std::abs(glm::determinant(linear)) > 1e-300
                                         ? glm::normalize(glm::inverse(linear) * world)
                                         : world;
            glUniform3f(shell.gravity, float(local.x), float(local.y), float(local.z));
            glUniform1f(shell.gravityStrength, float(groom.gravity));
        }
    };
    glDisable(GL_CULL_FACE);
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);

    // Fins, before the shells: tested against the base mesh's depth and
    // writing none, so the shells draw over them exactly as without fins
    // (a shell in front of a fin blends over it).
    // The pose's buffer textures bound for the mesh serve the copies too.
    if (preset.fins.on() && !furRuns.empty()) {
        if (!d.fins) {
            d.fins = gl::GpuFins::upload(mesh);
            ++d.uploads.finMeshes;
        }
        gl::GpuFins& fins = *d.fins;
        if (fins.arrange(mesh))
            ++d.uploads.finArrangements;
        glBindVertexArray(fins.doubled.vertexArray.id());
        gl::ShellFeatures finFeatures = features;
        finFeatures.fins = true;
        finFeatures.opacityCorrection = false;
        finFeatures.shellGroups = false;
        finFeatures.prefiltered = false;
        finFeatures.stackedLayers = 0;
        finFeatures.packedMask = false;      // unit 0 holds the diffuse alone here
        finFeatures.hiddenShellCull = false; // a fin stands on an edge: seen from the side
        const gl::ShellProgram& program = d.programs.get(finFeatures);
        setShellUniforms(program);
        glUniform1i(program.finTipFirst, fins.tipFirst);
        glUniform1f(program.finStrength, float(preset.fins.strength));
        glUniform1f(program.finFade, float(preset.fins.fade));
        glDepthMask(GL_FALSE);
        std::vector<gl::GpuMesh::MaterialRange> finRuns;
        if (meshColour)
            finRuns = fins.ranges;
        else
            finRuns.push_back({0, fins.indexCount, -1});
        for (const gl::GpuMesh::MaterialRange& run : finRuns) {
            if (run.count == 0)
                continue;
            bindRun(run);
            glDrawElements(GL_TRIANGLES, run.count, GL_UNSIGNED_INT, at(run));
            ++stats.drawCalls;
            ++stats.finDrawCalls;
            stats.triangles += std::size_t(run.count / 3);
        }
        glDepthMask(GL_TRUE);
        glBindVertexArray(mesh.vertexArray.id());
    }

    // The probe's reads out, on plain shells only.
    const bool plainShells =
        !features.shellGroups && !features.prefiltered && !features.lit && !features.strandShape;
    features.probeNoDiffuse = d.probe.noDiffuseRead && plainShells;
    features.probeNoMask = d.probe.noMaskRead && plainShells;
    // One read for the diffuse and the mask where they pack (the preset's
    // own diffuse), unless a probe asks for the two. Not for shaped strands:
    // they read the mask again at their own UVs (curl, clumps) and its
    // green, so packing would save no read (and their groups read the
    // diffuse alone). Prefiltered shells read their layer instead.
    features.packedMask = d.packedTexels && !meshColour && !features.prefiltered && !features.strandShape &&
                          !features.probeNoDiffuse && !features.probeNoMask && !d.probe.unpackedReads;
    if (features.packedMask) {
        glActiveTexture(GL_TEXTURE0); // the fins and the base read the diffuse alone
        glBindTexture(GL_TEXTURE_2D, d.packedTexels.id());
    }
    const gl::ShellProgram& shell = d.programs.get(features);
    setShellUniforms(shell);
    if (features.opacityCorrection)
        glUniform1f(shell.opacityExponent, float(frame.opacityExponent));
    if (features.shellGroups || features.prefiltered) {
        glUniform1i(shell.authored, frame.authored);
        glUniform1f(shell.authoredSpacing, float(preset.shells.thickness));
        glUniform2f(shell.viewportHalf, float(target.width) * 0.5f, float(target.height) * 0.5f);
    }
    if (features.hiddenShellCull)
        glEnable(GL_CLIP_DISTANCE0);
    if (features.prefiltered) {
        glUniform1f(shell.spanFilter, float(kPrefilterSpanFilter));
        glUniform1i(shell.footprintFilter, d.texturesMipmapped ? 1 : 0);
    }
    if (preset.shells.cullBackFaces || d.probe.cullBackFaces)
        glEnable(GL_CULL_FACE); // glCullFace(GL_BACK) and the winding as for the base
    if (d.probe.noDepthTest)
        glDisable(GL_DEPTH_TEST);
    if (d.countFragments)
        glBeginQuery(GL_SAMPLES_PASSED, d.fragmentQuery.id());
    // Every shell trimmed, or no part has fur: nothing to draw.
    for (const gl::GpuMesh::MaterialRange& run : plan.instances > 0 ? furRuns : decltype(furRuns){}) {
        bindRun(run);
        if (d.separateDraws) {
            for (int i = 0; i < plan.instances; ++i) {
                glUniform1i(shell.firstShell, i);
                glDrawElements(GL_TRIANGLES, run.count, GL_UNSIGNED_INT, at(run));
                ++stats.drawCalls;
            }
        } else {
            glDrawElementsInstanced(GL_TRIANGLES, run.count, GL_UNSIGNED_INT, at(run), plan.instances);
            ++stats.drawCalls;
            ++stats.instancedDrawCalls;
        }
    }
    glDisable(GL_CLIP_DISTANCE0);
    if (d.countFragments) {
        glEndQuery(GL_SAMPLES_PASSED);
        GLuint64 samples = 0;
        glGetQueryObjectui64v(d.fragmentQuery.id(), GL_QUERY_RESULT, &samples);
        stats.shellFragments = static_cast<long long>(samples);
    }
    stats.triangles +=
        std::size_t(mesh.furIndexCount / 3) * std::size_t(mesh.furIndexCount > 0 ? plan.instances : 0);
    stats.variant = features.describe() + (stats.finDrawCalls > 0 ? "+fins" : "");
    return stats;
}

} // namespace fur
