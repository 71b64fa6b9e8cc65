#version 330 core
// Shell fur vertex shader (the original WebGL 2 demo's maths, docs/design.md, "The original demo").
// Variant defines, inserted after #version by the renderer:
//   FUR_SHELLS         the shell pass (otherwise the base mesh pass)
//   FUR_WIND           the demo's sway and the directional bend
//   FUR_LENGTH_VERTEX  per-vertex length factors from attribute 3
//   FUR_LENGTH_TEXTURE length factors from the length map at the vertex UV
//   FUR_LENGTH_MESH_UV ... at the mesh's own UV, not the tiled one (a painted map)
//   FUR_SHELL_GROUPS   M < N: each drawn shell stands for a group of the
//                      authored shells, composited in the fragment shader
//   FUR_PREFILTERED    M < N (instead of FUR_SHELL_GROUPS): each drawn shell
//                      is its group's prefiltered layer, at the group's mean
//                      height (fur/render/prefiltered_shells.hpp)
//   FUR_PREFILTERED_STACK M (with FUR_PREFILTERED) one drawn shell, at the
//                      fur's mean height, reads all M layers along the
//                      view ray: the triangles drawn once
//   FUR_LIT            the hair shading model under the stage's lights
//                      (docs/shading.md): diffuse, ambient, rim and the
//                      lobes' cosines per vertex; FUR_LIGHTS the stage's
//                      light count, FUR_LOBES and FUR_RIM when those terms
//                      are on (a strength above 0)
//   FUR_SKIN           the pose's palette skins positions and normals
//                      (attributes 4-7, buffer texture uPalette)
//   FUR_MORPH          the pose's morph weights add target deltas first
//                      (attribute 8, buffer textures uMorphDeltas/Weights)
//   FUR_MOTION         (shells, with FUR_SKIN or FUR_MORPH) strands bend
//                      against the surface's motion from the past pose
//   FUR_GROOM          (shells) the direction map and gravity bend the
//                      strand, its length kept (attribute 9, uDirectionMap)
//   FUR_BARE           (base pass, with FUR_LIT) a part without fur: its
//                      material's base colour (uDiffuse, FUR_MESH_COLOUR in
//                      fur.frag), Lambert and ambient lit
//   FUR_HIDDEN_SHELL_CULL (shells, not fins) clips the shells of surface
//                      turned well away from the eye: hidden behind a
//                      closed mesh (fur/render/hidden_shells.hpp)
//   FUR_FINS           (with FUR_SHELLS, never FUR_SHELL_GROUPS) the fin
//                      pass: vertices from uFinTipFirst on are copies standing
//                      at a fin's tip (gl/gpu_fins.hpp), each corner placed
//                      as a shell at height 0 or 1, faded by (1 - |N.V|)^fade

#ifdef FUR_FINS
#define FUR_PER_SHELL smooth // a fin spans every height: the per-shell values vary on it
#else
#define FUR_PER_SHELL flat
#endif

layout(location = 0) in vec3 aPosition; // relative to the mesh's bounds centre
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aUv;
layout(location = 3) in float aLength;
#ifdef FUR_SKIN
layout(location = 4) in uvec4 aJoints0; // palette entries
layout(location = 5) in uvec4 aJoints1;
layout(location = 6) in vec4 aWeights0; // sum 1 over both, or all 0: not skinned
layout(location = 7) in vec4 aWeights1;
// Per entry six texels: the rows of its 3x4 transform (mesh origin to mesh
// origin, composed in double), then the rows of its normal matrix.
uniform samplerBuffer uPalette;
#endif
#ifdef FUR_MORPH
layout(location = 8) in uvec3 aMorph; // first delta, first weight, count
uniform samplerBuffer uMorphDeltas;   // per delta two texels: position, normal
uniform samplerBuffer uMorphWeights;
#endif

// The vertex in this pose (as stored without FUR_SKIN/FUR_MORPH): every
// use of the position and normal below reads these.
vec3 gPosition;
vec3 gNormal;

