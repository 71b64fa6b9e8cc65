#version 330 core
// Shell fur fragment shader: diffuse times the ramp colour, alpha masked by
// the strand map (the original demo's .r), optionally opacity-corrected; or,
// for a drawn shell standing for several authored ones, their composite.
// Variant defines: FUR_SHELLS, FUR_OPACITY_CORRECTION, FUR_SHELL_GROUPS,
// FUR_LIT (the hair model, docs/shading.md: the specular lobes per
// fragment, the rest per vertex in modules/lighting.glsl) with FUR_LIGHTS, FUR_LOBES,
// FUR_RIM and FUR_MASK_STRAND or FUR_MASK_NOISE for its secondary lobe's mask,
// FUR_SELF_SHADOW for the light through the fur above (selfShadow()),
// FUR_SHADOW_MAP for the body's shadows (shadowMapShares());
// FUR_BARE for a part without fur (its material's colour, lit);
// FUR_MESH_COLOUR when uDiffuse is a mesh material's base colour (the
// diffuse slot's source "mesh", and every bare part): read with the mesh's
// own UVs, not the preset's tiling; FUR_TILE_BY_SIZE when that tiling is
// by each UV island's real size (modules/tiling.glsl), FUR_TRIPLANAR when
// it is on the rest pose's axis planes (modules/triplanar.glsl: this
// fragment's colour made on each plane and blended); FUR_STRAND_SHAPE for shaped strands
// (taper, length variation, density, curl, clumping: docs/strand-shape.md);
// FUR_FINS for the fin pass: the strands beside a mesh edge seen from the
// side, faded towards the surface's face-on views (docs/strand-shape.md);
// FUR_PREFILTERED: M < N plain shells, each its group's prefiltered layer
// (core/include/fur/render/prefiltered_shells.hpp): one read;
// FUR_PROBE_NO_DIFFUSE, FUR_PROBE_NO_MASK take a plain shell's reads out
// (Renderer::ShellPassProbe: fur bench's account of a fragment's cost);
// FUR_PACKED_MASK: uDiffuse holds the diffuse's RGB and the mask's red in
// alpha (core/src/render/packed_shell_texels.hpp): one read for both.

#ifdef FUR_FINS
#define FUR_PER_SHELL smooth // as in modules/vertex_common.glsl
#else
#define FUR_PER_SHELL flat
#endif

#include "uniform_blocks.glsl"

in vec2 vUv;
in vec4 vColour;

// The tiled slots' UV that this evaluation of the fragment reads at and
// differentiates: vUv, or under FUR_TRIPLANAR one axis plane's
// (triplanarColour). Every tiled read below goes through it.
vec2 gUv;

#ifdef FUR_TRIPLANAR
#include "triplanar.glsl"
in vec3 vTriplanarPoint;   // the rest-pose point in tiles (modules/tiling.glsl)
in vec3 vTriplanarWeights; // each plane's share, per vertex, interpolated
#endif

uniform sampler2D uDiffuse;
#if defined(FUR_MESH_COLOUR) && defined(FUR_TILE_BY_SIZE)
in float vMeshUvPerTiled; // modules/tiling.glsl: the island's tiling undone
vec4 diffuseAt(vec2 uv)
{
    return texture(uDiffuse, (uv - uUvOffset) * vMeshUvPerTiled);
}
#elif defined(FUR_MESH_COLOUR) && defined(FUR_TRIPLANAR)
// A plane's UV says nothing of the mesh's: its colour is read where the
// fragment is, at vUv (the per-UV tiling) undone.
vec4 diffuseAt(vec2 planeUv)
{
    return texture(uDiffuse, vUv * uMeshUvScale + uMeshUvOffset);
}
#elif defined(FUR_MESH_COLOUR)
vec4 diffuseAt(vec2 uv)
{
    return texture(uDiffuse, uv * uMeshUvScale + uMeshUvOffset);
}
#else
vec4 diffuseAt(vec2 uv)
{
    return texture(uDiffuse, uv);
}
#endif
#ifdef FUR_SHELLS
uniform sampler2D uAlphaMap;
// A shell's colour texel and strand mask (its red) at uv.
void shellTexels(vec2 uv, out vec4 diffuse, out float strand)
{
#ifdef FUR_PACKED_MASK
    // Filtering is per channel over the same texel grid: the values the
    // two textures give, from one read. The packed diffuse is opaque.
    vec4 t = texture(uDiffuse, uv);
    diffuse = vec4(t.rgb, 1.0);
    strand = t.a;
#else
#ifdef FUR_PROBE_NO_DIFFUSE
    diffuse = vec4(1.0);
#else
    diffuse = diffuseAt(uv);
#endif
#ifdef FUR_PROBE_NO_MASK
    strand = 0.5;
#else
    strand = texture(uAlphaMap, uv).r;
#endif
#endif
}
#ifdef FUR_SHELL_GROUPS
// M < N shells: this fragment composites the authored shells
// [vGroupBegin, vGroupEnd) as the N shell draw would blend them here, each
// read where the view ray meets it: the shells' texture positions move
// along vGroupSpan (window pixels to the innermost) through the UV
// derivatives (core/include/fur/shell_groups.hpp).
// A uniform block: 256 vec4 fit its guaranteed 16 KB, and on llvmpipe an
// indexed block read costs far less than a texelFetch from a float texture.
layout(std140) uniform ShellColours {
    vec4 uShellColour[256]; // the ramp at j / N for authored shell j (limits::kMaxLayers)
};
flat in int vGroupBegin;
flat in int vGroupEnd;
noperspective in vec2 vGroupSpan;
#endif
#endif

