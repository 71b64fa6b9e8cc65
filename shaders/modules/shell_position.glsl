// Where a shell vertex goes: the strand's root in this pose with its length
// (shellRoot), and a point along it, groomed, swayed and bent
// (shellPosition); lit, the strand's direction there (strandTangent).
//   FUR_LENGTH_VERTEX  per-vertex length factors from attribute 3
//   FUR_LENGTH_TEXTURE length factors from the length map at the vertex UV
//   FUR_LENGTH_MESH_UV ... at the mesh's own UV, not the tiled one (a painted map)

#include "deformation.glsl"
#include "groom.glsl"
#include "wind.glsl"

#ifdef FUR_LENGTH_TEXTURE
uniform sampler2D uLengthMap;
#endif

// The vertex posed (and its groom frame), its tiled UV, and its strand's
// length factor: what every shell pass starts with.
float shellRoot()
{
    deform();
#ifdef FUR_GROOM
    groomFrame();
#endif
    vUv = tiledUv();
    float hairLength = uLengthScale;
#ifdef FUR_LENGTH_VERTEX
    hairLength *= aLength;
#endif
#ifdef FUR_LENGTH_TEXTURE
#if defined(FUR_LENGTH_MESH_UV)
    hairLength *= textureLod(uLengthMap, aUv, 0.0).r; // a painted map: one value per place
#elif defined(FUR_TRIPLANAR)
    // The planes' values by their shares, as fur.frag blends its reads.
    float blended = 0.0;
    for (int k = 0; k < 3; ++k)
        blended += vTriplanarWeights[k] * textureLod(uLengthMap, triplanarUv(vTriplanarPoint, k), 0.0).r;
    hairLength *= blended;
#else
    hairLength *= textureLod(uLengthMap, vUv, 0.0).r;
#endif
#endif
    return hairLength;
}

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