uniform mat4 uModelViewProjection; // composed in double, eye-relative, then rounded
uniform float uMeshToFur;          // 1 / FrameParams::furScale: mesh units to preset units
uniform vec2 uUvScale;
uniform vec2 uUvOffset;

// Colour ramp: stops sorted by position on the CPU.
const int kMaxStops = 16;
uniform int uRampCount;
uniform int uRampMode; // 0 linear, 1 constant, 2 smooth
uniform float uRampPosition[kMaxStops];
uniform vec4 uRampColour[kMaxStops];

#ifdef FUR_SHELLS
uniform float uShellSpacing; // thickness * N / M: the authored fur length over M shells
uniform float uShellCount;   // M, the shells drawn
uniform int uFirstShell;     // added to gl_InstanceID (0 for the single instanced draw)
uniform float uLengthScale;
#ifdef FUR_WIND
uniform float uPhase;        // 2 pi * wave time in [0,1), wrapped on the CPU in double
uniform float uWaveScale;    // wave scale with the gust applied
uniform vec3 uBend;          // wind direction * strength * gust, model space
#endif
#if defined(FUR_WIND) || defined(FUR_MOTION) || defined(FUR_GROOM)
uniform float uStiffness;    // the bends' weight: pow(h, stiffness)
#endif
#ifdef FUR_GROOM
// Grooming (docs/grooming.md): the strand is a curve of unit direction
// integrated from the root, so bends keep its length.
layout(location = 9) in vec4 aTangent; // xyz along +u, w the handedness
uniform sampler2D uDirectionMap;       // red along +T, green along +B, 0.5 = none; the mesh's UVs
uniform float uGroomAngle;             // strength x pi / 2: a full-length vector's turn at the tip
uniform float uGroomProfile;           // the turn grows as h^profile
uniform vec3 uGravity;                 // unit, the model's (mesh) space
uniform float uGravityStrength;        // the fraction of the way to it at the tip
const int kGroomSteps = 8;             // midpoint rule over the strand
vec3 gTangent;                         // posed, orthogonal to gNormal
vec3 gGroomDirection;                  // the map's direction in the tangent plane (unit)
float gGroomTip;                       // the turn at the tip, radians
#endif
#ifdef FUR_MOTION
uniform float uMotionScale;   // -strength / the sample interval: displacement to bend
uniform float uMotionMaxBend; // preset units
uniform int uPaletteSize;     // the past pose's entries follow the current pose's
uniform int uMorphWeightCount; // ... and its weights the current weights
vec3 gMotionBend;             // the strand's lag behind the surface, preset units
#endif
#ifdef FUR_LENGTH_TEXTURE
uniform sampler2D uLengthMap;
#endif
#endif

out vec2 vUv;
out vec4 vColour;
#if defined(FUR_SHELLS) && (defined(FUR_FINS) || (defined(FUR_STRAND_SHAPE) && !defined(FUR_SHELL_GROUPS)))
FUR_PER_SHELL out float vHeight; // the shell's height, for the strand's shape (fur.frag)
#endif
#ifdef FUR_HIDDEN_SHELL_CULL
#ifndef FUR_LIT
uniform mat3 uModelLinear;   // as in the lit variant below: the view direction
uniform mat3 uNormalMatrix;
uniform vec3 uEyeFromOrigin;
#endif
// c of n.v < -c for this vertex: 0.5, more where its normal leans off its
// faces (fur/render/hidden_shells.hpp, hiddenShellClipFacing)
layout(location = 10) in float aHiddenFacing;
#endif
#ifdef FUR_FINS
uniform int uFinTipFirst; // the first tip vertex: the mesh's vertex count
uniform float uFinFade;   // the exponent on 1 - |N.V|
out float vFinFade;
#ifndef FUR_LIT
uniform mat3 uModelLinear;   // as in the lit variant below: the view direction for the fade
uniform mat3 uNormalMatrix;
uniform vec3 uEyeFromOrigin;
#endif
#endif

vec3 safeNormalize(vec3 v, vec3 fallback)
{
    float l = dot(v, v);
    return l > 1e-20 ? v * inversesqrt(l) : fallback;
}