#ifdef FUR_PREFILTERED
// Layer k: drawn shell k's group composited, premultiplied (shaders/prefilter.frag).
uniform sampler2DArray uPrefiltered;
flat in float vPrefilteredLayer;
noperspective in vec2 vGroupSpan; // window pixels the group's shells spread over

// The layer read filtered over what the group's N shells would have read
// here: their texels spread along the view's parallax, the span in window
// pixels taken into the layer's texels through the UV derivatives. Face
// on, no spread: level 0, exactly the group's composite where every shell
// reads the same texel. With the preset's mipmaps each shell reads filtered
// over the pixel's footprint too, so the level is never finer than that.
vec4 prefilteredLayer()
{
    vec2 size = vec2(textureSize(uPrefiltered, 0).xy);
    vec2 dx = dFdx(gUv) * size;
    vec2 dy = dFdy(gUv) * size;
    float spread = length(dx * vGroupSpan.x + dy * vGroupSpan.y) * uSpanFilter;
    float footprint = uFootprintFilter ? max(length(dx), length(dy)) : 0.0;
    float width = max(spread, footprint);
    float lod = width > 0.0 ? log2(width) : -1.0;
    return textureLod(uPrefiltered, vec3(gUv, vPrefilteredLayer), lod);
}

#ifdef FUR_PREFILTERED_STACK
// FUR_PREFILTERED_STACK is M, the layers: a loop of constant length, which
// the compiler unrolls (a uniform bound cost 8 % of the far frame here).

// A filter width of 0: its logarithm a level far below 0, which reads level 0.
const float kNoWidth = 1e-30;

// All M layers composited inner first, as M prefiltered shells would blend
// here, from the one drawn shell at the fur's mean height (N - 1) / 2: layer
// k's texel is where the view ray meets its own mean height, that many
// authored steps along the span (vGroupSpan: the whole fur, N - 1 steps;
// back for the layers below the middle, forward above it), read filtered
// over its own group's spread, as prefilteredLayer() reads it. (Drawn at
// the outermost layer instead, the inner layers' steps back reach past
// their own outline and thicken it: docs/benchmarks.md, "Prefiltered
// shells".)
vec4 prefilteredStack()
{
    const int layers = FUR_PREFILTERED_STACK;
    vec2 size = vec2(textureSize(uPrefiltered, 0).xy);
    vec2 uvDx = dFdx(gUv);
    vec2 uvDy = dFdy(gUv);
    float authored = float(uAuthored);
    vec2 uvStep = (uvDx * vGroupSpan.x + uvDy * vGroupSpan.y) / max(authored - 1.0, 1.0);
    // Each layer's level is log2 of the larger of its spread (its group's
    // steps times this) and the footprint: two logarithms per fragment, not
    // one per layer. A width of 0 gives a level far below 0: level 0.
    float logStep = log2(max(length(uvStep * size) * uSpanFilter, kNoWidth));
    float footprint = uFootprintFilter ? max(length(uvDx * size), length(uvDy * size)) : 0.0;
    float logFootprint = log2(max(footprint, kNoWidth));
    float middle = 0.5 * (authored - 1.0);
    vec4 premultiplied = vec4(0.0);
    // Layer k's group is the authored shells [ceil(k N / M), ceil((k + 1) N / M))
    // (shell_groups.hpp): ceil(a / M) as floor((a + M - 1/2) / M), half a
    // step clear of the division's rounding either way.
    float begin = 0.0;
    for (int k = 0; k < layers; ++k) {
        float end = floor((float(k + 1) * authored + float(layers) - 0.5) / float(layers));
        vec2 uv = gUv - uvStep * (middle - 0.5 * (begin + end - 1.0));
        float lod = max(logStep + log2(max(end - 1.0 - begin, kNoWidth)), logFootprint);
        vec4 layer = textureLod(uPrefiltered, vec3(uv, float(k)), lod);
        premultiplied = layer + premultiplied * (1.0 - layer.a);
        begin = end;
    }
    return premultiplied;
}
#endif
#endif

out vec4 fragColour;

// A light nearer the surface's horizon than this cosine crosses the fur as
// if it were at it: the path's run and its 1 / cos stay bounded (the light
// through the fur, the fur's shadow).
const float kGrazingCos = 0.2;

