#version 330 core
// Shell fur fragment shader: diffuse times the ramp colour, alpha masked by
// the strand map (the original demo's .r), optionally opacity-corrected; or,
// for a drawn shell standing for several authored ones, their composite.
// Variant defines: FUR_SHELLS, FUR_OPACITY_CORRECTION, FUR_SHELL_GROUPS,
// FUR_LIT (the hair model, docs/shading.md) with FUR_MASK_STRAND or
// FUR_MASK_NOISE for its secondary lobe's mask.

in vec2 vUv;
in vec4 vColour;

uniform sampler2D uDiffuse;
#ifdef FUR_SHELLS
uniform sampler2D uAlphaMap;
#ifdef FUR_OPACITY_CORRECTION
uniform float uOpacityExponent; // N / M
#endif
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
#ifdef FUR_LIT
uniform int uAuthored; // N: authored shell j lies at height j / N
#endif
noperspective in vec2 vGroupSpan;
#endif
#endif

out vec4 fragColour;

#ifdef FUR_LIT
const int kMaxLights = 4;
uniform int uLightCount;
uniform vec3 uLightDirection[kMaxLights]; // world space, unit, towards the light
uniform vec3 uLightRadiance[kMaxLights];  // colour x intensity
uniform float uOcclusion;
uniform float uOcclusionCurve;
in vec3 vNormal;
in vec3 vTangent;
in vec3 vToEye;
in vec3 vAmbient;
flat in float vHeight;

vec3 safeNormalize(vec3 v, vec3 fallback)
{
    float l = dot(v, v);
    return l > 1e-20 ? v * inversesqrt(l) : fallback;
}

// x^e for x >= 0 with 0^0 = 1 (GLSL leaves pow(0, e) undefined).
float powNonNegative(float x, float e)
{
    return e > 0.0 ? (x > 0.0 ? pow(x, e) : 0.0) : 1.0;
}

// Light and ambient darken towards the root: 1 - occlusion (1 - h)^curve.
float occlusionAt(float h)
{
    return 1.0 - uOcclusion * powNonNegative(1.0 - h, uOcclusionCurve);
}

#ifdef FUR_SHELLS
uniform float uNormalBlend;
uniform float uWrap;
uniform vec3 uPrimaryColour; // colour x strength
uniform float uPrimaryExponent;
uniform float uPrimaryShift;
uniform vec3 uSecondaryColour;
uniform float uSecondaryExponent;
uniform float uSecondaryShift;
uniform vec3 uRimColour; // colour x strength
uniform float uRimPower;
uniform float uRimFocus;
#ifdef FUR_MASK_NOISE
uniform float uMaskScale;
uniform uint uMaskSeed;

// A lattice value in [0, 1) from an integer hash of the cell and the seed.
float latticeValue(ivec2 cell)
{
    uint h = uint(cell.x) * 0x8da6b343u ^ uint(cell.y) * 0xd8163841u ^ uMaskSeed * 0xcb1ab31fu;
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    h *= 0x846ca68bu;
    h ^= h >> 16;
    return float(h >> 8) * (1.0 / 16777216.0);
}

// Value noise: lattice values blended with smoothstep weights.
float maskNoise(vec2 uv)
{
    vec2 p = uv * uMaskScale;
    vec2 cellFloor = floor(p);
    vec2 f = p - cellFloor;
    f = f * f * (3.0 - 2.0 * f);
    ivec2 c = ivec2(cellFloor);
    float a = mix(latticeValue(c), latticeValue(c + ivec2(1, 0)), f.x);
    float b = mix(latticeValue(c + ivec2(0, 1)), latticeValue(c + ivec2(1, 1)), f.x);
    return mix(a, b, f.y);
}
#endif

// A Scheuermann lobe: smoothstep(-1, 0, T'.H) sin(T', H)^e, with
// sin^e = (1 - (T'.H)^2)^(e/2).
float specularLobe(vec3 shifted, vec3 h, float exponent)
{
    float th = dot(shifted, h);
    return smoothstep(-1.0, 0.0, th) * powNonNegative(max(1.0 - th * th, 0.0), 0.5 * exponent);
}

// What the stage's lights give a strand fragment, before the albedo and
// the occlusion: colour = occlusion (albedo (diffuse + ambient + tinted) + specular).
struct StrandLight {
    vec3 diffuse;
    vec3 tinted;   // the secondary lobe: multiplied by the albedo
    vec3 specular; // the primary lobe and the rim: in the light's colour
};