// pow(h, s) for h >= 0 with pow(0, 0) = 1: GLSL leaves pow(0, 0) undefined.
// The bend's weight at height h, and the lighting's powers of [0, 1] values.
float heightWeight(float h, float s)
{
    return s > 0.0 ? pow(h, s) : 1.0;
}
#ifdef FUR_LIT
#ifndef FUR_LIGHTS
#define FUR_LIGHTS 0 // the stage's light count, a variant: no loop over absent lights
#endif
const int kMaxLights = 4;
uniform mat3 uModelLinear;   // the model matrix's linear part: model directions to world
uniform mat3 uNormalMatrix;  // its inverse transpose: model normals to world
uniform vec3 uEyeFromOrigin; // the eye minus the mesh origin, world space (composed in double)
uniform vec3 uAmbientSH[9];  // irradiance / pi, bands 0-2 (fur/lighting/spherical_harmonics.hpp)
uniform vec3 uLightDirection[kMaxLights]; // world space, unit, towards the light
uniform vec3 uLightRadiance[kMaxLights];  // colour x intensity
uniform float uOcclusion;
uniform float uOcclusionCurve;
// Light that multiplies the albedo: strands' diffuse (base: Lambert) plus
// the ambient, per vertex (docs/shading.md, "Where each term is evaluated").
out vec3 vDiffuse;
FUR_PER_SHELL out float vOcclusion; // 1 - occlusion (1 - h)^curve for the drawn shell (base: h = 0)
#ifdef FUR_SHELLS
uniform float uNormalBlend;
uniform float uWrap;
uniform float uPrimaryShift;
uniform float uSecondaryShift;
uniform vec3 uRimColour; // colour x strength
uniform float uRimPower;
uniform float uRimFocus;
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
#if defined(FUR_SHELL_GROUPS) || defined(FUR_PREFILTERED)
uniform int uAuthored;          // N
uniform float uAuthoredSpacing; // thickness: authored shell j lies (j + 1) x it out
uniform vec2 uViewportHalf;     // viewport size / 2 in pixels
noperspective out vec2 vGroupSpan; // window pixels from the group's outermost shell to its innermost
#endif
#ifdef FUR_PREFILTERED
flat out float vPrefilteredLayer; // the drawn shell: its layer of the 2D array
#endif
#ifdef FUR_SHELL_GROUPS
flat out int vGroupBegin;       // the authored shells this drawn shell stands for
flat out int vGroupEnd;
#endif


#ifdef FUR_SKIN
void addInfluence(inout vec3 p, inout vec3 n, uint entry, float weight, vec3 position, vec3 normal,
                  int paletteBase)
{
    if (weight <= 0.0)
        return;
    int t = (int(entry) + paletteBase) * 6;
    vec4 p4 = vec4(position, 1.0);
    p += weight * vec3(dot(texelFetch(uPalette, t), p4), dot(texelFetch(uPalette, t + 1), p4),
                       dot(texelFetch(uPalette, t + 2), p4));
    n += weight * vec3(dot(texelFetch(uPalette, t + 3).xyz, normal), dot(texelFetch(uPalette, t + 4).xyz, normal),
                       dot(texelFetch(uPalette, t + 5).xyz, normal));
}
#endif

