// The CPU reference renderer. It draws what the GPU renderer draws
// (renderer.cpp, shaders/*.vert and modules, shaders/fur.frag, gl/gpu_mesh.cpp): the
// same vertex maths, fragment maths, blending, depth test and face culling,
// in double precision. Which shells exist, where they lie and how their
// alpha is corrected it derives by its own code (reference_shells.hpp); it
// draws every shell, so the GPU renderer's trimming and frustum culling are
// checked by comparing the two rather than shared.

#include "reference/reference_backdrop.hpp"
#include "reference/reference_camera.hpp"
#include "reference/reference_colour.hpp"
#include "reference/reference_deformation.hpp"
#include "reference/reference_fins.hpp"
#include "reference/reference_fur_occluder.hpp"
#include "reference/reference_islands.hpp"
#include "reference/reference_lighting.hpp"
#include "reference/reference_occluder.hpp"
#include "reference/reference_prefiltered.hpp"
#include "reference/reference_ramp.hpp"
#include "reference/reference_raster.hpp"
#include "reference/reference_sampling.hpp"
#include "reference/reference_self_shadow.hpp"
#include "reference/reference_shells.hpp"
#include "reference/reference_strands.hpp"
#include "reference/reference_triplanar.hpp"

#include <fur/base/error.hpp>
#include <fur/material/base_colours.hpp>
#include <fur/mesh/fur_parts.hpp>
#include <fur/reference/reference_renderer.hpp>
#include <fur/render/prefiltered_shells.hpp>
#include <fur/render/shell_plan.hpp>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <numbers>
#include <optional>
#include <thread>
#include <tuple>
#include <vector>

namespace fur {

namespace {

using reference::ClipVertex;
using reference::FaceCulling;
using reference::Fragment;
using reference::ScreenTriangle;
using reference::Texture;

// How many slices parallelSlices() makes of `count` items for `threads`.
int sliceCount(std::size_t count, int threads)
{
    return int(
        std::clamp<std::size_t>(std::size_t(std::max(threads, 1)), 1, std::max<std::size_t>(count, 1)));
}

// Runs fn(slice, begin, end) over sliceCount(count, threads) contiguous
// slices of [0, count), each on its own thread (slice 0 on the calling one),
// and waits for all.
template <class Fn> void parallelSlices(std::size_t count, int threads, const Fn& fn)
{
    const int parts = sliceCount(count, threads);
    const auto begin = [&](int k) { return count * std::size_t(k) / std::size_t(parts); };
    std::vector<std::thread> workers;
    workers.reserve(std::size_t(parts - 1));
    for (int k = 1; k < parts; ++k)
        workers.emplace_back([&fn, k, b = begin(k), e = begin(k + 1)] { fn(k, b, e); });
    fn(0, begin(0), begin(1));
    for (std::thread& t : workers)
        t.join();
}

// A part's triangles appended to `out`.
void appendPart(std::vector<std::uint32_t>& out, const Mesh& mesh, const MeshPart& part)
{
    out.insert(out.end(), mesh.indices.begin() + part.firstIndex,
               mesh.indices.begin() + part.firstIndex + part.indexCount);
}

void validateParts(const Mesh& mesh, const std::vector<std::uint32_t>& bare, const char* what)
{
    for (std::size_t i = 0; i < bare.size(); ++i)
        if (bare[i] >= mesh.parts.size() || (i > 0 && bare[i] <= bare[i - 1]))
            throw Error::at("reference renderer", what,
                            "part " + std::to_string(bare[i]) +
                                " is out of range or out of order (the mesh has " +
                                std::to_string(mesh.parts.size()) + " parts)");
}

// What an RGBA8 colour attachment keeps of a value: clamped to [0,1] and,
// when quantizing, rounded to the nearest k/255.
double stored(double v, bool quantize)
{
    const double c = std::clamp(v, 0.0, 1.0);
    return quantize ? std::nearbyint(c * 255.0) / 255.0 : c;
}

// What a graded frame's shader writes into its half-float target: colour
// in [0, 65504], alpha in [0, 1].
glm::dvec4 halfFloatWritten(const glm::dvec4& c)
{
    return {std::clamp(c.r, 0.0, 65504.0), std::clamp(c.g, 0.0, 65504.0), std::clamp(c.b, 0.0, 65504.0),
            std::clamp(c.a, 0.0, 1.0)};
}

glm::dvec4 stored(const glm::dvec4& v, bool quantize)
{
    return {stored(v.r, quantize), stored(v.g, quantize), stored(v.b, quantize), stored(v.a, quantize)};
}

// Colour and depth, rows bottom-up as GL stores them.
struct Framebuffer {
    int width = 0;
    int height = 0;
    std::vector<glm::dvec4> colour;
    std::vector<double> depth;

