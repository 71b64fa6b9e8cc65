// The hair shading model's per-vertex part (FUR_LIT, docs/shading.md):
// diffuse, ambient, rim and the lobes' cosines for the fragment shader;
// FUR_LIGHTS the stage's light count, FUR_LOBES and FUR_RIM when those
// terms are on (a strength above 0), FUR_SELF_SHADOW when each light's
// share is shadowed by the fur above (fur.frag's selfShadow()),
// FUR_SHADOW_MAP when the body's shadow maps say how much of a light
// reaches (fur.frag's shadowMapShares()). The base pass: Lambert and
// ambient.

#include "vertex_common.glsl"
#include "ramp.glsl" // (outside every #ifdef: an include is taken once, where it first appears)

#ifdef FUR_LIT
#ifndef FUR_LIGHTS
#define FUR_LIGHTS 0 // the stage's light count, a variant: no loop over absent lights
#endif
// Light that multiplies the albedo: strands' diffuse (base: Lambert) plus
// the ambient, per vertex (docs/shading.md, "Where each term is evaluated").
out vec3 vDiffuse;
FUR_PER_SHELL out float vOcclusion; // 1 - occlusion (1 - h)^curve for the drawn shell (base: h = 0)
#ifdef FUR_LIGHT_SHARES
// vDiffuse holds the ambient alone and each light's diffuse term (base:
// Lambert) waits here, without its radiance, for fur.frag to multiply by
// the share of the light that reaches the fragment.
out vec4 vLightDiffuse;
out vec3 vShadowPoint;  // world, from the mesh origin
out vec3 vShadowNormal; // world

void setLightDiffuse(int light, float d)
{
    if (light == 0)
        vLightDiffuse.x = d;
    else if (light == 1)
        vLightDiffuse.y = d;
    else if (light == 2)
        vLightDiffuse.z = d;
    else
        vLightDiffuse.w = d;
}
#endif
#ifdef FUR_SHADOW_MAP
// The point's height above its own surface, world units (0 on the base):
// what of the shadow map's normal offset it already stands (fur.frag).
out float vShadowHeight;

// The fur above the point along its normal, to the tips, world units: the
// own coat that the fur's shadow leaves to the light through the fur (0 on
// a bare part; fur.frag's furShadowShare()).
out float vCoatAbove;

// `coatAbove` (model units along the normal) in world units.
void passCoatAbove(float coatAbove)
{
    vCoatAbove = coatAbove * length(uModelLinear * safeNormalize(gNormal, vec3(0.0, 0.0, 1.0)));
}

// A shell's `vertex` (model space, from the mesh origin): its height over
// the surface's plane here, world units, as the strand bends it (a combed or
// windblown shell lies lower than its spacing); and the coat above it,
// `coatAbove` model units along the normal.
void passShadowHeight(vec3 vertex, float coatAbove)
{
    vec3 n = safeNormalize(uNormalMatrix * gNormal, vec3(0.0, 0.0, 1.0));
    vShadowHeight = max(dot(uModelLinear * (vertex - gPosition), n), 0.0);
    passCoatAbove(coatAbove);
}
#endif
#ifdef FUR_SHELLS
#if defined(FUR_LOBES) && FUR_LIGHTS > 0
// Per light, T'.H of the primary and the secondary lobe, T' = normalize(T
// + shift N) and H = normalize(L + V): smooth across a triangle, so
// interpolated; the sharp part of a lobe, the power, is taken per fragment.
// Two lights to a vec4 (plain vectors: llvmpipe interpolates an array of
// varyings far more slowly).
out vec4 vLobeCosA; // lights 0 and 1
#if FUR_LIGHTS > 2
out vec4 vLobeCosB; // lights 2 and 3
#endif

void setLobeCos(int light, vec2 c)
{
    if (light == 0)
        vLobeCosA.xy = c;
    else if (light == 1)
        vLobeCosA.zw = c;
#if FUR_LIGHTS > 2
    else if (light == 2)
        vLobeCosB.xy = c;
    else
        vLobeCosB.zw = c;
#endif
}
#endif
#ifdef FUR_RIM
out vec3 vRim; // the rim term, per vertex
#endif
#ifdef FUR_SELF_SHADOW
// Light through the fur (docs/shading.md): vShadowPoint with the UV gives
// the surface's UV per world unit.
out float vShadowLength; // the fur's whole length here, world units
// The climb from h to the tips in two halves, each weighted by the ramp's
// alpha there: x the weight's integral over the half (in h), y its mean
// place along the half (0 at its start, 1 at its end), z log2 of the length
// of the even segment of the same spread (sqrt(12 variance), a share of
// the half); vShadowPathA.w the climb 1 - h.
FUR_PER_SHELL out vec4 vShadowPathA;
FUR_PER_SHELL out vec3 vShadowPathB;

// Steps of the ramp's moments along each half of the climb (midpoint rule).
const int kShadowRampSteps = 4;

// How a shaped strand's mean coverage changes with height, over its mean
// (core/src/render/coverage_lines.hpp: 16 bands; all 1 unshaped): the line
// means hold the mean over heights, so the climb is weighted by this too.
uniform sampler2D uCoverageProfile;
float coverageProfile(float h)
{
    float bands = float(textureSize(uCoverageProfile, 0).x);
    float x = (clamp(h * bands - 0.5, 0.0, bands - 1.0) + 0.5) / bands; // texel centres: no wrap
    return textureLod(uCoverageProfile, vec2(x, 0.5), 0.0).r;
}