// The vertex in one pose: morph targets first (in bound space), then
// skinning (glTF §3.7.3); that pose's palette starts at entry
// `paletteBase` and its weights at `weightBase` (0 for the current pose).
void posed(int paletteBase, int weightBase, out vec3 p, out vec3 n)
{
    p = aPosition;
    n = aNormal;
#ifdef FUR_MORPH
    for (uint k = 0u; k < aMorph.z; ++k) {
        float w = texelFetch(uMorphWeights, int(aMorph.y + k) + weightBase).r;
        if (w != 0.0) {
            int d = int(aMorph.x + k) * 2;
            p += w * texelFetch(uMorphDeltas, d).xyz;
            n += w * texelFetch(uMorphDeltas, d + 1).xyz;
        }
    }
#endif
#ifdef FUR_SKIN
    // A vertex with no weight is not skinned: it stays as it is.
    if (dot(aWeights0, vec4(1.0)) + dot(aWeights1, vec4(1.0)) > 0.0) {
        vec3 sp = vec3(0.0);
        vec3 sn = vec3(0.0);
        addInfluence(sp, sn, aJoints0.x, aWeights0.x, p, n, paletteBase);
        addInfluence(sp, sn, aJoints0.y, aWeights0.y, p, n, paletteBase);
        addInfluence(sp, sn, aJoints0.z, aWeights0.z, p, n, paletteBase);
        addInfluence(sp, sn, aJoints0.w, aWeights0.w, p, n, paletteBase);
        addInfluence(sp, sn, aJoints1.x, aWeights1.x, p, n, paletteBase);
        addInfluence(sp, sn, aJoints1.y, aWeights1.y, p, n, paletteBase);
        addInfluence(sp, sn, aJoints1.z, aWeights1.z, p, n, paletteBase);
        addInfluence(sp, sn, aJoints1.w, aWeights1.w, p, n, paletteBase);
        p = sp;
        n = sn;
    }
#endif
}

#if defined(FUR_GROOM) && defined(FUR_SKIN)
// The tangent goes with the surface: the palette's linear part.
vec3 skinnedTangent(vec3 t)
{
    if (dot(aWeights0, vec4(1.0)) + dot(aWeights1, vec4(1.0)) <= 0.0)
        return t;
    vec3 sum = vec3(0.0);
    uvec4 j[2] = uvec4[2](aJoints0, aJoints1);
    vec4 w[2] = vec4[2](aWeights0, aWeights1);
    for (int s = 0; s < 2; ++s)
        for (int k = 0; k < 4; ++k)
            if (w[s][k] > 0.0) {
                int e = int(j[s][k]) * 6;
                sum += w[s][k] * vec3(dot(texelFetch(uPalette, e).xyz, t), dot(texelFetch(uPalette, e + 1).xyz, t),
                                      dot(texelFetch(uPalette, e + 2).xyz, t));
            }
    return sum;
}
#endif

void deform()
{
    vec3 p, n;
    posed(0, 0, p, n);
#ifdef FUR_MOTION
    // The surface's displacement over the sample interval, in preset units,
    // turned into a bend against it and limited in length.
    vec3 pastP, pastN;
    posed(uPaletteSize, uMorphWeightCount, pastP, pastN);
    vec3 bend = (p - pastP) * (uMeshToFur * uMotionScale);
    float bendLength = length(bend);
    gMotionBend = bendLength > uMotionMaxBend ? bend * (uMotionMaxBend / bendLength) : bend;
#endif
    gPosition = p * uMeshToFur; // exact for a scale of 1
#if defined(FUR_SKIN) || defined(FUR_MORPH)
    gNormal = safeNormalize(n, aNormal);
#else
    gNormal = n; // stored unit length: a static mesh draws exactly as before poses existed
#endif
#ifdef FUR_GROOM
    vec3 t = aTangent.xyz;
#ifdef FUR_SKIN
    t = skinnedTangent(t);
#endif
    // Orthogonal to the posed normal (morph targets move normals, not
    // tangents; Gram-Schmidt puts it back in the tangent plane).
    vec3 fallback = abs(gNormal.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0);
    gTangent = safeNormalize(t - gNormal * dot(gNormal, t), safeNormalize(cross(gNormal, cross(fallback, gNormal)), fallback));
    vec3 bitangent = cross(gNormal, gTangent) * (aTangent.w < 0.0 ? -1.0 : 1.0);
    // Within 1.5/255 of 0.5 is no bend: 8-bit files cannot hold 0.5 (128 is
    // 0.502) nor 16-bit ones exactly, and a strand straight against gravity
    // falls whichever way the least bend tilts it. Beyond, the band shrinks
    // each component continuously (docs/grooming.md).
    vec2 m = textureLod(uDirectionMap, aUv, 0.0).rg * 2.0 - 1.0;
    const float kNeutral = 1.5 / 255.0;
    m = sign(m) * max(abs(m) - kNeutral, 0.0) / (1.0 - kNeutral);
    float magnitude = min(length(m), 1.0);
    gGroomDirection = magnitude > 0.0 ? normalize(m.x * gTangent + m.y * bitangent) : gTangent;
    gGroomTip = uGroomAngle * magnitude;
#endif
}

