#include "render/renderer_state.hpp"

#include "render/coverage_lines.hpp"
#include "render/packed_shell_texels.hpp"

#include <fur/render/content_hash.hpp>
#include <fur/render/shell_groups.hpp>

#include <algorithm>

namespace fur {

static_assert(limits::kMaxLayers == 256, "fur.frag's ShellColours block holds vec4 uShellColour[256]");

void RendererState::prepareShellColours(int authored)
{
    // A lit preset's ramp in linear light (docs/shading.md), as materialBlock's.
    const ColourRamp ramp = preset.shading.lit() ? linearRamp(preset.ramp) : preset.ramp;
    if (shellColoursKey && shellColoursKey->first == ramp && shellColoursKey->second == authored)
        return;
    // std140 vec4[kMaxLayers]: tightly packed RGBA floats, the rest zero.
    authoredColours = authoredShellColours(ramp, authored);
    std::vector<float> block = authoredColours;
    block.resize(std::size_t(limits::kMaxLayers) * 4, 0.0f);
    if (!shellColours)
        shellColours = gl::createBuffer();
    glBindBuffer(GL_UNIFORM_BUFFER, shellColours.id());
    glBufferData(GL_UNIFORM_BUFFER, GLsizeiptr(block.size() * sizeof(float)), block.data(), GL_DYNAMIC_DRAW);
    shellColoursKey.emplace(ramp, authored);
    ++uploads.shellColours;
}

void RendererState::uploadTextures(const MaterialTextures& t)
{
    const bool mip = preset.textures.mipmaps;
    const Image* images[4] = {&t.diffuse, &t.alpha, &t.length, &t.direction};
    gl::Texture* slots[4] = {&diffuse, &alpha, &length, &direction};
    const float* fallbacks[4] = {kWhiteTexel, kWhiteTexel, kWhiteTexel, kNoDirectionTexel};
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
        freshPacked = packed ? gl::uploadTexture(*packed, mip, kWhiteTexel) : gl::Texture();
    }
    bool changed = false;
    if (freshPacked) {
        packedTexels = std::move(*freshPacked);
        if (packedTexels)
            ++uploads.packedTexels;
    }
    if (fresh[kMaskSlot])
        maskImage = t.alpha; // the light through the fur's lines are made from it when needed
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
            freshColours[i] = gl::uploadTexture(t.baseColours[i], mip, kWhiteTexel);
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
    // The sRGB copies follow the colour textures only (the data maps are
    // never decoded).
    const bool coloursChanged =
        fresh[kDiffuseSlot] || freshPacked ||
        std::any_of(freshColours.begin(), freshColours.end(), [](const auto& c) { return c.has_value(); }) ||
        baseColours.size() != linearColours.materials.size();
    if (coloursChanged)
        linearColours = {}; // made again from what is now uploaded
    if (changed) {
        textureMax = textureMaxima(t.diffuse, t.alpha, t.length);
        ++revision;
    }
    texturesMipmapped = mip;
    texturesUploaded = true;
}

void RendererState::prepareLinearColours()
{
    if (linearColours.made)
        return;
    glActiveTexture(GL_TEXTURE0); // a unit the state guard restores
    const bool mip = texturesMipmapped;
    linearColours.diffuse = diffuse ? gl::srgbCopy(diffuse, mip) : gl::Texture();
    linearColours.packed = packedTexels ? gl::srgbCopy(packedTexels, mip) : gl::Texture();
    linearColours.materials.clear();
    const std::vector<MeshMaterial>* materials = mesh ? &mesh->materials : nullptr;
    for (std::size_t i = 0; i < baseColours.size(); ++i) {
        const bool textured = materials && i < materials->size() && (*materials)[i].baseColourImage >= 0;
        linearColours.materials.push_back(textured ? gl::srgbCopy(baseColours[i], mip) : gl::Texture());
    }
    linearColours.made = true;
    ++uploads.linearColours;
}

namespace {

// `original`, or in a lit frame its sRGB copy where there is one, unless
// the preset's diffuse (a file or generator) is said to hold linear values.
GLuint diffuseRead(const RendererState& state, bool linear, const gl::Texture& original,
                   const gl::Texture& copy)
{
    const bool decoded = linear && state.preset.textures.diffuse.colourSpace == ColourSpace::Srgb;
    return decoded && copy ? copy.id() : original.id();
}

} // namespace

GLuint RendererState::diffuseTexture(bool linear) const
{
    return diffuseRead(*this, linear, diffuse, linearColours.diffuse);
}

GLuint RendererState::packedTexture(bool linear) const
{
    return diffuseRead(*this, linear, packedTexels, linearColours.packed);
}

GLuint RendererState::materialColour(int material, bool linear) const
{
    if (material < 0)
        return white.id();
    if (std::size_t(material) < baseColours.size()) {
        const std::size_t m = std::size_t(material);
        if (linear && m < linearColours.materials.size() && linearColours.materials[m])
            return linearColours.materials[m].id();
        return baseColours[m].id();
    }
    return std::size_t(material) < factorTexels.size() ? factorTexels[std::size_t(material)].id()
                                                       : white.id();
}

void RendererState::bindPrefilteredLayers(int authored, int drawn)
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
    const gl::Texture& layers =
        prefilteredLayers.get(content, drawn, diffuse.id(), alpha.id(), texturesMipmapped, made);
    if (made)
        ++uploads.prefilteredLayers;
    glActiveTexture(GL_TEXTURE0 + gl::kPrefilteredUnit);
    glBindTexture(GL_TEXTURE_2D_ARRAY, layers.id());
    glBindSampler(gl::kPrefilteredUnit, 0); // a host's sampler there would filter otherwise
    glActiveTexture(GL_TEXTURE0);
}

void RendererState::bindCoverageLines()
{
    std::optional<StrandSettings> shape;
    if (preset.strand.shaped())
        shape = preset.strand;
    if (!coverageLines || coverageLinesHash != textureHashes[kMaskSlot] || coverageLinesShape != shape) {
        // Uploading binds on the active unit: the profile's own, so no other binding is touched.
        glActiveTexture(GL_TEXTURE0 + gl::kCoverageProfileUnit);
        const CoverageLines lines = fur::coverageLines(maskImage, shape ? &*shape : nullptr);
        coverageLinesShape = shape;
        Image profile(kCoverageShapeHeights, 1, 1);
        profile.highDynamicRange = true;
        profile.pixels = lines.heightProfile;
        coverageProfile = gl::uploadTexture(profile, false, kWhiteTexel);
        coverageLines = gl::uploadVolume(lines.texels.data(), lines.width, lines.height,
                                         CoverageLines::kDirections * CoverageLines::kLevels);
        coverageLinesHash = textureHashes[kMaskSlot];
        ++uploads.coverageLines;
    }
    glActiveTexture(GL_TEXTURE0 + gl::kCoverageLinesUnit);
    glBindTexture(GL_TEXTURE_3D, coverageLines.id());
    glBindSampler(gl::kCoverageLinesUnit, 0); // a host's sampler there would filter otherwise
    glActiveTexture(GL_TEXTURE0 + gl::kCoverageProfileUnit);
    glBindTexture(GL_TEXTURE_2D, coverageProfile.id());
    glBindSampler(gl::kCoverageProfileUnit, 0);
    glActiveTexture(GL_TEXTURE0);
}

ContentMaxima RendererState::maxima() const
{
    return contentMaxima(preset, textureMax, mesh && mesh->hasLengthFactors,
                         mesh ? mesh->maxLengthFactor : 1.0);
}

} // namespace fur