// The ramp's alpha (times the coverage's height profile) over [from, from +
// span] of height: its integral, mean place (a share of the span) and log2
// of its even segment's share.
vec3 alphaMoments(float from, float span)
{
    float sum = 0.0, first = 0.0, second = 0.0;
    for (int k = 0; k < kShadowRampSteps; ++k) {
        float t = (float(k) + 0.5) / float(kShadowRampSteps);
        float h = from + span * t;
        float a = max(sampleRamp(h).a, 0.0) * coverageProfile(h);
        sum += a;
        first += a * t;
        second += a * t * t;
    }
    float mean = sum > 0.0 ? first / sum : 0.5;
    float variance = sum > 0.0 ? max(second / sum - mean * mean, 0.0) : 1.0 / 12.0;
    return vec3(sum * span / float(kShadowRampSteps), mean, log2(max(sqrt(12.0 * variance), 1e-6)));
}

// What fur.frag's selfShadow() needs at a shell vertex at `position`
// (model space, from the mesh origin) at height h, where the fur is
// `furLength` long (model units, along the normal): the path towards a
// light climbs from h to 1 through coverage weighted by the ramp's alpha.
void passSelfShadow(vec3 position, float furLength, float height)
{
    vShadowLength = furLength * length(uModelLinear * safeNormalize(gNormal, vec3(0.0, 0.0, 1.0)));
    float climb = 1.0 - height;
    vShadowPathA = vec4(alphaMoments(height, 0.5 * climb), climb);
    vShadowPathB = alphaMoments(height + 0.5 * climb, 0.5 * climb);
}
#endif
#endif

// sum c_i Y_i(n): the real SH basis, bands 0-2.
vec3 ambientAt(vec3 n)
{
    return uAmbientSH[0] * 0.282094791773878 +
           (uAmbientSH[1] * n.y + uAmbientSH[2] * n.z + uAmbientSH[3] * n.x) * 0.488602511902920 +
           (uAmbientSH[4] * (n.x * n.y) + uAmbientSH[5] * (n.y * n.z) + uAmbientSH[7] * (n.x * n.z)) *
               1.092548430592079 +
           uAmbientSH[6] * (0.315391565252520 * (3.0 * n.z * n.z - 1.0)) +
           uAmbientSH[8] * (0.546274215296040 * (n.x * n.x - n.y * n.y));
}

// The per-vertex part of the lighting for a vertex at `position` (relative
// to the mesh origin, model space) whose strand runs along `tangent` (model
// space) at height h.
void passLighting(vec3 position, vec3 tangent, float height)
{
    vec3 n = safeNormalize(uNormalMatrix * gNormal, vec3(0.0, 0.0, 1.0));
    vOcclusion = 1.0 - uOcclusion * heightWeight(1.0 - height, uOcclusionCurve);
    vec3 light = vec3(0.0);
#ifdef FUR_LIGHT_SHARES
    vLightDiffuse = vec4(0.0);
    vShadowPoint = uModelLinear * position;
    vShadowNormal = uNormalMatrix * gNormal;
#endif
#ifdef FUR_SHADOW_MAP
    vShadowHeight = 0.0; // the shells' own vertex shaders raise it
    vCoatAbove = 0.0;    // ... and set the coat above them (the base's in base.vert)
#endif
#ifdef FUR_SHELLS
    vec3 t = safeNormalize(uModelLinear * tangent, n);
    vec3 v = safeNormalize(uEyeFromOrigin - uModelLinear * position, n);
    vec3 primaryT = safeNormalize(t + uPrimaryShift * n, t);
    vec3 secondaryT = safeNormalize(t + uSecondaryShift * n, t);
    vec3 rim = vec3(0.0);
#if defined(FUR_LOBES) && FUR_LIGHTS > 0
    vLobeCosA = vec4(0.0);
#if FUR_LIGHTS > 2
    vLobeCosB = vec4(0.0);
#endif
#endif
    for (int i = 0; i < FUR_LIGHTS; ++i) {
        vec3 l = uLightDirection[i];
        float tl = dot(t, l);
        float kajiyaKay = sqrt(max(1.0 - tl * tl, 0.0));
        float wrapped = clamp((dot(n, l) + uWrap) / (1.0 + uWrap), 0.0, 1.0);
        float diffuse = mix(kajiyaKay, wrapped, uNormalBlend);
#ifdef FUR_LIGHT_SHARES
        setLightDiffuse(i, diffuse); // fur.frag shadows it
#else
        light += uLightRadiance[i] * diffuse;
#endif
#ifdef FUR_RIM
        rim += uLightRadiance[i] * heightWeight(max(-dot(l, v), 0.0), uRimFocus);
#endif
#if defined(FUR_LOBES) && FUR_LIGHTS > 0
        vec3 h = safeNormalize(l + v, n);
        setLobeCos(i, vec2(dot(primaryT, h), dot(secondaryT, h)));
#endif
    }
#ifdef FUR_RIM
    vRim = rim * uRimColour * heightWeight(max(1.0 - abs(dot(n, v)), 0.0), uRimPower);
#endif
#else
    for (int i = 0; i < FUR_LIGHTS; ++i) {
        float lambert = max(dot(n, uLightDirection[i]), 0.0);
#ifdef FUR_LIGHT_SHARES
        setLightDiffuse(i, lambert); // fur.frag shadows it
#else
        light += uLightRadiance[i] * lambert;
#endif
    }
#endif
    vDiffuse = light + ambientAt(n);
}
#endif