vec4 sampleRamp(float t)
{
    if (t < uRampPosition[0])
        return uRampColour[0];
    int last = uRampCount - 1;
    if (t >= uRampPosition[last])
        return uRampColour[last];
    // First stop above t; coincident stops are skipped as on the CPU.
    int b = 1;
    while (b < last && !(t < uRampPosition[b]))
        ++b;
    int a = b - 1;
    if (uRampMode == 1)
        return uRampColour[a];
    float f = (t - uRampPosition[a]) / (uRampPosition[b] - uRampPosition[a]);
    if (uRampMode == 2)
        f = f * f * (3.0 - 2.0 * f);
    return mix(uRampColour[a], uRampColour[b], f);
}


#ifdef FUR_SHELLS
#ifdef FUR_WIND
// The original demo's sway at the root's position, per unit of wave scale
// (docs/design.md, "The original demo"): the one place its formula is written.
vec3 sway()
{
    vec3 p = gPosition;
    return vec3(sin(uPhase + (p.x + p.y + p.z) * 0.1376), cos(uPhase + (p.x - p.y + p.z) * 0.3726),
                sin(uPhase + (p.x + p.y - p.z) * 0.2546));
}

// The wind's displacement per unit of bend weight: the sway and the
// directional bend.
vec3 windOffset()
{
    return sway() * uWaveScale + uBend;
}
#endif

#ifdef FUR_GROOM
// The strand's unit direction at height s (fraction of its length): the
// normal turned towards the map's direction by gGroomTip s^profile, then
// towards gravity by strength s^stiffness of the angle left to it.
vec3 strandDirection(float s)
{
    float a = gGroomTip * heightWeight(s, uGroomProfile);
    vec3 d = cos(a) * gNormal + sin(a) * gGroomDirection;
    float pull = uGravityStrength * heightWeight(s, uStiffness);
    if (pull > 0.0) {
        float c = clamp(dot(d, uGravity), -1.0, 1.0);
        // Towards gravity in the plane of d and gravity; straight against it,
        // the plane is undefined: the strand falls over its tangent.
        vec3 towards = safeNormalize(uGravity - d * c, gTangent);
        float turn = pull * acos(c);
        d = cos(turn) * d + sin(turn) * towards;
    }
    return d;
}

// The root-to-point offset at fraction u of a strand furLength long: the
// integral of its direction (midpoint rule), so its length is kept.
vec3 groomedOffset(float u, float furLength)
{
    vec3 sum = vec3(0.0);
    for (int k = 0; k < kGroomSteps; ++k)
        sum += strandDirection((float(k) + 0.5) / float(kGroomSteps) * u);
    return sum * (u * furLength / float(kGroomSteps));
}
#endif

// A shell vertex f along the strand (mesh units; along the normal when not
// groomed) of a strand furLength long, swayed and bent for its height
// coefficient.
vec3 shellPosition(float f, float layerCoeff, float hairLength, float furLength)
{
#ifdef FUR_GROOM
    // A strand of length 0 (a length map's 0) stays at its root.
    vec3 vertex = gPosition + (furLength > 0.0 ? groomedOffset(f / furLength, furLength) : vec3(0.0));
#else
    vec3 vertex = gPosition + gNormal * f;
#endif
#ifdef FUR_WIND
    float weight = heightWeight(layerCoeff, uStiffness) * hairLength;
    vertex += sway() * (uWaveScale * weight);
    vertex += uBend * weight;
#endif
#ifdef FUR_MOTION
    vertex += gMotionBend * (heightWeight(layerCoeff, uStiffness) * hairLength);
#endif
    return vertex;
}