    std::size_t index(int x, int y) const { return std::size_t(y) * std::size_t(width) + std::size_t(x); }
};

// The mesh as gpu_mesh.cpp uploads it plus the per-vertex inputs of the
// shell pass that do not depend on the shell index.
struct VertexInputs {
    std::vector<glm::dvec3> positions; // relative to the bounds centre
    std::vector<glm::dvec3> normals;
    std::vector<glm::dvec2> uvs; // tiled: uv * tiling + uvOffset
    // Tiled UV units per mesh UV unit: uvScale, or by real size the vertex's
    // island's preset units per UV unit over the tile size.
    std::vector<glm::dvec2> tiling;
    // Triplanar: each vertex's rest point in tiles and its planes' shares
    // (empty when the projection is the UVs').
    std::vector<glm::dvec3> triplanarPoints;
    std::vector<glm::dvec3> triplanarWeights;
    std::vector<double> hairLength; // length scale * vertex factor * length map
    // The motion bend per vertex (preset units), empty when it is off.
    std::vector<glm::dvec3> motionBend;
    // Groomed strands per vertex, empty when grooming is off.
    std::vector<reference::StrandShape> shapes;
    const reference::StrandShape* shape(std::size_t i) const { return shapes.empty() ? nullptr : &shapes[i]; }
};

// The wind as vertex i feels it: the frame's, with the vertex's motion bend
// added to the directional bend (both weighted by height alike).
reference::WindState vertexWind(const VertexInputs& in, std::size_t i, const reference::WindState& frameWind)
{
    if (in.motionBend.empty())
        return frameWind;
    reference::WindState w = frameWind;
    w.bend += in.motionBend[i];
    w.moving = w.moving || in.motionBend[i] != glm::dvec3(0.0);
    return w;
}

VertexInputs prepareVertices(const Preset& preset, const Mesh& mesh, const reference::PosedVertices* posed,
                             const glm::dvec3& origin, double furScale, const Texture& lengthMap,
                             bool lengthFromVertex, bool lengthFromTexture)
{
    VertexInputs in;
    const std::size_t n = mesh.vertexCount();
    in.positions.resize(n);
    in.normals.resize(n);
    in.uvs.resize(n);
    in.hairLength.resize(n);
    in.tiling.assign(n, preset.textures.uvScale);
    if (preset.textures.tilesByIsland()) {
        const std::vector<double> unitsPerUv = reference::islandUnitsPerUv(mesh);
        for (std::size_t i = 0; i < n; ++i)
            in.tiling[i] =
                glm::dvec2(unitsPerUv[i] > 0.0 ? unitsPerUv[i] / furScale / preset.textures.tileSize
                                               : 1.0); // no UV area: one place whatever the factor
    }
    const glm::dvec2 offset = preset.textures.uvOffset;
    const bool triplanar = preset.textures.triplanar();
    if (triplanar) {
        in.triplanarPoints.resize(n);
        in.triplanarWeights.resize(n);
    }
    for (std::size_t i = 0; i < n; ++i) {
        in.positions[i] = ((posed ? posed->positions[i] : glm::dvec3(mesh.positions[i])) - origin) / furScale;
        in.normals[i] = posed ? posed->normals[i] : glm::dvec3(mesh.normals[i]);
        in.uvs[i] = glm::dvec2(mesh.uvs[i]) * in.tiling[i] + offset;
        if (triplanar) {
            // The stored (rest) pose whatever the frame's, in tiles.
            in.triplanarPoints[i] =
                (glm::dvec3(mesh.positions[i]) - origin) / furScale / preset.textures.tileSize;
            in.triplanarWeights[i] =
                reference::triplanarWeights(glm::dvec3(mesh.normals[i]), preset.textures.triplanarSharpness);
        }
        double length = preset.length.scale;
        if (lengthFromVertex)
            length *= double(mesh.lengthFactors[i]);
        if (lengthFromTexture) {
            if (preset.length.mapSpace == LengthMapSpace::Mesh) {
                length *= lengthMap.sample(glm::dvec2(mesh.uvs[i])).r;
            } else if (triplanar) {
                double blended = 0.0;
                for (int k = 0; k < 3; ++k)
                    blended +=
                        in.triplanarWeights[i][k] *
                        lengthMap.sample(reference::planeCoordinates(in.triplanarPoints[i], k) + offset).r;
                length *= blended;
            } else {
                length *= lengthMap.sample(in.uvs[i]).r;
            }
        }
        in.hairLength[i] = length;
    }
    return in;
}

// Vertex i's varyings that every pass hands on as stored (its tiled UV,
// tiling and triplanar inputs) at clip position `position`, coloured `colour`.
ClipVertex clipVertex(const VertexInputs& in, std::size_t i, const glm::dvec4& position,
                      const glm::dvec4& colour)
{
    ClipVertex v{position, in.uvs[i], colour, glm::dvec2(0.0), {}};
    v.tiling = in.tiling[i];
    if (!in.triplanarPoints.empty()) {
        v.triplanarPoint = in.triplanarPoints[i];
        v.triplanarWeights = in.triplanarWeights[i];
    }
    return v;
}

// The lit varyings of a shell vertex at `point` whose strand is at layer
// coefficient h, for a set of `drawn` shells spaced `spacing` (x length) apart.
reference::LitVaryings shellLighting(const reference::LitFrame& lit, const VertexInputs& in, std::size_t i,
                                     const glm::dvec3& point, double h, double furLength, double offsetAtZero,
                                     const reference::WindState& wind, const Preset& preset)
{
    const glm::dvec3 tangent =
        reference::strandTangent(in.positions[i], in.normals[i], in.hairLength[i], furLength, offsetAtZero, h,
                                 wind, preset.wind.stiffness, in.shape(i));
    return lit.strandVaryings(point, in.normals[i], tangent, furLength, h);
}

// shells.vert: drawn shell `shell` of the set, vertex i.
ClipVertex shellVertex(const VertexInputs& in, std::size_t i, int shell, const reference::ShellSet& shells,
                       const reference::WindState& frameWind, const Preset& preset, const glm::dvec4& colour,
                       const glm::dmat4& mvp, const reference::LitFrame* lit)
{
    const reference::WindState wind = vertexWind(in, i, frameWind);
    const double length = in.hairLength[i];
    const double h = shells.layerCoefficient(shell);
    const glm::dvec3 v = reference::shellPoint(in.positions[i], in.normals[i], length,
                                               shells.offset(shell, preset.shells.thickness) * length, h,
                                               wind, preset.wind.stiffness, in.shape(i));
    ClipVertex out = clipVertex(in, i, mvp * glm::dvec4(v, 1.0), colour);
    if (lit) {
        // Shell k lies at (k + 1) x the spacing: the offset at h = 0 is one
        // spacing, and it grows by drawn spacings over h in [0, 1].
        const double spacing = shells.offset(0, preset.shells.thickness) * length;
        out.lit = shellLighting(*lit, in, i, v, h, spacing * shells.drawn, spacing, wind, preset);
    }
    return out;
}

// Authored shell j of the set (or a height between two) at vertex i:
// (j + 1) x thickness out with the coefficient j / N, as in the demo.
glm::dvec3 authoredShellPoint(const VertexInputs& in, std::size_t i, double j,
                              const reference::ShellSet& shells, const reference::WindState& wind,
                              const Preset& preset)
{
    const double length = in.hairLength[i];
    return reference::shellPoint(in.positions[i], in.normals[i], length,
                                 (j + 1.0) * preset.shells.thickness * length, j / shells.authored, wind,
                                 preset.wind.stiffness, in.shape(i));
}

// Window pixels from clip position `outer` to `inner`; zero where either is
// behind the eye.
glm::dvec2 windowSpan(const glm::dvec4& outer, const glm::dvec4& inner, const glm::dvec2& viewportHalf)
{
    if (!(outer.w > 0.0 && inner.w > 0.0))
        return glm::dvec2(0.0);
    return (glm::dvec2(inner) / inner.w - glm::dvec2(outer) / outer.w) * viewportHalf;
}

// grouped.vert: drawn shell `shell` where the
// outermost authored shell of its group lies, with the window-space span to
// the innermost one. Authored shell j lies at (j + 1) x thickness with the
// coefficient j / N, as in the demo.
ClipVertex groupedShellVertex(const VertexInputs& in, std::size_t i, int shell,
                              const reference::ShellSet& shells, const reference::WindState& frameWind,
                              const Preset& preset, const glm::dmat4& mvp, const glm::dvec2& viewportHalf,
                              const reference::LitFrame* lit)
{
    const reference::WindState wind = vertexWind(in, i, frameWind);
    const auto [first, last] = shells.groups[std::size_t(shell)];
    const glm::dvec3 outer = authoredShellPoint(in, i, last, shells, wind, preset);
    ClipVertex v = clipVertex(in, i, mvp * glm::dvec4(outer, 1.0), glm::dvec4(1.0));
    v.span =
        windowSpan(v.position, mvp * glm::dvec4(authoredShellPoint(in, i, first, shells, wind, preset), 1.0),
                   viewportHalf);
    if (lit) {
        // Lit once, where the outermost shell of the group lies.
        const double n = shells.authored;
        const double spacing = preset.shells.thickness * in.hairLength[i];
        v.lit = shellLighting(*lit, in, i, outer, last / n, spacing * n, spacing, wind, preset);
    }
    return v;
}

// prefiltered.vert: the drawn shell standing for authored
// shells [first, last] (a group, or with FUR_PREFILTERED_STACK the whole
// fur) at their mean height, the authored shells' (j + 1) x thickness and
// j / N averaged, with the window span from the outermost to the innermost.
ClipVertex prefilteredShellVertex(const VertexInputs& in, std::size_t i, std::pair<int, int> authoredShells,
                                  const reference::ShellSet& shells, const reference::WindState& frameWind,
                                  const Preset& preset, const glm::dmat4& mvp, const glm::dvec2& viewportHalf)
{
    const reference::WindState wind = vertexWind(in, i, frameWind);
    const auto [first, last] = authoredShells;
    const auto clipAt = [&](double j) {
        return mvp * glm::dvec4(authoredShellPoint(in, i, j, shells, wind, preset), 1.0);
    };
    ClipVertex v = clipVertex(in, i, clipAt(0.5 * (first + last)), glm::dvec4(1.0));
    // The group's spread on screen, outermost to innermost.
    v.span = windowSpan(clipAt(last), clipAt(first), viewportHalf);
    return v;
}

// The fragment stage plus the per-sample operations after it (depth test,
// blending, the RGBA8 store) for one pass.
struct PassState {
    const Texture* diffuse = nullptr;
    const Texture* alpha = nullptr;         // shell pass only
    bool shell = false;                     // mask, opacity correction, blending
    const StrandSettings* strand = nullptr; // shaped strands (docs/strand-shape.md), else the mask's red
    bool opacityCorrected = false;
    double opacityExponent = 1.0;
    // Fewer shells than authored: the ramp at each authored shell's height
    // j / N and the drawn shell's group of them, [groupFirst, groupLast].
    const std::vector<glm::dvec4>* authoredColours = nullptr;
    int groupFirst = 0;
    int groupLast = 0;
    // ... prefiltered: the drawn shell's layer (premultiplied) instead.
    const reference::MipmappedTexture* prefilteredLayer = nullptr;
    // ... or every layer, read by one drawn shell along the view ray, with
    // the groups they composite.
    const std::vector<reference::MipmappedTexture>* prefilteredStack = nullptr;
    const std::vector<std::pair<int, int>>* groups = nullptr;
    bool prefilterFootprint = false; // the preset's mipmaps on
    bool quantize = true;
    // A graded lit frame (Stage::graded): a half-float target's blending,
    // nothing clamped or rounded until the resolve.
    bool unclamped = false;
    // Lit presets: the stage and shading for this frame, the drawn shell's
    // layer coefficient (0 for the base mesh).
    const reference::LitFrame* lit = nullptr;
    double height = 0.0;
    const ColourRamp* ramp = nullptr; // the shells' alpha by height: the light through the fur's coverage
    // A part without fur: its material's colour (`diffuse`, at the mesh's
    // UV) times the stage's Lambert and ambient, no occlusion.
    bool bare = false;
    // `diffuse` is a material's colour, read at the mesh's own UV: the
    // fragment's tiled UV with the preset's tiling undone.
    bool meshColour = false;
    glm::dvec2 uvOffset{0.0}; // the tiling: (uv - uvOffset) / the fragment's tiling
    // The tiled slots on the rest pose's axis planes: the colour made on
    // each and blended (triplanarColour).
    bool triplanar = false;
    // The fin pass (FinSettings): depth tested, not written; the alpha the
    // strands beside the edge seen from the side, times strength and fade.
    bool fin = false;
    double finStrength = 0.0;
};

// The diffuse at tiled UV `uv`; a mesh's colour at the mesh's own UV: the
// tiled one with the tiling undone, under triplanar the fragment's own
// (a plane's UV says nothing of the mesh's).
glm::dvec4 diffuseAt(const PassState& pass, const Fragment& f, const glm::dvec2& uv)
{
    if (!pass.meshColour)
        return pass.diffuse->sample(uv);
    return pass.diffuse->sample(((pass.triplanar ? f.meshColourUv : uv) - pass.uvOffset) / f.tiling);
}

// The secondary lobe's mask at a fragment (docs/shading.md).
double secondaryMask(const PassState& pass, const glm::dvec2& uv)
{
    switch (pass.lit->shading.secondaryMask) {
    case SpecularMask::None:
        return 1.0;
    case SpecularMask::Strand:
        return pass.alpha->sample(uv).r;
    case SpecularMask::Noise:
        return reference::noiseMask(uv, pass.lit->shading.maskScale, pass.lit->shading.maskSeed);
    }
    return 1.0;
}

// Per light, the share that reaches a lit shell fragment through the fur
// above it (docs/shading.md, "Light through the fur"), through the shells'
// own coverage: the strand (shaped or the mask's red) times the ramp's
// alpha; empty without self-shadowing.
std::optional<glm::dvec4> shellShade(const PassState& pass, const Fragment& f)
{
    if (!pass.lit)
        return std::nullopt;
    std::optional<glm::dvec4> shade;
    if (pass.lit->occluder) // the body's and the fur's shadow, at the strand's own point
        shade = pass.lit->castShadow(f.lit);
    if (!pass.lit->shading.selfShadowed() || pass.fin)
        return shade;
    const reference::Coverage coverage = [&](const glm::dvec2& uv, double h) {
        const double strand = pass.strand ? reference::shapedStrand(*pass.strand, *pass.alpha, uv, h, 0.0)
                                          : pass.alpha->sample(uv).r;
        return strand * reference::rampColour(*pass.ramp, h).a;
    };
    const glm::dvec4 through = reference::lightThroughFur(*pass.lit, f.lit, f.uv, f.uvPerWorld, coverage);
    return shade ? *shade * through : through;
}

// A lit surface's colour (the base's, a bare part's): its Lambert less
// what the body's shadow holds back of each light, plus the ambient.
glm::dvec3 surfaceLight(const reference::LitFrame& lit, const reference::LitVaryings& v)
{
    glm::dvec3 light = v.diffuse;
    if (!lit.occluder)
        return light;
    const glm::dvec4 shade = lit.castShadow(v);
    for (std::size_t i = 0; i < lit.lights.size() && i < 4; ++i)
        light -= lit.lights[i].radiance * (v.lightDiffuse[int(i)] * (1.0 - shade[int(i)]));
    return light;
}

// What the lights give a lit shell fragment, its light through the fur included.
reference::StrandLight shellLight(const PassState& pass, const Fragment& f)
{
    const std::optional<glm::dvec4> shade = shellShade(pass, f);
    return reference::lightStrand(*pass.lit, f.lit, secondaryMask(pass, f.uv), shade ? &*shade : nullptr);
}

// fur.frag's shellGroup(): the group's shells composited inner first, each
// read where the view ray meets it, as straight colour and alpha.
glm::dvec4 shellGroup(const PassState& pass, const Fragment& f)
{
    // The span runs from the outermost shell (this fragment) to the
    // innermost one; shell j is (last - j) steps of it inward.
    glm::dvec2 step(0.0);
    if (pass.groupLast > pass.groupFirst)
        step = (f.uvDx * f.span.x + f.uvDy * f.span.y) / double(pass.groupLast - pass.groupFirst);
    glm::dvec3 premultiplied(0.0);
    double alpha = 0.0;
    reference::StrandLight light;
    if (pass.lit)
        light = shellLight(pass, f);
    const double authored = double(pass.authoredColours->size());
    const double footprint =
        pass.strand ? reference::strandFootprint(*pass.strand, *pass.alpha, f.uvDx, f.uvDy) : 0.0;
    for (int j = pass.groupFirst; j <= pass.groupLast; ++j) {
        const glm::dvec2 uv = f.uv - step * double(pass.groupLast - j);
        glm::dvec4 c = diffuseAt(pass, f, uv) * (*pass.authoredColours)[std::size_t(j)];
        if (pass.lit)
            c = glm::dvec4(reference::litStrand(glm::dvec3(c), light,
                                                reference::occlusionAt(pass.lit->shading, j / authored)),
                           c.a);
        const double strand =
            pass.strand ? reference::shapedStrand(*pass.strand, *pass.alpha, uv, j / authored, footprint)
                        : pass.alpha->sample(uv).r;
        const double a = std::clamp(c.a * strand, 0.0, 1.0);
        premultiplied = glm::clamp(glm::dvec3(c), 0.0, 1.0) * a + premultiplied * (1.0 - a);
        alpha = a + alpha * (1.0 - a);
    }
    return {alpha > 0.0 ? premultiplied / alpha : glm::dvec3(0.0), alpha};
}

// A prefiltered layer read filtered over `spread` texels (the group's
// parallax, times kPrefilterSpanFilter), and with mipmaps never finer than
// the pixel's footprint; premultiplied.
glm::dvec4 prefilteredRead(const PassState& pass, const reference::MipmappedTexture& t, const Fragment& f,
                           const glm::dvec2& uv, double spread)
{
    const glm::dvec2 size(t.level(0).width(), t.level(0).height());
    const double footprint =
        pass.prefilterFootprint ? std::max(glm::length(f.uvDx * size), glm::length(f.uvDy * size)) : 0.0;
    const double width = std::max(spread, footprint);
    return t.sample(uv, width > 0.0 ? std::log2(width) : -1.0);
}

// Every layer composited inner first from the one drawn shell at the fur's
// mean height: layer k shows the texel where the view ray meets its own
// mean height, that many authored steps along the span (the whole fur's,
// N - 1 steps), filtered over its group's own spread. Premultiplied.
glm::dvec4 prefilteredStack(const PassState& pass, const Fragment& f)
{
    const std::vector<std::pair<int, int>>& groups = *pass.groups;
    const double authored = double(groups.back().second + 1);
    const glm::dvec2 step = (f.uvDx * f.span.x + f.uvDy * f.span.y) / std::max(authored - 1.0, 1.0);
    const double middle = 0.5 * (authored - 1.0);
    glm::dvec4 premultiplied(0.0);
    for (std::size_t k = 0; k < groups.size(); ++k) {
        const reference::MipmappedTexture& t = (*pass.prefilteredStack)[k];
        const glm::dvec2 size(t.level(0).width(), t.level(0).height());
        const auto [first, last] = groups[k];
        const glm::dvec2 uv = f.uv - step * (middle - 0.5 * (first + last));
        const double spread = glm::length(step * size) * double(last - first) * kPrefilterSpanFilter;
        const glm::dvec4 layer = prefilteredRead(pass, t, f, uv, spread);
        premultiplied = layer + premultiplied * (1.0 - layer.a);
    }
    return premultiplied;
}

// What a fragment of the pass shows at its (tiled) UV before blending, as
// fur.frag's furColour(): a shell's before the opacity correction; a fin's
// alpha 0 under the cutoff.
glm::dvec4 fragmentColour(const PassState& pass, const Fragment& f)
{
    if (pass.fin) {
        glm::dvec4 c = diffuseAt(pass, f, f.uv) * f.colour;
        c.a *= pass.finStrength * f.fin.y;
        c.a = c.a < reference::kFinCutoff
                  ? 0.0
                  : c.a * reference::finSideView(pass.strand, *pass.alpha, f.uv, f.uvDx, f.uvDy, f.fin.x);
        if (pass.lit)
            c = glm::dvec4(reference::litStrand(glm::dvec3(c), shellLight(pass, f), f.fin.z), c.a);
        return c;
    }
    if (pass.bare) {
        const glm::dvec4 c = diffuseAt(pass, f, f.uv);
        return glm::dvec4(glm::dvec3(c) * surfaceLight(*pass.lit, f.lit), c.a);
    }
    if (!pass.shell) {
        glm::dvec4 c = diffuseAt(pass, f, f.uv) * f.colour;
        if (pass.lit)
            c = glm::dvec4(glm::dvec3(c) * surfaceLight(*pass.lit, f.lit) *
                               reference::occlusionAt(pass.lit->shading, 0.0),
                           c.a);
        return c;
    }
    if (pass.prefilteredLayer || pass.prefilteredStack) {
        glm::dvec4 layer;
        if (pass.prefilteredStack) {
            layer = prefilteredStack(pass, f);
        } else {
            // Filtered over the group's spread in the layer's texels.
            const reference::MipmappedTexture& t = *pass.prefilteredLayer;
            const glm::dvec2 size(t.level(0).width(), t.level(0).height());
            layer = prefilteredRead(pass, t, f, f.uv,
                                    glm::length((f.uvDx * f.span.x + f.uvDy * f.span.y) * size) *
                                        kPrefilterSpanFilter);
        }
        return {layer.a > 0.0 ? glm::dvec3(layer) / layer.a : glm::dvec3(0.0), layer.a};
    }
    if (pass.authoredColours)
        return shellGroup(pass, f);
    glm::dvec4 c = diffuseAt(pass, f, f.uv) * f.colour;
    c.a *=
        pass.strand
            ? reference::shapedStrand(*pass.strand, *pass.alpha, f.uv, pass.height,
                                      reference::strandFootprint(*pass.strand, *pass.alpha, f.uvDx, f.uvDy))
            : pass.alpha->sample(f.uv).r;
    if (pass.lit) {
        const reference::StrandLight light = shellLight(pass, f);
        c = glm::dvec4(reference::litStrand(glm::dvec3(c), light,
                                            reference::occlusionAt(pass.lit->shading, pass.height)),
                       c.a);
    }
    return c;
}

// Under triplanar: the colour made on each axis plane that has a share
// here (the fragment with that plane's UV and UV derivatives, two of the
// point's components) and blended by the shares, premultiplied, each
// clamped as the blend clamps it (docs/meshes.md, "Triplanar projection").
glm::dvec4 triplanarColour(const PassState& pass, const Fragment& f)
{
    glm::dvec4 sum(0.0);
    for (int k = 0; k < 3; ++k) {
        const double w = f.triplanarWeights[k];
        if (!(w > 0.0))
            continue;
        Fragment plane = f;
        plane.uv = reference::planeCoordinates(f.triplanarPoint, k) + pass.uvOffset;
        plane.uvDx = reference::planeCoordinates(f.pointDx, k);
        plane.uvDy = reference::planeCoordinates(f.pointDy, k);
        plane.meshColourUv = f.uv;
        const glm::dvec4 c = fragmentColour(pass, plane);
        const double a = w * std::clamp(c.a, 0.0, 1.0);
        sum += glm::dvec4(glm::clamp(glm::dvec3(c), 0.0, 1.0) * a, a);
    }
    return {sum.a > 0.0 ? glm::dvec3(sum) / sum.a : glm::dvec3(0.0), sum.a};
}

void shadeFragment(const PassState& pass, const Fragment& f, Framebuffer& fb)
{
    // Depth clipping: GL clips at the far plane (and the near one, done
    // geometrically); dropping samples outside [0,1] covers the same pixels.
    if (!(f.depth >= 0.0 && f.depth <= 1.0))
        return;
    const std::size_t at = fb.index(f.x, f.y);
    if (!(f.depth < fb.depth[at])) // GL_LESS
        return;
    if (!pass.fin)
        fb.depth[at] = f.depth; // depth write is on in the other passes, whatever the alpha
    glm::dvec4 c = pass.triplanar ? triplanarColour(pass, f) : fragmentColour(pass, f);
    if (!pass.fin && (!pass.shell || pass.bare)) {
        fb.colour[at] = pass.unclamped ? halfFloatWritten(c) : stored(c, pass.quantize); // blending off
        return;
    }
    if (pass.opacityCorrected) { // M > N plain shells (never with groups or layers)
        const double a = std::clamp(c.a, 0.0, 1.0);
        c.a = 1.0 - std::pow(1.0 - a, pass.opacityExponent);
    }
    // glBlendFuncSeparate(SRC_ALPHA, ONE_MINUS_SRC_ALPHA, ZERO, ONE) on a
    // fixed-point target: source and factors are clamped first, the
    // destination alpha is kept. (A fin's alpha 0 leaves the target as it was.)
    const double sa = std::clamp(c.a, 0.0, 1.0);
    glm::dvec4& dst = fb.colour[at];
    for (int k = 0; k < 3; ++k)
        dst[k] = pass.unclamped
                     ? halfFloatWritten(c)[k] * sa + dst[k] * (1.0 - sa)
                     : stored(std::clamp(c[k], 0.0, 1.0) * sa + dst[k] * (1.0 - sa), pass.quantize);
}

// One draw call: triangles set up in parallel slices (kept in index order),
// then rasterized in horizontal bands, each band walking every triangle in
// draw order, so the order of writes to any one pixel is the GL order and
// the image does not depend on the thread count.
void drawTriangles(const std::vector<ClipVertex>& vertices, const std::vector<std::uint32_t>& indices,
                   const FaceCulling& culling, const PassState& pass, Framebuffer& fb, int threads)
{
    const std::size_t triangleCount = indices.size() / 3;
    std::vector<std::vector<ScreenTriangle>> slices(std::size_t(sliceCount(triangleCount, threads)));
    parallelSlices(triangleCount, threads, [&](int slice, std::size_t begin, std::size_t end) {
        std::vector<ScreenTriangle>& out = slices[std::size_t(slice)];
        for (std::size_t t = begin; t < end; ++t)
            reference::setupTriangle(vertices[indices[3 * t]], vertices[indices[3 * t + 1]],
                                     vertices[indices[3 * t + 2]], fb.width, fb.height, culling, out);
    });
    parallelSlices(std::size_t(fb.height), threads, [&](int, std::size_t rowBegin, std::size_t rowEnd) {
        for (const std::vector<ScreenTriangle>& slice : slices)
            for (const ScreenTriangle& t : slice)
                reference::rasterize(t, int(rowBegin), int(rowEnd),
                                     [&](const Fragment& f) { shadeFragment(pass, f, fb); });
    });
}

Image toImage(const Framebuffer& fb)
{
    Image image(fb.width, fb.height, 4);
    for (int y = 0; y < fb.height; ++y) {
        const int glRow = fb.height - 1 - y; // GL's rows are bottom-up
        for (int x = 0; x < fb.width; ++x)
            for (int c = 0; c < 4; ++c)
                image.at(x, y, c) = float(fb.colour[fb.index(x, glRow)][c]);
    }
    return image;
}

} // namespace

FrameParams referenceViewFrame(const ReferenceView& view, int shellCount)
{
    FrameParams f;
    f.camera = demoCamera();
    f.camera.eye *= view.distance;
    f.model = turntable(view.yaw);
    f.timeSeconds = view.time;
    f.shellCount = shellCount;
    return f;
}

Image renderReference(const Preset& preset, const Mesh& mesh, const MaterialTextures& textures,
                      const FrameParams& params, int width, int height, const ReferenceOptions& options)
{
    if (width <= 0 || height <= 0)
        return Image{};
    validateMesh(mesh, "reference renderer mesh");
    const int threads =
        options.threads > 0 ? options.threads : int(std::max(1u, std::thread::hardware_concurrency()));

    Framebuffer fb;
    fb.width = width;
    fb.height = height;
    const std::size_t pixels = std::size_t(width) * std::size_t(height);

    // A lit preset is lit in linear light (docs/shading.md): its colour
    // textures, ramp, lights and ambient decoded from sRGB where they enter,
    // the frame blended unrounded and encoded at the end.
    const bool linearLight = preset.shading.lit();
    const Texture diffuse(textures.diffuse,
                          linearLight && preset.textures.diffuse.colourSpace == ColourSpace::Srgb);
    const Texture alpha(textures.alpha);
    const Texture lengthMap(textures.length);
    validatePose(mesh, params.pose, "reference renderer");
    // The pose moves the vertices, by the reference's own skinning; the
    // origin stays the stored mesh's centre, as the GPU's upload keeps it.
    const bool posed = !params.pose.empty() && mesh.deformation.any();
    // Tangent frames: the mesh's, or made from its UVs (the rule all share).
    const std::vector<glm::vec4> tangents =
        preset.groom.on() ? tangentFrames(mesh) : std::vector<glm::vec4>{};
    std::optional<reference::PosedVertices> posedVertices;
    if (posed)
        posedVertices = reference::poseVertices(mesh, params.pose, preset.groom.on() ? &tangents : nullptr);
    const Bounds storedBounds = mesh.bounds();
    const Bounds meshBounds = posed ? DeformationBounds(mesh).at(params.pose) : storedBounds;
    // The furred parts' (neither bare nor hidden) for the fur's depth on screen.
    std::vector<std::uint32_t> withoutFur;
    std::set_union(params.bareParts.begin(), params.bareParts.end(), params.hiddenParts.begin(),
                   params.hiddenParts.end(), std::back_inserter(withoutFur));
    const Bounds furredMeshBounds =
        posed ? furredBounds(mesh, withoutFur, params.pose) : furredBounds(mesh, withoutFur);
    // The shell count: an override, the authored count, or the LOD rule's
    // (a sampling policy the renderer and the reference share; its rule is
    // tested against hand-worked counts in shell_plan_test.cpp).
    // The override, else the preset's own drawn count, else the authored one
    // (or the LOD rule's).
    int drawn = params.shellCount > 0     ? params.shellCount
                : preset.shells.count > 0 ? preset.shells.count
                                          : preset.shells.layers;
    // Whether the groups are prefiltered is the same policy's choice
    // (fur/render/prefiltered_shells.hpp); the layers are the reference's own.
    // So are a close-up's added shells, which blend unrounded as the GPU
    // blends them in half float.
    bool prefiltered = false, stacked = false, added = false;
    if ((params.shellCount <= 0 && preset.shells.count <= 0) ||
        (params.shellCount > 0 && params.prefiltered)) {
        const ShellPlan plan = planShells(preset, params, meshBounds, furredMeshBounds,
                                          contentMaxima(preset, mesh, textures), width, height);
        drawn = plan.drawn;
        prefiltered = plan.prefiltered;
        stacked = plan.prefilteredStack;
        added = plan.added;
    }
    // A lit frame's exposure and tone curve (docs/shading.md), as the GPU
    // applies them: blended unclamped, graded at the end (finished), then
    // encoded. Cleared to the inverse of all that of the background.
    const bool graded = params.clear && linearLight && params.stage.graded();
    const bool quantize = options.quantizeFramebuffer && !added && !linearLight;
    // Without a clear the GPU keeps what the target held; a fresh reference
    // target holds transparent black at the far depth.
    glm::dvec4 cleared = params.clear ? stored(params.background, quantize) : glm::dvec4(0.0);
    const double exposureScale = graded ? std::exp2(params.stage.exposure) : 1.0;
    const ToneMapping curve = graded ? params.stage.toneMapping : ToneMapping::None;
    if (linearLight && params.clear)
        for (int c = 0; c < 3; ++c)
            cleared[c] =
                toneMappedInverse(reference::decodedSrgb(params.background[c]), curve) / exposureScale;
    fb.colour.assign(pixels, cleared);
    // The environment behind the lit fur, over the clear, at pixel centres;
    // graded frames keep it above 1 as their half-float target does.
    if (const Image* backdrop = params.stage.backdropImage();
        params.clear && preset.shading.lit() && backdrop) {
        const reference::BackdropView view(*backdrop, params.stage.ambient.rotationDegrees,
                                           params.stage.ambient.intensity, params.camera, stageFrame(mesh.up),
                                           double(width) / double(height));
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x) {
                const glm::dvec2 ndc{(x + 0.5) / width * 2.0 - 1.0, (y + 0.5) / height * 2.0 - 1.0};
                const glm::dvec4 c(view.radiance(ndc), 1.0);
                fb.colour[fb.index(x, y)] = graded ? halfFloatWritten(c) : stored(c, quantize);
            }
    }
    // The frame as the caller's target receives it.
    const auto finished = [&] {
        if (linearLight)
            for (glm::dvec4& c : fb.colour)
                for (int k = 0; k < 3; ++k)
                    c[k] = stored(reference::encodedSrgb(toneMapped(c[k] * exposureScale, curve)),
                                  options.quantizeFramebuffer);
        return toImage(fb);
    };
    fb.depth.assign(pixels, 1.0);
    const reference::ShellSet shells = reference::shellSet(preset, drawn);
    prefiltered = prefiltered && shells.alpha == reference::ShellAlpha::Groups;
    stacked = stacked && prefiltered;
    const reference::WindState wind = reference::windAt(preset.wind, params.timeSeconds);
    const bool lengthFromVertex = preset.length.source == LengthSource::Vertex && mesh.hasLengthFactors();
    const bool lengthFromTexture = preset.length.source == LengthSource::Texture && !textures.length.empty();