#if defined(FUR_SHADOW_MAP) || defined(FUR_FUR_CASTER)
// The fur's shadow maps (render/passes/fur_shadow_pass.hpp): per shadowed
// light a layer of the outermost shell's depth from it, and one of the four
// opacity layers behind that depth.
uniform sampler2DArray uFurNearest;
uniform sampler2DArray uFurOpacity;
#endif

#if defined(FUR_SHELLS) && (defined(FUR_FINS) || (defined(FUR_STRAND_SHAPE) && !defined(FUR_SHELL_GROUPS)))
FUR_PER_SHELL in float vHeight; // the drawn shell's height in [0, 1), a fin's in [0, 1]
#endif

#if defined(FUR_SHELLS) && (defined(FUR_STRAND_SHAPE) || (defined(FUR_LIT) && defined(FUR_MASK_NOISE)))
// Value noise in [0, 1): lattice hashes blended by smoothstep weights (the
// reference's reference::noiseMask, and the lit mask's noise).
float latticeNoise(ivec2 cell, uint seed)
{
    uint h = uint(cell.x) * 0x8da6b343u ^ uint(cell.y) * 0xd8163841u ^ seed * 0xcb1ab31fu;
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    h *= 0x846ca68bu;
    h ^= h >> 16;
    return float(h >> 8) * (1.0 / 16777216.0);
}
float valueNoise(vec2 p, uint seed)
{
    vec2 cellFloor = floor(p);
    vec2 f = p - cellFloor;
    f = f * f * (3.0 - 2.0 * f);
    ivec2 c = ivec2(cellFloor);
    float a = mix(latticeNoise(c, seed), latticeNoise(c + ivec2(1, 0), seed), f.x);
    float b = mix(latticeNoise(c + ivec2(0, 1), seed), latticeNoise(c + ivec2(1, 1), seed), f.x);
    return mix(a, b, f.y);
}
#endif


#if defined(FUR_SHELLS) && defined(FUR_STRAND_SHAPE)

// The centre of clump cell `cell` (in cells): a random place in it, from
// the preset's seed (a Worley pattern: no lattice shows).
vec2 clumpCentre(ivec2 cell)
{
    return vec2(cell) + vec2(latticeNoise(cell, uClumpSeed), latticeNoise(cell, uClumpSeed + 0x9e3779b9u));
}

// The strand mask's coverage at `uv` (the tiled UV) on a shell of height h;
// `footprint` is how many mask texels a pixel spans there (the filter's
// width). The same steps as reference_strands.cpp.
float shapedStrand(vec2 uv, float h, float footprint)
{
    vec2 size = vec2(textureSize(uAlphaMap, 0));
    vec2 s = uv * uStrandDensity;
    // Clumping: a strand rooted at p lies at C + (p - C)(1 - c h), C its
    // clump's centre: the nearest to p of the centres jittered in their
    // cells (clumpCentre), found among the 3 x 3 cells around s's.
    float squeeze = max(1.0 - uClumping * h, 0.05);
    if (uClumping > 0.0) {
        vec2 q = s * uClumps; // in clump cells
        ivec2 home = ivec2(floor(q));
        ivec2 cell = home;
        vec2 centre = clumpCentre(home);
        float nearest = dot(q - centre, q - centre);
        for (int k = 0; k < 9; ++k) {
            ivec2 other = home + ivec2(k % 3 - 1, k / 3 - 1);
            vec2 c = clumpCentre(other);
            float d = dot(q - c, q - c);
            if (d < nearest) {
                nearest = d;
                cell = other;
                centre = c;
            }
        }
        vec2 root = centre + (q - centre) / squeeze;
        // A root nearer another centre (of the cells around the clump's)
        // is another clump's strand.
        float own = dot(root - centre, root - centre);
        for (int k = 0; k < 9; ++k) {
            if (k == 4)
                continue;
            vec2 c = clumpCentre(cell + ivec2(k % 3 - 1, k / 3 - 1));
            if (dot(root - c, root - c) < own)
                return 0.0;
        }
        s = root / uClumps;
    }
    // Curl: the cross-section goes round a circle from the root, each
    // lock at its own phase (smooth noise, 4 cells a tile).
    if (uCurl.x > 0.0) {
        float start = 6.2831853 * valueNoise(s * 4.0, 0x5eedu);
        float turn = start + 6.2831853 * uCurl.y * h;
        s -= uCurl.x / size * (vec2(cos(turn), sin(turn)) - vec2(cos(start), sin(start)));
    }
    vec4 t = texture(uAlphaMap, s);
    float end = 1.0 - uLengthVariation * t.g; // where this strand stops
    if (h >= end)
        return 0.0;
    float thickness = mix(uTaper.x, uTaper.y, h / end);
    float threshold = 1.0 - thickness;
    if (threshold <= 0.0)
        return t.r; // the whole profile: the demo's alpha
    float w = clamp(0.25 * footprint / squeeze, 1.0 / 64.0, 0.5);
    return t.r * smoothstep(threshold - w, threshold + w, t.r);
}