#ifdef FUR_LIT
// The strand's direction at height h: d shellPosition / dh, where the
// normal offset (groomed: the strand's direction at the shell's fraction u
// of its length) grows by furLength over h in [0, 1] and the bend by
// hairLength d(h^k)/dh. For k < 1 that derivative is infinite at the root,
// so the whole is scaled by h^(1 - k) there (a direction; its length does
// not matter).
vec3 strandTangent(float h, float u, float hairLength, float furLength)
{
#ifdef FUR_GROOM
    vec3 t = strandDirection(u) * furLength; // u: the shell's fraction of the strand
#else
    vec3 t = gNormal * furLength;
#endif
#if defined(FUR_WIND) || defined(FUR_MOTION)
    // The bends per unit of weight: wind and motion share the stiffness.
    vec3 bend = vec3(0.0);
#ifdef FUR_WIND
    bend += windOffset();
#endif
#ifdef FUR_MOTION
    bend += gMotionBend;
#endif
    float k = uStiffness;
    if (k >= 1.0)
        t += bend * (hairLength * k * heightWeight(h, k - 1.0));
    else if (k > 0.0)
        t = t * heightWeight(h, 1.0 - k) + bend * (hairLength * k);
#endif
    return t;
}
#endif
#endif

#if defined(FUR_SHELL_GROUPS) || defined(FUR_PREFILTERED)
// First authored shell of drawn shell k's group: ceil(k N / M) (shell_groups.hpp).
int groupBegin(int k)
{
    int drawn = int(uShellCount);
    return (k * uAuthored + drawn - 1) / drawn;
}

// Authored shell j (or a height between two) as the demo places it:
// (j + 1) x the authored spacing out, with the coefficient j / N.
vec3 authoredShellPosition(float j, float hairLength)
{
    float authored = float(uAuthored);
    float spacing = uAuthoredSpacing * hairLength;
    return shellPosition((j + 1.0) * spacing, j / authored, hairLength, authored * spacing);
}

// Window pixels from clip position `outer` to `inner`; zero where either
// is behind the eye.
vec2 windowSpan(vec4 outer, vec4 inner)
{
    return outer.w > 0.0 && inner.w > 0.0 ? (inner.xy / inner.w - outer.xy / outer.w) * uViewportHalf
                                          : vec2(0.0);
}
#endif

#ifdef FUR_HIDDEN_SHELL_CULL
// Clipped where n.v < -aHiddenFacing: the base normal against the direction
// from the base to the eye, so a shell's bend or height changes nothing.
// The clip interpolates the distance linearly over the triangle, cutting
// it along that line.
void clipHiddenShell()
{
    vec3 n = safeNormalize(uNormalMatrix * gNormal, vec3(0.0, 0.0, 1.0));
    vec3 v = safeNormalize(uEyeFromOrigin - uModelLinear * gPosition, n);
    gl_ClipDistance[0] = dot(n, v) + aHiddenFacing;
}
#endif

