// The hair shading model's per-vertex part (FUR_LIT, docs/shading.md):
// diffuse, ambient, rim and the lobes' cosines for the fragment shader;
// FUR_LIGHTS the stage's light count, FUR_LOBES and FUR_RIM when those
// terms are on (a strength above 0). The base pass: Lambert and ambient.

#include "vertex_common.glsl"

#ifdef FUR_LIT
#ifndef FUR_LIGHTS
#define FUR_LIGHTS 0 // the stage's light count, a variant: no loop over absent lights
#endif
// Light that multiplies the albedo: strands' diffuse (base: Lambert) plus
// the ambient, per vertex (docs/shading.md, "Where each term is evaluated").
out vec3 vDiffuse;
FUR_PER_SHELL out float vOcclusion; // 1 - occlusion (1 - h)^curve for the drawn shell (base: h = 0)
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
        light += uLightRadiance[i] * mix(kajiyaKay, wrapped, uNormalBlend);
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
    for (int i = 0; i < FUR_LIGHTS; ++i)
        light += uLightRadiance[i] * max(dot(n, uLightDirection[i]), 0.0);
#endif
    vDiffuse = light + ambientAt(n);
}
#endif