// Mask texels a pixel spans at gUv (the larger of the two axes).
float strandFootprint()
{
    vec2 size = vec2(textureSize(uAlphaMap, 0)) * uStrandDensity;
    return max(length(dFdx(gUv) * size), length(dFdy(gUv) * size));
}
#endif

#ifdef FUR_FINS
const int kFinDepth = 8; // mask texels through the fur beside the edge
// A fin fragment whose alpha cannot reach this (its side view at most 1)
// draws nothing (alpha 0, not a discard: the reads' derivatives stay the
// quad's): most of a mesh's fins face the view and fade to nothing.
const float kFinCutoff = 1.0 / 1024.0;
in float vFinFade;

// What a fin shows at gUv and its height: the strands on the mask within
// kFinDepth / 2 texels either side of the fin's edge, seen from the side,
// as 1 - the light through them all. On a fin the UV changes only along
// its edge, so the larger of its derivatives gives the edge's direction.
float finSideView()
{
#ifdef FUR_STRAND_SHAPE
    vec2 size = vec2(textureSize(uAlphaMap, 0)) * uStrandDensity;
    float footprint = strandFootprint();
#else
    vec2 size = vec2(textureSize(uAlphaMap, 0));
#endif
    vec2 dx = dFdx(gUv) * size;
    vec2 dy = dFdy(gUv) * size;
    vec2 along = dot(dx, dx) >= dot(dy, dy) ? dx : dy;
    float l = length(along);
    vec2 across = l > 0.0 ? vec2(-along.y, along.x) / (l * size) : vec2(1.0, 0.0) / size;
    float clear = 1.0;
    for (int k = 0; k < kFinDepth; ++k) {
        vec2 uv = gUv + across * (float(k) - 0.5 * float(kFinDepth - 1));
#ifdef FUR_STRAND_SHAPE
        float c = shapedStrand(uv, vHeight, footprint);
#else
        float c = texture(uAlphaMap, uv).r;
#endif
        clear *= 1.0 - clamp(c, 0.0, 1.0);
    }
    return 1.0 - clear;
}
#endif

#ifdef FUR_LIT
#ifndef FUR_LIGHTS
#define FUR_LIGHTS 0
#endif
in vec3 vDiffuse;
FUR_PER_SHELL in float vOcclusion;
#ifdef FUR_LIGHT_SHARES
in vec4 vLightDiffuse; // per light, its diffuse term without the radiance (modules/lighting.glsl)
in vec3 vShadowPoint;  // world, from the mesh origin
in vec3 vShadowNormal;
vec4 lightShares(); // per light, the share of it that reaches this fragment (below)

// The diffuse light: the ambient and each light's share of its term.
vec3 sharedDiffuse(vec4 share)
{
    vec3 diffuse = vDiffuse;
    for (int i = 0; i < FUR_LIGHTS; ++i)
        diffuse += uLightRadiance[i] * (vLightDiffuse[i] * share[i]);
    return diffuse;
}

vec3 surfaceNormal()
{
    float normalLength = dot(vShadowNormal, vShadowNormal);
    return normalLength > 1e-20 ? vShadowNormal * inversesqrt(normalLength) : vec3(0.0, 0.0, 1.0);
}
#endif

#ifdef FUR_SHADOW_MAP
// Each shadowed light's map of the posed body's depth from it (one layer a
// light; render/passes/shadow_pass.hpp), compared in hardware: one read
// compares the four texels round the point and weighs them bilinearly.
uniform sampler2DArrayShadow uShadowMaps;

in float vShadowHeight; // above its own surface, world units (modules/lighting.glsl)

in float vCoatAbove; // the fur above this point to its tips, world units (modules/lighting.glsl)

// Light i's share that the fur leaves this fragment (docs/shading.md,
// "Shadows cast by the fur"): exp(-density x the optical depth the opacity
// layers hold where the light's ray leaves the point's own coat (its
// light through the fur is the self-shadow's), between the layers' ends
// linearly, from 0 where the fur begins).
float furShadowShare(int i, vec3 n)
{
    vec4 fur = uFurShadow[i];
    float layer = uShadowMap[i].x;
    vec3 s = (uShadowFromWorld[i] * vec4(vShadowPoint, 1.0)).xyz;
    float c = max(dot(n, uLightDirection[i]), kGrazingCos);
    float start = texture(uFurNearest, vec3(s.xy, layer)).r;
    float r = (s.z - vCoatAbove / c * fur.z - start) / max(fur.x, 1e-30); // in first layers
    vec4 o = texture(uFurOpacity, vec3(s.xy, layer));
    float depth = r < 1.0   ? o.x * max(r, 0.0)
                  : r < 2.0 ? mix(o.x, o.y, r - 1.0)
                  : r < 4.0 ? mix(o.y, o.z, (r - 2.0) * 0.5)
                            : mix(o.z, o.w, min((r - 4.0) * 0.25, 1.0));
    return exp(-fur.y * depth);
}