void main()
{
    deform();
    vUv = aUv * uUvScale + uUvOffset;
#ifdef FUR_SHELLS
    int shellIndex = gl_InstanceID + uFirstShell;
    float hairLength = uLengthScale;
#ifdef FUR_LENGTH_VERTEX
    hairLength *= aLength;
#endif
#ifdef FUR_LENGTH_TEXTURE
#ifdef FUR_LENGTH_MESH_UV
    hairLength *= textureLod(uLengthMap, aUv, 0.0).r; // a painted map: one value per place
#else
    hairLength *= textureLod(uLengthMap, vUv, 0.0).r;
#endif
#endif
#if defined(FUR_FINS)
    // A fin's corner: the vertex at the root, its copy at the tip where the
    // outermost shell puts it (the fur's full length, its coefficient
    // (M - 1) / M), each placed as a shell there.
    float height = gl_VertexID >= uFinTipFirst ? 1.0 : 0.0;
    float layer = height * (uShellCount - 1.0) / uShellCount;
    float furLength = uShellCount * uShellSpacing * hairLength;
    vColour = sampleRamp(layer);
    vHeight = layer;
    vec3 vertex = shellPosition(height * furLength, layer, hairLength, furLength);
    gl_Position = uModelViewProjection * vec4(vertex, 1.0);
    // Root and tip fade alike: by the surface's normal at the root.
    vec3 n = safeNormalize(uNormalMatrix * gNormal, vec3(0.0, 0.0, 1.0));
    vec3 v = safeNormalize(uEyeFromOrigin - uModelLinear * gPosition, n);
    vFinFade = heightWeight(max(1.0 - abs(dot(n, v)), 0.0), uFinFade);
#ifdef FUR_LIT
    // The offset grows by furLength M / (M - 1) over the coefficient.
    passLighting(vertex, strandTangent(layer, height, hairLength, furLength * uShellCount / max(uShellCount - 1.0, 1.0)),
                 layer);
#endif
#elif defined(FUR_PREFILTERED)
    // Drawn shell k is its group [begin, end) seen along the normal: placed
    // at the group's mean height, as its authored shells j at (j + 1)
    // spacings with the coefficient j / N average (the least parallax to
    // any of them).
#ifdef FUR_PREFILTERED_STACK
    // The one drawn shell stands for the whole fur, at its mean height,
    // where one prefiltered shell would (fur.frag walks the span to each
    // layer and filters by each group's share).
    int begin = 0;
    int end = uAuthored;
#else
    int begin = groupBegin(shellIndex);
    int end = groupBegin(shellIndex + 1);
#endif
    // The window span the group's authored shells cover (fur.frag reads
    // the layer filtered over it).
    vGroupSpan = windowSpan(uModelViewProjection * vec4(authoredShellPosition(float(end - 1), hairLength), 1.0),
                            uModelViewProjection * vec4(authoredShellPosition(float(begin), hairLength), 1.0));
    float mean = 0.5 * float(begin + end - 1); // the mean j
    gl_Position = uModelViewProjection * vec4(authoredShellPosition(mean, hairLength), 1.0);
    vPrefilteredLayer = float(shellIndex);
    vColour = vec4(1.0);
#elif defined(FUR_SHELL_GROUPS)
    // Drawn shell k stands for authored shells [begin, end): it lies where
    // the outermost of them does; the fragment shader walks the others
    // along the span to the innermost one (shell_groups.hpp).
    int begin = groupBegin(shellIndex);
    int end = groupBegin(shellIndex + 1);
    vec3 vertex = authoredShellPosition(float(end - 1), hairLength);
    gl_Position = uModelViewProjection * vec4(vertex, 1.0);
    vGroupSpan = windowSpan(gl_Position, uModelViewProjection * vec4(authoredShellPosition(float(begin), hairLength), 1.0));
    vGroupBegin = begin;
    vGroupEnd = end;
    vColour = vec4(1.0);
#ifdef FUR_LIT
    // Lit once per fragment where the drawn shell lies (docs/shading.md).
    float authored = float(uAuthored);
    float outerHeight = float(end - 1) / authored;
    passLighting(vertex, strandTangent(outerHeight, float(end) / authored, hairLength, authored * (uAuthoredSpacing * hairLength)),
                 outerHeight);
#endif
#else
    float shell = float(shellIndex);
    float f = (shell + 1.0) * uShellSpacing * hairLength;
    float layerCoeff = shell / uShellCount;
    vColour = sampleRamp(layerCoeff);
#ifdef FUR_STRAND_SHAPE
    vHeight = layerCoeff;
#endif
    vec3 vertex = shellPosition(f, layerCoeff, hairLength, uShellCount * uShellSpacing * hairLength);
    gl_Position = uModelViewProjection * vec4(vertex, 1.0);
#ifdef FUR_LIT
    passLighting(vertex,
                 strandTangent(layerCoeff, (shell + 1.0) / uShellCount, hairLength,
                               uShellCount * uShellSpacing * hairLength),
                 layerCoeff);
#endif
#endif
#ifdef FUR_HIDDEN_SHELL_CULL
    clipHiddenShell();
#endif
#else
#ifdef FUR_BARE
    vColour = vec4(1.0); // the material's colour is the texture (fur.frag)
#else
    vColour = sampleRamp(0.0);
#endif
    gl_Position = uModelViewProjection * vec4(gPosition, 1.0);
#ifdef FUR_LIT
    passLighting(gPosition, gNormal, 0.0);
#endif
#endif
}