    const glm::dvec3 origin = storedBounds.empty() ? glm::dvec3(0.0) : storedBounds.centre();
    // In preset units: the mesh scaled by 1 / furScale, the model matrix
    // scaling back (fur/render/fur_scale.hpp).
    const double furScale = params.furScale;
    if (!(furScale > 0.0 && std::isfinite(furScale)))
        throw Error::at("reference renderer", "fur scale",
                        std::to_string(furScale) + " is not a finite value > 0");
    const glm::dmat4 model = params.model * glm::translate(glm::dmat4(1.0), origin) *
                             glm::scale(glm::dmat4(1.0), glm::dvec3(furScale));
    const glm::dmat4 mvp = reference::projectionMatrix(params.camera, double(width) / double(height)) *
                           reference::viewMatrix(params.camera) * model;
    const bool mirrored = glm::determinant(glm::dmat3(params.model)) < 0.0;
    VertexInputs in = prepareVertices(preset, mesh, posedVertices ? &*posedVertices : nullptr, origin,
                                      furScale, lengthMap, lengthFromVertex, lengthFromTexture);
    // Grooming: each vertex's strand from its posed frame, the direction
    // map at its mesh UV (no bend without a map) and gravity, a world
    // direction (the mesh's down by default) taken into the mesh's space.
    if (preset.groom.on())
        in.shapes =
            reference::strandShapes(preset, mesh, textures.direction, model, in.normals, tangents,
                                    posedVertices ? &posedVertices->tangents : nullptr, in.hairLength);
    // The motion bend, by the reference's own skinning of the past pose:
    // -strength x the displacement over the interval / the interval, in
    // preset units, at most maxBend long.
    const bool motion = posed && preset.motion.on() && !params.pastPose.empty() &&
                        params.pastPose.palette.size() == params.pose.palette.size() &&
                        params.pastPose.morphWeights.size() == params.pose.morphWeights.size();
    if (motion) {
        const reference::PosedVertices past = reference::poseVertices(mesh, params.pastPose);
        in.motionBend.resize(in.positions.size());
        for (std::size_t i = 0; i < in.positions.size(); ++i) {
            const glm::dvec3 displacement = (posedVertices->positions[i] - past.positions[i]) / furScale;
            glm::dvec3 bend = -preset.motion.strength / kMotionSampleSeconds * displacement;
            const double length = glm::length(bend);
            if (length > preset.motion.maxBend)
                bend *= preset.motion.maxBend / length;
            in.motionBend[i] = bend;
        }
    }
    const std::size_t vertexCount = in.positions.size();
    std::vector<ClipVertex> clip(vertexCount);