// Light i's share that the body leaves this fragment (docs/shading.md,
// "Shadows cast by the body"): its map read at the point moved out along
// the normal so far that it stands the filter's reach x sin(N, L) above its
// surface (what keeps a plane from shadowing itself, derived there; a
// shell stands some or all of it already), one 2x2 comparison: a penumbra
// a texel wide.
float shadowMapShare(int i, vec3 n)
{
    vec4 map = uShadowMap[i];
    float nl = dot(n, uLightDirection[i]);
    float sine = sqrt(max(1.0 - nl * nl, 0.0));
    float offset = max(map.y * map.z * sine - vShadowHeight, 0.0);
    vec3 s = (uShadowFromWorld[i] * vec4(vShadowPoint + n * offset, 1.0)).xyz;
    float depth = clamp(s.z, 0.0, 1.0); // past the far side: behind every caster there
    return texture(uShadowMaps, vec4(s.xy, map.x, depth)) * furShadowShare(i, n);
}

// FUR_SHADOW_MAP's bit i: light i has a map (only those read one).
vec4 shadowMapShares()
{
    vec3 n = surfaceNormal();
    vec4 share = vec4(1.0);
#if (FUR_SHADOW_MAP & 1) != 0
    share.x = shadowMapShare(0, n);
#endif
#if (FUR_SHADOW_MAP & 2) != 0
    share.y = shadowMapShare(1, n);
#endif
#if (FUR_SHADOW_MAP & 4) != 0
    share.z = shadowMapShare(2, n);
#endif
#if (FUR_SHADOW_MAP & 8) != 0
    share.w = shadowMapShare(3, n);
#endif
    return share;
}
#endif

#ifdef FUR_SHELLS
#if defined(FUR_LOBES) && FUR_LIGHTS > 0
in vec4 vLobeCosA; // per light, the two lobes' T'.H, interpolated (modules/lighting.glsl)
#if FUR_LIGHTS > 2
in vec4 vLobeCosB;
#endif

vec2 lobeCos(int light)
{
#if FUR_LIGHTS > 2
    if (light >= 2)
        return light == 2 ? vLobeCosB.xy : vLobeCosB.zw;
#endif
    return light == 0 ? vLobeCosA.xy : vLobeCosA.zw;
}
#endif
#ifdef FUR_RIM
in vec3 vRim;
#endif

// x^e for x >= 0 with 0^0 = 1 (GLSL leaves pow(0, e) undefined).
float powNonNegative(float x, float e)
{
    return e > 0.0 ? (x > 0.0 ? pow(x, e) : 0.0) : 1.0;
}

#ifdef FUR_MASK_NOISE

float maskNoise(vec2 uv)
{
    return valueNoise(uv * uMaskScale, uMaskSeed);
}
#endif

// A Scheuermann lobe of th = T'.H: smoothstep(-1, 0, th) sin(T', H)^e,
// with sin^e = (1 - th^2)^(e/2).
float specularLobe(float th, float exponent)
{
    return smoothstep(-1.0, 0.0, th) * powNonNegative(max(1.0 - th * th, 0.0), 0.5 * exponent);
}

#ifdef FUR_SELF_SHADOW
in float vShadowLength;
FUR_PER_SHELL in vec4 vShadowPathA; // the climb's halves (modules/lighting.glsl)
FUR_PER_SHELL in vec3 vShadowPathB;
// The mask's means along lines (core/src/render/coverage_lines.hpp): slice
// direction x kLineLevels + level, level l the mean of 2^l texels.
uniform sampler3D uCoverageLines;
const int kLineDirections = 16; // CoverageLines::kDirections, over half a turn
const int kLineLevels = 8;      // CoverageLines::kLevels

