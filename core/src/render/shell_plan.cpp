#include <fur/render/prefiltered_shells.hpp>
#include <fur/render/shell_groups.hpp>
#include <fur/render/shell_model.hpp>
#include <fur/render/shell_plan.hpp>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace fur {

namespace {

// The close-up rule's default cap: 4 x authored, no more than this (each
// added shell is another pass over the fur's pixels).
constexpr int kCloseUpShellLimit = 128;

double channelMax(const Image& image, int channel, double none)
{
    if (image.empty() || channel >= image.channels)
        return none;
    double m = 0.0;
    for (std::size_t i = std::size_t(channel); i < image.pixels.size(); i += std::size_t(image.channels))
        m = std::max(m, double(image.pixels[i]));
    return m;
}

} // namespace

TextureMaxima textureMaxima(const Image& diffuse, const Image& mask, const Image& lengthMap)
{
    TextureMaxima t;
    // Sampling is clamped to the texture's own values (bilinear weights sum to 1).
    t.diffuseAlpha = channelMax(diffuse, 3, 1.0);
    t.mask = channelMax(mask, 0, 1.0);
    t.lengthMap = channelMax(lengthMap, 0, 1.0);
    t.hasLengthMap = !lengthMap.empty();
    return t;
}

ContentMaxima contentMaxima(const Preset& preset, const TextureMaxima& textures, bool meshHasLengthFactors,
                            double meshMaxLengthFactor)
{
    ContentMaxima m;
    m.diffuseAlpha = textures.diffuseAlpha;
    m.mask = textures.mask;
    if (preset.length.source == LengthSource::Vertex && meshHasLengthFactors)
        m.length = meshMaxLengthFactor;
    else if (preset.length.source == LengthSource::Texture && textures.hasLengthMap)
        m.length = textures.lengthMap;
    return m;
}

ContentMaxima contentMaxima(const Preset& preset, const Mesh& mesh, const MaterialTextures& textures)
{
    const double maxFactor = mesh.hasLengthFactors()
                                 ? *std::max_element(mesh.lengthFactors.begin(), mesh.lengthFactors.end())
                                 : 1.0;
    return contentMaxima(preset, textureMaxima(textures.diffuse, textures.alpha, textures.length),
                         mesh.hasLengthFactors(), maxFactor);
}

double furReach(const Preset& preset, double maxLengthFactor, double furScale)
{
    return maxFurReach(preset) * preset.length.scale * std::max(maxLengthFactor, 0.0) * furScale;
}

Bounds furBounds(const Preset& preset, const Bounds& meshBounds, double maxLengthFactor, double furScale)
{
    return meshBounds.grown(furReach(preset, maxLengthFactor, furScale));
}

namespace {

std::array<glm::dvec3, 8> corners(const Bounds& b)
{
    std::array<glm::dvec3, 8> c;
    for (int i = 0; i < 8; ++i)
        c[std::size_t(i)] = b.corner(i);
    return c;
}

} // namespace

bool outsideFrustum(const Bounds& worldBounds, const glm::dmat4& viewProjection)
{
    if (worldBounds.empty())
        return true;
    std::array<glm::dvec4, 8> clip;
    const auto c = corners(worldBounds);
    for (std::size_t i = 0; i < 8; ++i)
        clip[i] = viewProjection * glm::dvec4(c[i], 1.0);
    // The six planes w ± x >= 0, w ± y >= 0, w ± z >= 0 hold for anything
    // inside; homogeneous, so corners behind the eye (w < 0) need no care.
    for (int axis = 0; axis < 3; ++axis) {
        for (double sign : {1.0, -1.0}) {
            bool allOutside = true;
            for (const glm::dvec4& p : clip)
                allOutside = allOutside && p.w + sign * p[axis] < 0.0;
            if (allOutside)
                return true;
        }
    }
    return false;
}

