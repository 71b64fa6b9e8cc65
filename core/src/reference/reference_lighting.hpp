#pragma once
// The hair shading model and the stage for the CPU reference renderer, in
// double, written from docs/shading.md by its own code: the ambient of a
// hemisphere from its sky/ground mix (the GPU gets it as SH), the strand
// tangent by a finite difference of the shell position (the GPU's is
// analytic), the lobes, rim, occlusion and noise mask as the document states.

#include "reference/reference_fur_occluder.hpp"
#include "reference/reference_occluder.hpp"
#include "reference/reference_raster.hpp"
#include "reference/reference_shells.hpp"

#include <fur/lighting/stage.hpp>
#include <fur/preset/shading.hpp>
#include <fur/render/camera.hpp>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include <vector>

namespace fur::reference {

struct StageLight {
    glm::dvec3 direction; // world, unit, towards the light
    glm::dvec3 radiance;  // colour x intensity
    bool shadows = false; // the body casts its shadow (occluder below)
};

// The stage resolved for one frame: lights in world space for the camera,
// the model's linear part, its normal matrix, the eye from the mesh origin.
struct LitFrame {
    std::vector<StageLight> lights;
    Ambient ambient;
    ShadingSettings shading;
    glm::dmat3 linear{1.0};
    glm::dmat3 normalMatrix{1.0};
    glm::dvec3 eyeFromOrigin{0.0};
    glm::dmat3 stageAxes{1.0}; // the stage's X, Y, Z in the world: Z the sky's, the environment's up
    // In linear light (a lit preset's frame): the lights', lobes', rim's
    // and hemisphere's colours decoded from sRGB (made so by litFrame), the
    // environment's linear coefficients.
    bool linearLight = false;
    // The posed mesh's shown triangles (world, from the mesh origin) for the
    // shadowed lights; null: nothing casts.
    const MeshOccluder* occluder = nullptr;

    // Per light, 1 where the body leaves `point` (world, from the mesh
    // origin) in its light, 0 where a triangle lies between (1 for a light
    // without shadows).
    glm::dvec4 bodyShadow(const glm::dvec3& point) const;
    // Every drawn shell of the fur (world, from the mesh origin) for the
    // shadowed lights; null: the fur casts nothing.
    const FurOccluder* furOccluder = nullptr;
    // Per light, the share the body and the fur leave a lit point
    // (docs/shading.md, "Shadows cast by the fur"): the body's, times
    // exp(-density x the fur's optical depth along the light's ray from
    // where it leaves the point's own coat, coatAbove / max(N.L, kGrazingCos)
    // out; the density the preset's selfShadowDensity).
    glm::dvec4 castShadow(const LitVaryings& v) const;

    // The ambient light (radiance reflected by a white Lambertian surface)
    // for a world-space unit normal.
    glm::dvec3 ambientAt(const glm::dvec3& n) const;
    // The varyings of a shell vertex: `position` and `tangent` in model
    // space relative to the mesh origin, `normal` the mesh's. The diffuse,
    // ambient and rim terms are evaluated here, per vertex, as the vertex
    // shaders do (shaders/modules/lighting.glsl); `furLength` (model units
    // along the normal) and `height` where the light through the fur is
    // traced from (reference_self_shadow.hpp).
    LitVaryings strandVaryings(const glm::dvec3& position, const glm::dvec3& normal,
                               const glm::dvec3& tangent, double furLength = 0.0, double height = 0.0) const;
    // The base mesh's at `position` (model space, from the mesh origin):
    // Lambert plus ambient, each light's Lambert kept for its shadow.
    LitVaryings baseVaryings(const glm::dvec3& position, const glm::dvec3& normal) const;
};

// `stageAxes`: the stage frame of the scene (fur::stageFrame of the mesh's up).
// `linearLight`: a lit preset's frame (docs/shading.md, "Linear light").
LitFrame litFrame(const Stage& stage, const ShadingSettings& shading, const Camera& camera,
                  const glm::dmat4& model, const glm::dmat3& stageAxes, bool linearLight);

// The strand direction at layer coefficient h: the derivative of shellPoint
// along the fur, by a central difference of width 1e-4 in h (one-sided at
// the root; at the root itself, for stiffness 0 < k < 1, the limit: the
// bend's direction); `furLength` is the normal offset over h in [0, 1] and
// `offsetAtZero` the offset at h = 0.
glm::dvec3 strandTangent(const glm::dvec3& p, const glm::dvec3& normal, double hairLength, double furLength,
                         double offsetAtZero, double h, const WindState& wind, double stiffness,
                         const StrandShape* shape = nullptr);

// A lattice point's hash, and its value in [0, 1) (its top 24 bits): what
// fur.frag's latticeNoise gives, for the value noise and the clump centres.
std::uint32_t latticeHash(std::int32_t x, std::int32_t y, std::uint32_t seed);
double latticeValue(std::int32_t x, std::int32_t y, std::uint32_t seed);

// The secondary lobe's mask from the noise, at a tiled UV.
double noiseMask(const glm::dvec2& uv, double scale, unsigned seed);

// What the lights give a strand fragment before albedo and occlusion: the
// lobes per fragment, the interpolated diffuse (with ambient) and rim.
struct StrandLight {
    glm::dvec3 diffuse{0.0};
    glm::dvec3 tinted{0.0};
    glm::dvec3 specular{0.0};
};
// `shade`: per light, the share that reaches the fragment through the fur
// (lightThroughFur), multiplying its diffuse and lobes; null: all of it.
StrandLight lightStrand(const LitFrame& frame, const LitVaryings& v, double mask,
                        const glm::dvec4* shade = nullptr);

double occlusionAt(const ShadingSettings& s, double h);

// occlusion (albedo (diffuse + tinted) + specular)
glm::dvec3 litStrand(const glm::dvec3& albedo, const StrandLight& light, double occlusion);

} // namespace fur::reference