// Per light, the share of it that reaches this fragment through the fur
// above (docs/shading.md, "Light through the fur"): 1 - strength (1 - T),
// T = exp(-density x the coverage along the path / cos). The path leaves
// the strand at height h towards the light and climbs to the tips; over the
// climb it runs (1 - h) x the fur's length along the light, over cos, to
// the side, taken into the tiled UV through the surface's UV per world
// unit (the screen derivatives of the world point and the UV: a world step
// d in the surface is the screen step s with B s = d, B the point's
// derivatives, and that step's UV is A s). The coverage along each half of
// the climb is the ramp's alpha's integral over it times the mask's mean
// along the segment where that alpha lies: one read of the line means a
// half, at the weight's mean place, the segment's length and the nearest
// direction.
vec4 selfShadow()
{
    vec3 px = dFdx(vShadowPoint);
    vec3 py = dFdy(vShadowPoint);
    vec2 ux = dFdx(gUv);
    vec2 uy = dFdy(gUv);
    float g11 = dot(px, px), g12 = dot(px, py), g22 = dot(py, py);
    float det = g11 * g22 - g12 * g12;
    // A triangle seen edge on has no sound inverse: its path is not moved.
    float invDet = det > 1e-6 * g11 * g22 ? 1.0 / det : 0.0;
    // The tiled UV of a world step d: the rows of A G^-1 B^T, G = B^T B.
    vec3 screenX = (g22 * px - g12 * py) * invDet;
    vec3 screenY = (g11 * py - g12 * px) * invDet;
    vec3 uvPerWorldU = ux.x * screenX + uy.x * screenY;
    vec3 uvPerWorldV = ux.y * screenX + uy.y * screenY;
    vec3 n = surfaceNormal();
#ifdef FUR_STRAND_SHAPE
    float maskTiles = uStrandDensity; // the mask repeats this much finer
#else
    float maskTiles = 1.0;
#endif
    vec2 size = vec2(textureSize(uCoverageLines, 0).xy);
    vec2 at = gUv * maskTiles;
    float slices = float(kLineDirections * kLineLevels);
    vec4 shade = vec4(1.0);
    for (int i = 0; i < FUR_LIGHTS; ++i) {
        vec3 l = uLightDirection[i];
        float nl = dot(n, l);
        float c = max(nl, kGrazingCos);
        vec3 run = (l - n * nl) * (vShadowLength / c * vShadowPathA.w); // to the side over the climb
        vec2 uvRun = vec2(dot(uvPerWorldU, run), dot(uvPerWorldV, run)) * maskTiles;
        vec2 texels = uvRun * size;
        float angle = atan(texels.y, texels.x); // (-pi, pi]: a line's direction is modulo pi
        int direction = int(floor(angle * (float(kLineDirections) / 3.14159265) + 0.5));
        if (direction < 0) // (GLSL's % is undefined for negative operands)
            direction += kLineDirections;
        if (direction >= kLineDirections)
            direction -= kLineDirections;
        // log2 of a half's texels; its segment's level adds log2 of its share.
        float halfLevel = 0.5 * log2(max(dot(texels, texels), 1e-12)) - 1.0;
        float first = float(direction * kLineLevels) + 0.5;
        float levelA = clamp(halfLevel + vShadowPathA.z, 0.0, float(kLineLevels - 1));
        float levelB = clamp(halfLevel + vShadowPathB.z, 0.0, float(kLineLevels - 1));
        float a = textureLod(uCoverageLines, vec3(at + uvRun * (0.5 * vShadowPathA.y), (first + levelA) / slices), 0.0).r;
        float b = textureLod(uCoverageLines, vec3(at + uvRun * (0.5 + 0.5 * vShadowPathB.y), (first + levelB) / slices), 0.0).r;
        float depth = vShadowPathA.x * a + vShadowPathB.x * b;
        shade[i] = 1.0 - uSelfShadow * (1.0 - exp(-uSelfShadowDensity * depth / c));
    }
    return shade;
}
#endif

// What the stage's lights give a strand fragment, before the albedo and
// the occlusion: colour = occlusion (albedo (diffuse + tinted) + specular).
struct StrandLight {
    vec3 diffuse;  // diffuse and ambient (per vertex)
    vec3 tinted;   // the secondary lobe: multiplied by the albedo
    vec3 specular; // the primary lobe in the light's colour, and the rim
};

StrandLight lightStrand(float mask)
{
#ifdef FUR_LIGHT_SHARES
    // Each light's diffuse and lobes as much as reaches here; the ambient and
    // the rim as they are.
    vec4 shade = lightShares();
    vec3 diffuse = sharedDiffuse(shade);
#else
    vec3 diffuse = vDiffuse;
#endif
    vec3 primary = vec3(0.0), secondary = vec3(0.0);
#if defined(FUR_LOBES) && FUR_LIGHTS > 0
    for (int i = 0; i < FUR_LIGHTS; ++i) {
        vec2 c = lobeCos(i);
#ifdef FUR_LIGHT_SHARES
        vec3 radiance = uLightRadiance[i] * shade[i];
#else
        vec3 radiance = uLightRadiance[i];
#endif
        primary += radiance * specularLobe(c.x, uPrimaryExponent);
        secondary += radiance * specularLobe(c.y, uSecondaryExponent);
    }
#endif
    vec3 specular = primary * uPrimaryColour;
#ifdef FUR_RIM
    specular += vRim;
#endif
    return StrandLight(diffuse, secondary * uSecondaryColour * mask, specular);
}

// The secondary lobe's mask; `strand` is the strand mask already read here.
float secondaryMask(float strand)
{
#if defined(FUR_MASK_STRAND)
    return strand;
#elif defined(FUR_MASK_NOISE)
    return maskNoise(gUv);
#else
    return 1.0;
#endif
}