double projectedFurDepthPixels(const Camera& camera, const Bounds& worldBounds, double furLength,
                               int viewportHeight)
{
    if (worldBounds.empty() || viewportHeight <= 0)
        return 0.0;
    // The nearest view depth of the bounds (what perspective divides by),
    // never nearer than the near plane: inside the bounds, no reduction.
    const glm::dmat4 view = camera.view();
    double depth = std::numeric_limits<double>::infinity();
    for (const glm::dvec3& c : corners(worldBounds))
        depth = std::min(depth, -(view * glm::dvec4(c, 1.0)).z);
    const glm::dvec3 nearest = glm::clamp(camera.eye, worldBounds.min, worldBounds.max);
    if (nearest == camera.eye)
        depth = camera.nearPlane;
    depth = std::max(depth, camera.nearPlane);
    const double viewHeight = 2.0 * depth * std::tan(glm::radians(camera.fovYDegrees) * 0.5);
    return furLength * viewportHeight / viewHeight;
}

int adaptiveShellCount(const LodSettings& lod, int authored, double furDepthPixels, bool grouped)
{
    const int lowest = std::clamp(lod.minShells, 1, authored);
    if (!std::isfinite(furDepthPixels))
        return authored;
    const double wanted = std::ceil(std::max(furDepthPixels, 0.0) * lod.shellsPerPixel);
    const int drawn = int(std::clamp(wanted, double(lowest), double(authored)));
    // A grouped shell still reads the textures once per authored shell: in
    // fur bench the gain of more than N / 2 grouped shells over the authored
    // N was within the timing noise or below it (docs/benchmarks.md), so
    // there the authored count is drawn. Plain (uncorrected) shells save
    // their whole cost and are not capped.
    return grouped && 2 * drawn > authored ? authored : drawn;
}

int prefilteredShellCount(const LodSettings& lod, int authored, double furDepthPixels)
{
    if (!(lod.prefilterParallax > 0.0) || !(lod.prefilterDepth > 0.0) || !std::isfinite(furDepthPixels) ||
        !(furDepthPixels <= lod.prefilterDepth))
        return 0;
    const double wanted = std::max(std::ceil(std::max(furDepthPixels, 0.0) / lod.prefilterParallax), 1.0);
    return wanted < double(authored) ? int(wanted) : 0;
}

int visibleShellCount(const Preset& preset, int drawn, const ContentMaxima& maxima)
{
    // Zero-length fur is not invisible: on an open mesh seen from behind
    // there is no base face to hide the collapsed shells.
    if (!(maxima.diffuseAlpha > 0.0) || !(maxima.mask > 0.0))
        return 0; // no shell can have alpha
    // A grouped shell shows what any shell of its group would (shell_groups.hpp).
    const ShellFrame frame = shellFrame(preset, 0.0, drawn);
    int last = -1;
    for (int i = 0; i < drawn; ++i) {
        if (!frame.grouped) {
            if (preset.ramp.sample(double(i) / drawn).a > 0.0)
                last = i;
            continue;
        }
        const int end = shellGroupBegin(i + 1, frame.authored, drawn);
        for (int j = shellGroupBegin(i, frame.authored, drawn); j < end; ++j)
            if (preset.ramp.sample(double(j) / frame.authored).a > 0.0)
                last = i;
    }
    return last + 1;
}

int closeUpShellCap(const LodSettings& lod, int authored)
{
    const int cap = lod.maxShells > 0 ? lod.maxShells : std::min(4 * authored, kCloseUpShellLimit);
    return std::clamp(cap, authored, limits::kMaxLayers);
}

int closeUpShellCount(const Preset& preset, double furDepthPixels)
{
    const int authored = std::clamp(preset.shells.layers, limits::kMinLayers, limits::kMaxLayers);
    const double perShell = preset.lod.maxPixelsPerShell;
    if (!(perShell > 0.0) || !preset.shells.opacityCorrection || !std::isfinite(furDepthPixels) ||
        !(furDepthPixels > perShell * authored))
        return authored;
    const double wanted = std::ceil(furDepthPixels / perShell);
    return int(std::min(wanted, double(closeUpShellCap(preset.lod, authored))));
}