StrandLight lightStrand(float mask)
{
    vec3 n = safeNormalize(vNormal, vec3(0.0, 0.0, 1.0));
    vec3 t = safeNormalize(vTangent, n);
    vec3 v = safeNormalize(vToEye, n);
    vec3 primaryT = safeNormalize(t + uPrimaryShift * n, t);
    vec3 secondaryT = safeNormalize(t + uSecondaryShift * n, t);
    float rimView = powNonNegative(1.0 - abs(dot(n, v)), uRimPower);
    vec3 diffuse = vec3(0.0), primary = vec3(0.0), secondary = vec3(0.0), rim = vec3(0.0);
    for (int i = 0; i < uLightCount; ++i) {
        vec3 l = uLightDirection[i];
        vec3 e = uLightRadiance[i];
        float tl = dot(t, l);
        float kajiyaKay = sqrt(max(1.0 - tl * tl, 0.0));
        float wrapped = clamp((dot(n, l) + uWrap) / (1.0 + uWrap), 0.0, 1.0);
        diffuse += e * mix(kajiyaKay, wrapped, uNormalBlend);
        vec3 h = safeNormalize(l + v, n);
        primary += e * specularLobe(primaryT, h, uPrimaryExponent);
        secondary += e * specularLobe(secondaryT, h, uSecondaryExponent);
        rim += e * powNonNegative(max(-dot(l, v), 0.0), uRimFocus);
    }
    return StrandLight(diffuse, secondary * uSecondaryColour * mask,
                       primary * uPrimaryColour + rim * (rimView * uRimColour));
}

float secondaryMask()
{
#if defined(FUR_MASK_STRAND)
    return texture(uAlphaMap, vUv).r;
#elif defined(FUR_MASK_NOISE)
    return maskNoise(vUv);
#else
    return 1.0;
#endif
}

vec3 litStrand(vec3 albedo, StrandLight light, float h)
{
    return occlusionAt(h) * (albedo * (light.diffuse + vAmbient + light.tinted) + light.specular);
}
#else
// The base mesh: Lambert of its own colour, occluded as the root.
vec3 litBase(vec3 albedo)
{
    vec3 n = safeNormalize(vNormal, vec3(0.0, 0.0, 1.0));
    vec3 direct = vec3(0.0);
    for (int i = 0; i < uLightCount; ++i)
        direct += uLightRadiance[i] * max(dot(n, uLightDirection[i]), 0.0);
    return occlusionAt(0.0) * albedo * (direct + vAmbient);
}
#endif
#endif

#ifdef FUR_SHELL_GROUPS
vec4 shellGroup()
{
    vec2 uvDx = dFdx(vUv);
    vec2 uvDy = dFdy(vUv);
    vec2 uvStep = vec2(0.0);
    if (vGroupEnd - vGroupBegin > 1)
        uvStep = (uvDx * vGroupSpan.x + uvDy * vGroupSpan.y) / float(vGroupEnd - 1 - vGroupBegin);
    vec3 premultiplied = vec3(0.0);
    float alpha = 0.0;
#ifdef FUR_LIT
    StrandLight light = lightStrand(secondaryMask());
#endif
    // Inner first, as instances are drawn. Shell j lies (end - 1 - j) steps
    // in: what it shows here is the texel that many steps back along the span.
    // The loop's bounds are flat, the same for a whole primitive and so for
    // every 2x2 quad: texture()'s implicit derivatives stay defined (and
    // cost less than textureGrad on llvmpipe).
    for (int j = vGroupBegin; j < vGroupEnd; ++j) {
        vec2 uv = vUv - uvStep * float(vGroupEnd - 1 - j);
        // As one authored shell's fragment: diffuse * ramp, alpha times the
        // mask, each clamped only at the end.
        vec4 c = texture(uDiffuse, uv) * uShellColour[j];
#ifdef FUR_LIT
        c.rgb = litStrand(c.rgb, light, float(j) / float(uAuthored));
#endif
        float a = clamp(c.a * texture(uAlphaMap, uv).r, 0.0, 1.0);
        premultiplied = clamp(c.rgb, 0.0, 1.0) * a + premultiplied * (1.0 - a);
        alpha = a + alpha * (1.0 - a);
    }
    return vec4(alpha > 0.0 ? premultiplied / alpha : vec3(0.0), alpha);
}
#endif

void main()
{
#ifdef FUR_SHELL_GROUPS
    vec4 colour = shellGroup();
#else
    vec4 colour = texture(uDiffuse, vUv) * vColour;
#ifdef FUR_SHELLS
    colour.a *= texture(uAlphaMap, vUv).r;
#ifdef FUR_LIT
    colour.rgb = litStrand(colour.rgb, lightStrand(secondaryMask()), vHeight);
#endif
#elif defined(FUR_LIT)
    colour.rgb = litBase(colour.rgb);
#endif
#ifdef FUR_OPACITY_CORRECTION
    // M shells drawn for N authored keep the look of N: 1 - (1 - a)^(N/M).
    // a is clamped first, so a = 1 gives pow(0, k > 0) = 0, never NaN.
    float a = clamp(colour.a, 0.0, 1.0);
    colour.a = 1.0 - pow(1.0 - a, uOpacityExponent);
#endif
#endif
    // What an 8-bit target does to blend inputs anyway; done here so a float
    // target (the benchmark's many-shell reference) blends the same values.
    fragColour = clamp(colour, 0.0, 1.0);
}