vec3 litStrand(vec3 albedo, StrandLight light, float occlusion)
{
    return occlusion * (albedo * (light.diffuse + light.tinted) + light.specular);
}
#endif

#ifdef FUR_LIGHT_SHARES
vec4 lightShares()
{
    vec4 share = vec4(1.0);
#ifdef FUR_SELF_SHADOW
    share *= selfShadow();
#endif
#ifdef FUR_SHADOW_MAP
    share *= shadowMapShares();
#endif
    return share;
}
#endif
#endif

#ifdef FUR_SHELL_GROUPS
vec4 shellGroup()
{
#ifdef FUR_STRAND_SHAPE
    float footprint = strandFootprint();
#endif
    vec2 uvDx = dFdx(gUv);
    vec2 uvDy = dFdy(gUv);
    vec2 uvStep = vec2(0.0);
    if (vGroupEnd - vGroupBegin > 1)
        uvStep = (uvDx * vGroupSpan.x + uvDy * vGroupSpan.y) / float(vGroupEnd - 1 - vGroupBegin);
    vec3 premultiplied = vec3(0.0);
    float alpha = 0.0;
#ifdef FUR_LIT
    StrandLight light = lightStrand(secondaryMask(texture(uAlphaMap, gUv).r));
#endif
    // Inner first, as instances are drawn. Shell j lies (end - 1 - j) steps
    // in: what it shows here is the texel that many steps back along the span.
    // The loop's bounds are flat, the same for a whole primitive and so for
    // every 2x2 quad: texture()'s implicit derivatives stay defined (and
    // cost less than textureGrad on llvmpipe).
    for (int j = vGroupBegin; j < vGroupEnd; ++j) {
        vec2 uv = gUv - uvStep * float(vGroupEnd - 1 - j);
        // As one authored shell's fragment: diffuse * ramp, alpha times the
        // mask, each clamped only at the end.
        // (Shaped strands never pack: their strand below is shapedStrand's,
        // and this one's read compiles away as in main().)
        vec4 texel;
        float strand;
        shellTexels(uv, texel, strand);
        vec4 c = texel * uShellColour[j];
#ifdef FUR_LIT
        // Each authored shell occluded at its own height j / N.
        float occlusion = 1.0 - uOcclusion * powNonNegative(1.0 - float(j) / float(uAuthored), uOcclusionCurve);
        c.rgb = litStrand(c.rgb, light, occlusion);
#endif
#ifdef FUR_STRAND_SHAPE
        float a = clamp(c.a * shapedStrand(uv, float(j) / float(uAuthored), footprint), 0.0, 1.0);
#else
        float a = clamp(c.a * strand, 0.0, 1.0);
#endif
        premultiplied = clamp(c.rgb, 0.0, 1.0) * a + premultiplied * (1.0 - a);
        alpha = a + alpha * (1.0 - a);
    }
    return vec4(alpha > 0.0 ? premultiplied / alpha : vec3(0.0), alpha);
}
#endif

// What this fragment shows at gUv, before the opacity correction.
vec4 furColour()
{
#if defined(FUR_PREFILTERED_STACK)
    vec4 layer = prefilteredStack();
    return vec4(layer.a > 0.0 ? layer.rgb / layer.a : vec3(0.0), layer.a);
#elif defined(FUR_PREFILTERED)
    vec4 layer = prefilteredLayer();
    return vec4(layer.a > 0.0 ? layer.rgb / layer.a : vec3(0.0), layer.a);
#elif defined(FUR_SHELL_GROUPS)
    return shellGroup();
#elif defined(FUR_SHELLS)
    vec4 texel;
    float strand;
    shellTexels(gUv, texel, strand);
    vec4 colour = texel * vColour;
#ifdef FUR_FUR_CASTER
    colour.a = vColour.a; // the coverage a light meets: the ramp's alpha and the strand's
#endif
#if defined(FUR_FINS)
    colour.a *= uFinStrength * vFinFade;
    colour.a = colour.a < kFinCutoff ? 0.0 : colour.a * finSideView();
#elif defined(FUR_STRAND_SHAPE)
    colour.a *= shapedStrand(gUv, vHeight, strandFootprint());
#else
    colour.a *= strand;
#endif
#ifdef FUR_LIT
    colour.rgb = litStrand(colour.rgb, lightStrand(secondaryMask(strand)), vOcclusion);
#endif
    return colour;
#else
    // A bare part's vColour is white: its material's colour is uDiffuse.
    vec4 colour = diffuseAt(gUv) * vColour;
#ifdef FUR_LIT
    // The base mesh: Lambert of its own colour, occluded as the root.
#ifdef FUR_LIGHT_SHARES
    colour.rgb *= vOcclusion * sharedDiffuse(lightShares());
#else
    colour.rgb *= vOcclusion * vDiffuse;
#endif
#endif
    return colour;
#endif
}