LodChoice lodChoice(const Preset& preset, double furDepthPixels)
{
    const int authored = std::clamp(preset.shells.layers, limits::kMinLayers, limits::kMaxLayers);
    const int viewRay =
        adaptiveShellCount(preset.lod, authored, furDepthPixels, preset.shells.opacityCorrection);
    const LodSettings& lod = preset.lod;
    if (prefilterable(preset) && lod.prefilterParallax > 0.0 && lod.prefilterDepth > 0.0) {
        const int prefiltered = prefilteredShellCount(lod, authored, furDepthPixels);
        if (prefiltered > 0)
            return {prefiltered, true, prefiltered >= kStackedFromLayers};
        // Deeper fur than the prefiltered shells serve: the view-ray rule,
        // never fewer than the most prefiltered shells drawn shallower.
        const double most = std::ceil(lod.prefilterDepth / lod.prefilterParallax);
        return {std::max(viewRay, int(std::min(most, double(authored)))), false};
    }
    return {viewRay, false};
}

ShellPlan planShells(const Preset& preset, const FrameParams& params, const Bounds& meshBounds,
                     const Bounds& furredBounds, const ContentMaxima& maxima, int viewportWidth,
                     int viewportHeight)
{
    ShellPlan plan;
    const int authored = std::clamp(preset.shells.layers, limits::kMinLayers, limits::kMaxLayers);
    const auto grown = [&](const Bounds& b) {
        return furBounds(preset, b, maxima.length, params.furScale).transformed(params.model);
    };
    const double aspect = viewportHeight > 0 ? double(viewportWidth) / viewportHeight : 1.0;
    plan.culled = outsideFrustum(grown(meshBounds), params.camera.projection(aspect) * params.camera.view());
    // The fur's own: what a bare part reaches says nothing of the fur.
    const Bounds world = grown(furredBounds.empty() ? meshBounds : furredBounds);
    // Fur length in world units: the model matrix may scale.
    const glm::dmat3 linear(params.model);
    const double scale = std::max({glm::length(linear[0]), glm::length(linear[1]), glm::length(linear[2])});
    const double furLength =
        preset.shells.thickness * authored * preset.length.scale * maxima.length * params.furScale * scale;
    plan.furDepthPixels = projectedFurDepthPixels(params.camera, world, furLength, viewportHeight);
    // Wholly in front of the near plane (its nearest corner's view depth, as
    // depth is linear over the box): the eye is outside and the near plane
    // cuts nothing open.
    const glm::dmat4 view = params.camera.view();
    double nearest = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 8; ++i)
        nearest = std::min(nearest, -(view * glm::dvec4(world.corner(i), 1.0)).z);
    plan.eyeOutsideFur = !world.empty() && nearest > params.camera.nearPlane;
    const bool canPrefilter = prefilterable(preset);
    if (params.shellCount > 0) {
        plan.drawn = std::clamp(params.shellCount, 1, limits::kMaxLayers);
        plan.prefiltered = params.prefiltered && canPrefilter && plan.drawn < authored;
        plan.prefilteredStack = plan.prefiltered && params.prefilteredStack;
    } else if (preset.shells.count > 0) {
        plan.drawn = std::clamp(preset.shells.count, 1, limits::kMaxLayers);
    } else if (preset.lod.enabled) {
        const LodChoice choice = lodChoice(preset, plan.furDepthPixels);
        plan.drawn = choice.drawn;
        plan.prefiltered = choice.prefiltered;
        plan.prefilteredStack = choice.stacked;
        plan.adaptive = true;
        // Where the rule keeps every authored shell, a close-up may add more.
        if (!choice.prefiltered && choice.drawn >= authored)
            plan.drawn = closeUpShellCount(preset, plan.furDepthPixels);
    } else {
        plan.drawn = closeUpShellCount(preset, plan.furDepthPixels);
    }
    plan.added = plan.drawn > authored && params.shellCount <= 0 && preset.shells.count <= 0;
    plan.instances = plan.culled ? 0 : visibleShellCount(preset, plan.drawn, maxima);
    return plan;
}

} // namespace fur
