// The vertex in this pose: morph targets, skinning, and (shells) the motion
// bend from the pose a moment ago. deform() sets gPosition and gNormal.
//   FUR_SKIN   the pose's palette skins positions and normals (attributes
//              4-7, buffer texture uPalette)
//   FUR_MORPH  the pose's morph weights add target deltas first (attribute
//              8, buffer textures uMorphDeltas/Weights)
//   FUR_MOTION (shells, with FUR_SKIN or FUR_MORPH) strands bend against the
//              surface's motion from the past pose (gMotionBend)

#include "vertex_common.glsl"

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
#ifdef FUR_MOTION
vec3 gMotionBend;              // the strand's lag behind the surface, preset units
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
}