#ifdef FUR_TRIPLANAR
// The three planes' colours blended by their shares, premultiplied, each
// clamped as the blend clamps it. A plane whose share is 0 all over the
// primitive is skipped; the test gives all four pixels of a quad one answer
// (a share that is not 0 somewhere on a triangle varies over it, so its
// fwidth is not 0 there), so the reads' implicit derivatives stay defined.
vec4 triplanarColour()
{
    vec4 sum = vec4(0.0);
    for (int k = 0; k < 3; ++k) {
        float w = vTriplanarWeights[k];
        float spread = fwidth(w); // outside the branch: derivatives in uniform control flow
        if (w > 0.0 || spread > 0.0) {
            gUv = triplanarUv(vTriplanarPoint, k);
            vec4 c = furColour();
            float a = max(w, 0.0) * clamp(c.a, 0.0, 1.0);
            sum += vec4(clamp(c.rgb, 0.0, 1.0) * a, a);
        }
    }
    return vec4(sum.a > 0.0 ? sum.rgb / sum.a : vec3(0.0), sum.a);
}
#endif

#ifdef FUR_FUR_CASTER
// The fur's shadow pass (FUR_FUR_CASTER 2): this shell's coverage a as
// optical depth a / (K max(|N.L|, kGrazingCos)), the share of the fur's
// length the light crosses in it (K the shells drawn into the map, each
// standing for M / K of the frame's), added to every opacity layer that
// ends behind it (render/passes/fur_shadow_pass.hpp).
in float vCasterCos;

void main()
{
#ifdef FUR_TRIPLANAR
    vec4 colour = triplanarColour();
#else
    gUv = vUv;
    vec4 colour = furColour();
#endif
    vec4 fur = uFurShadow[uShadowLight];
    float depth = clamp(colour.a, 0.0, 1.0) / (fur.w * max(vCasterCos, kGrazingCos));
    // This texel of the half-side layers spans 2 x 2 of the start's, and
    // each of the four counts a quarter of the coverage against its own.
    ivec3 at = ivec3(ivec2(gl_FragCoord.xy) * 2, int(uShadowMap[uShadowLight].x));
    vec4 starts = vec4(texelFetch(uFurNearest, at, 0).r, texelFetch(uFurNearest, at + ivec3(1, 0, 0), 0).r,
                       texelFetch(uFurNearest, at + ivec3(0, 1, 0), 0).r,
                       texelFetch(uFurNearest, at + ivec3(1, 1, 0), 0).r);
    vec4 r = (vec4(gl_FragCoord.z) - starts) / max(fur.x, 1e-30);
    const vec4 quarter = vec4(0.25);
    fragColour = depth * vec4(dot(step(r, vec4(1.0)), quarter), dot(step(r, vec4(2.0)), quarter),
                              dot(step(r, vec4(4.0)), quarter), dot(step(r, vec4(8.0)), quarter));
}
#else
void main()
{
#ifdef FUR_TRIPLANAR
    vec4 colour = triplanarColour();
#else
    gUv = vUv;
    vec4 colour = furColour();
#endif
#if defined(FUR_OPACITY_CORRECTION) && !defined(FUR_SHELL_GROUPS) && !defined(FUR_PREFILTERED)
    // M shells drawn for N authored keep the look of N: 1 - (1 - a)^(N/M).
    // a is clamped first, so a = 1 gives pow(0, k > 0) = 0, never NaN.
    float a = clamp(colour.a, 0.0, 1.0);
    colour.a = 1.0 - pow(1.0 - a, uOpacityExponent);
#endif
#ifdef FUR_INJECT_NAN
    // A test's mutation (Renderer::ShaderChecks): a NaN made at run time,
    // which FUR_CHECK_NONFINITE must see and the clamp below hides.
    float zero = float(gl_FragCoord.x < 0.0);
    colour.g += zero / zero;
#endif
#ifdef FUR_CHECK_NONFINITE
    // A test's check (Renderer::ShaderChecks): only a colour that is not
    // finite before the clamp shows, in magenta; any other fragment leaves
    // the target as it was (alpha 0 under the shells' blending; the base
    // pass, unblended, writes transparent black). By the bits, so no
    // compiler's assumption that floats are finite can take the test out.
    uvec4 exponent = floatBitsToUint(colour) & 0x7f800000u;
    fragColour = any(equal(exponent, uvec4(0x7f800000u))) ? vec4(1.0, 0.0, 1.0, 1.0) : vec4(0.0);
#else
#ifdef FUR_GRADED
    // A graded frame keeps light above 1 for the resolve's exposure and tone
    // curve (a half float holds up to 65504); the alpha as always.
    fragColour = vec4(clamp(colour.rgb, 0.0, 65504.0), clamp(colour.a, 0.0, 1.0));
#else
    // What an 8-bit target does to blend inputs anyway; done here so a float
    // target (the benchmark's many-shell reference) blends the same values.
    fragColour = clamp(colour, 0.0, 1.0);
#endif
#endif
}
#endif