    PassState pass;
    pass.diffuse = &diffuse;
    pass.alpha = &alpha;
    if (preset.strand.shaped())
        pass.strand = &preset.strand;
    pass.quantize = quantize;
    pass.unclamped = graded;
    std::optional<reference::LitFrame> lit;
    if (preset.shading.lit())
        lit = reference::litFrame(params.stage, preset.shading, params.camera, model, stageFrame(mesh.up),
                                  true);
    pass.lit = lit ? &*lit : nullptr;
    const ColourRamp ramp = linearLight ? reference::decodedRamp(preset.ramp) : preset.ramp;
    pass.ramp = &ramp;

    // Base mesh: diffuse * ramp(0) (lit: by Lambert), blending off, back faces culled.
    const glm::dvec4 baseColour = reference::rampColour(ramp, 0.0);
    for (std::size_t i = 0; i < vertexCount; ++i) {
        clip[i] = clipVertex(in, i, mvp * glm::dvec4(in.positions[i], 1.0), baseColour);
        if (lit) {
            clip[i].lit = lit->baseVaryings(in.positions[i], in.normals[i]);
            // The furred base's coat: the fur's full length at the preset's
            // length (as the GPU's base pass, which reads no length factors).
            clip[i].lit.coatAbove = preset.shells.thickness * shells.authored * preset.length.scale *
                                    glm::length(glm::dmat3(model) * glm::normalize(in.normals[i]));
        }
    }
    // Each material's colour: MaterialTextures::baseColours, the factor
    // alone past their end, white for glTF's default material. In linear
    // light a colour from a texture is decoded (glTF's base colour textures
    // are sRGB); a factor alone is linear already (glTF's rule).
    std::vector<Texture> materialColours;
    for (std::size_t m = 0; m < mesh.materials.size(); ++m)
        materialColours.emplace_back(
            m < textures.baseColours.size() ? textures.baseColours[m] : baseColourTexel(mesh.materials[m]),
            linearLight && m < textures.baseColours.size() && mesh.materials[m].baseColourImage >= 0);
    const Texture white{Image{}};
    const auto colourOf = [&](int material) {
        return material < 0 ? &white : &materialColours[std::size_t(material)];
    };
    // Fur only on the parts not listed bare, in the file's order. With a
    // diffuse slot of source "mesh" it is drawn in runs of one material,
    // each run complete (base, then every shell) before the next, with that
    // material's colour; otherwise as one run with the preset's diffuse.
    // Hidden parts are not drawn at all.
    validateParts(mesh, params.bareParts, "bare parts");
    validateParts(mesh, params.hiddenParts, "hidden parts");
    const auto listed = [](const std::vector<std::uint32_t>& parts, std::size_t p) {
        return std::binary_search(parts.begin(), parts.end(), std::uint32_t(p));
    };
    struct Run {
        int material = -1;
        std::vector<std::uint32_t> indices;
    };
    std::vector<Run> runs;
    const auto addTriangles = [&](int material, std::size_t first, std::size_t count) {
        if (runs.empty() || runs.back().material != material)
            runs.push_back({material, {}});
        runs.back().indices.insert(runs.back().indices.end(), mesh.indices.begin() + std::ptrdiff_t(first),
                                   mesh.indices.begin() + std::ptrdiff_t(first + count));
    };
    const bool meshColour = preset.textures.diffuse.kind == TextureSlot::Kind::Mesh;
    if (params.bareParts.empty() && params.hiddenParts.empty()) {
        std::vector<int> materialOf(mesh.triangleCount(), -1);
        for (const MeshPart& part : mesh.parts)
            std::fill_n(materialOf.begin() + part.firstIndex / 3, part.indexCount / 3, part.material);
        for (std::size_t t = 0; t < materialOf.size(); ++t)
            addTriangles(meshColour ? materialOf[t] : -1, t * 3, 3);
    } else {
        for (std::size_t p = 0; p < mesh.parts.size(); ++p)
            if (!listed(params.bareParts, p) && !listed(params.hiddenParts, p))
                addTriangles(meshColour ? mesh.parts[p].material : -1, mesh.parts[p].firstIndex,
                             mesh.parts[p].indexCount);
    }
    // The body's shadows: every shown triangle, posed, in the frame's world
    // from the mesh origin (the lit varyings' points), for a lit preset.
    std::optional<reference::MeshOccluder> occluder;
    if (lit && params.stage.anyShadows()) {
        std::vector<reference::MeshOccluder::Triangle> triangles;
        const glm::dmat3 linear(model);
        const auto add = [&](const std::vector<std::uint32_t>& indices) {
            for (std::size_t t = 0; t + 2 < indices.size(); t += 3)
                triangles.push_back({linear * in.positions[indices[t]], linear * in.positions[indices[t + 1]],
                                     linear * in.positions[indices[t + 2]]});
        };
        for (const Run& run : runs)
            add(run.indices);
        for (const std::uint32_t p : params.bareParts)
            if (!listed(params.hiddenParts, p)) {
                std::vector<std::uint32_t> part;
                appendPart(part, mesh, mesh.parts[p]);
                add(part);
            }
        occluder.emplace(std::move(triangles));
        lit->occluder = &*occluder;
    }
    // The fur's shadow: every drawn shell of every run, placed as the shell
    // pass places it (plain shells at their layer coefficients, whatever the
    // frame draws them with), in the same world. Clear fur (density 0)
    // casts nothing: exp(0) = 1 whatever a ray meets, so no ray is traced.
    std::optional<reference::FurOccluder> furOccluder;
    if (lit && params.stage.anyShadows() && preset.shading.selfShadowDensity > 0.0) {
        const glm::dmat3 linear(model);
        const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(linear));
        std::vector<reference::FurOccluder::Vertex> vertices;
        std::vector<std::uint32_t> triangles;
        std::vector<double> heights;
        for (int k = 0; k < shells.drawn; ++k) {
            const double h = shells.layerCoefficient(k);
            const auto first = std::uint32_t(vertices.size());
            for (std::size_t i = 0; i < vertexCount; ++i) {
                const double length = in.hairLength[i];
                const glm::dvec3 v =
                    reference::shellPoint(in.positions[i], in.normals[i], length,
                                          shells.offset(k, preset.shells.thickness) * length, h,
                                          vertexWind(in, i, wind), preset.wind.stiffness, in.shape(i));
                reference::FurOccluder::Vertex out;
                out.position = linear * v;
                out.normal = glm::normalize(normalMatrix * in.normals[i]);
                out.uv = in.uvs[i];
                if (!in.triplanarPoints.empty()) {
                    out.triplanarPoint = in.triplanarPoints[i];
                    out.triplanarWeights = in.triplanarWeights[i];
                }
                vertices.push_back(out);
            }
            for (const Run& run : runs) {
                for (const std::uint32_t index : run.indices)
                    triangles.push_back(first + index);
                heights.insert(heights.end(), run.indices.size() / 3, h);
            }
        }
        const reference::FurOccluder::Coverage coverage = [&](const glm::dvec2& uv, double h) {
            const double strand = preset.strand.shaped()
                                      ? reference::shapedStrand(preset.strand, alpha, uv, h, 0.0)
                                      : alpha.sample(uv).r;
            return strand * reference::rampColour(ramp, h).a;
        };
        furOccluder.emplace(std::move(vertices), triangles, std::move(heights), shells.drawn, coverage,
                            preset.textures.triplanar(), preset.textures.uvOffset);
        lit->furOccluder = &*furOccluder;
    }
    pass.meshColour = meshColour;
    pass.uvOffset = preset.textures.uvOffset;
    pass.triplanar = preset.textures.triplanar();
    for (const Run& run : runs) {
        pass.diffuse = meshColour ? colourOf(run.material) : &diffuse;
        drawTriangles(clip, run.indices, FaceCulling{true, mirrored}, pass, fb, threads);
    }
    if (!params.bareParts.empty()) {
        ShadingSettings matte;
        matte.occlusion = 0.0;
        matte.selfShadowDensity = preset.shading.selfShadowDensity; // the fur's, as it casts on them
        reference::LitFrame stageLight =
            reference::litFrame(params.stage, matte, params.camera, model, stageFrame(mesh.up), linearLight);
        stageLight.occluder = lit ? lit->occluder : nullptr; // shadows fall on lit presets' frames
        stageLight.furOccluder = lit ? lit->furOccluder : nullptr;
        PassState barePass = pass;
        barePass.lit = &stageLight;
        barePass.bare = true;
        barePass.triplanar = false; // nothing of its colour is tiled
        barePass.meshColour = true;
        std::vector<ClipVertex> bareClip = clip;
        for (const std::uint32_t p : params.bareParts) {
            if (listed(params.hiddenParts, p))
                continue;
            const MeshPart& part = mesh.parts[p];
            barePass.diffuse = colourOf(part.material);
            std::vector<std::uint32_t> triangles;
            appendPart(triangles, mesh, part);
            for (const std::uint32_t v : triangles)
                bareClip[v].lit = stageLight.baseVaryings(in.positions[v], in.normals[v]);
            drawTriangles(bareClip, triangles, FaceCulling{true, mirrored}, barePass, fb, threads);
        }
    }

    // Fins, before the shells: a quad on each edge of the furred triangles
    // (each edge once, in its first run) from the vertex at its root to the
    // vertex where a shell of height 1 would put it, blended, no culling,
    // depth LESS without writes.
    if (preset.fins.on()) {
        const double furLengthPerHair = preset.shells.thickness * shells.authored;
        const glm::dmat3 linear(model);
        const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(linear));
        std::vector<ClipVertex> finClip(2 * vertexCount);
        for (std::size_t i = 0; i < vertexCount; ++i) {
            const reference::WindState vw = vertexWind(in, i, wind);
            const double length = in.hairLength[i];
            const double furLength = furLengthPerHair * length;
            const glm::dvec3 root = in.positions[i];
            const glm::dvec3 n = glm::normalize(normalMatrix * in.normals[i]);
            const glm::dvec3 v =
                glm::normalize(params.camera.eye - glm::dvec3(model * glm::dvec4(root, 1.0)));
            const double fade = std::pow(std::max(1.0 - std::abs(glm::dot(n, v)), 0.0), preset.fins.fade);
            for (int end = 0; end < 2; ++end) {
                // The root, and the tip where the outermost drawn shell lies.
                const double h = end * (shells.drawn - 1.0) / shells.drawn;
                const glm::dvec3 point = reference::shellPoint(root, in.normals[i], length, end * furLength,
                                                               h, vw, preset.wind.stiffness, in.shape(i));
                ClipVertex& c = finClip[i + std::size_t(end) * vertexCount];
                c = clipVertex(in, i, mvp * glm::dvec4(point, 1.0), reference::rampColour(ramp, h));
                c.fin = {h, fade, lit ? reference::occlusionAt(preset.shading, h) : 1.0};
                if (lit)
                    c.lit = lit->strandVaryings(
                        point, in.normals[i],
                        reference::strandTangent(root, in.normals[i], length,
                                                 furLength * shells.drawn / std::max(shells.drawn - 1.0, 1.0),
                                                 0.0, h, vw, preset.wind.stiffness, in.shape(i)),
                        furLength, h);
            }
        }
        PassState finPass = pass;
        finPass.fin = true;
        finPass.finStrength = preset.fins.strength;
        reference::EdgeSet edges(mesh.positions);
        for (const Run& run : runs) {
            std::vector<std::array<std::uint32_t, 2>> runEdges;
            edges.add(run.indices, runEdges);
            std::vector<std::uint32_t> quads;
            const auto tip = std::uint32_t(vertexCount);
            for (const auto& [a, b] : runEdges)
                quads.insert(quads.end(), {a, b, b + tip, a, b + tip, a + tip});
            finPass.diffuse = meshColour ? colourOf(run.material) : &diffuse;
            drawTriangles(finClip, quads, FaceCulling{false, mirrored}, finPass, fb, threads);
        }
    }

    // Shells, innermost first, each one a complete draw before the next as
    // instances are in GL: no culling (or back faces culled when the preset
    // says), blended, depth LESS with writes on.
    pass.shell = true;
    pass.opacityCorrected = shells.alpha == reference::ShellAlpha::Power;
    pass.opacityExponent = shells.exponent;
    std::vector<glm::dvec4> authoredColours;
    const bool grouped = shells.alpha == reference::ShellAlpha::Groups;
    if (grouped) {
        for (int j = 0; j < shells.authored; ++j)
            authoredColours.push_back(reference::rampColour(ramp, double(j) / shells.authored));
        pass.authoredColours = &authoredColours;
    }
    // One run's diffuse: a mesh-coloured preset is never prefiltered.
    pass.prefilterFootprint = preset.textures.mipmaps;
    const std::vector<reference::MipmappedTexture> layers =
        prefiltered ? reference::prefilteredLayers(textures.diffuse, textures.alpha, shells, authoredColours)
                    : std::vector<reference::MipmappedTexture>{};
    const glm::dvec2 viewportHalf(width * 0.5, height * 0.5);
    if (stacked) {
        // One drawn shell for every layer.
        pass.prefilteredStack = &layers;
        pass.groups = &shells.groups;
        parallelSlices(vertexCount, threads, [&](int, std::size_t begin, std::size_t end) {
            for (std::size_t i = begin; i < end; ++i)
                clip[i] = prefilteredShellVertex(in, i, {0, shells.authored - 1}, shells, wind, preset, mvp,
                                                 viewportHalf);
        });
        for (const Run& run : runs) {
            pass.diffuse = &diffuse;
            drawTriangles(clip, run.indices, FaceCulling{preset.shells.cullBackFaces, mirrored}, pass, fb,
                          threads);
        }
        return finished();
    }
    for (const Run& run : runs)
        for (int shell = 0; shell < shells.drawn; ++shell) {
            const glm::dvec4 colour = reference::rampColour(ramp, shells.layerCoefficient(shell));
            if (grouped)
                std::tie(pass.groupFirst, pass.groupLast) = shells.groups[std::size_t(shell)];
            pass.height = shells.layerCoefficient(shell);
            pass.prefilteredLayer = prefiltered ? &layers[std::size_t(shell)] : nullptr;
            parallelSlices(vertexCount, threads, [&](int, std::size_t begin, std::size_t end) {
                for (std::size_t i = begin; i < end; ++i)
                    clip[i] = prefiltered ? prefilteredShellVertex(in, i, shells.groups[std::size_t(shell)],
                                                                   shells, wind, preset, mvp, viewportHalf)
                              : grouped
                                  ? groupedShellVertex(in, i, shell, shells, wind, preset, mvp, viewportHalf,
                                                       pass.lit)
                                  : shellVertex(in, i, shell, shells, wind, preset, colour, mvp, pass.lit);
            });
            pass.diffuse = meshColour ? colourOf(run.material) : &diffuse;
            drawTriangles(clip, run.indices, FaceCulling{preset.shells.cullBackFaces, mirrored}, pass, fb,
                          threads);
        }
    return finished();
}

} // namespace fur
