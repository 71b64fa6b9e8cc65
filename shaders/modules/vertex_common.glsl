// What every fur vertex shader starts from (docs/architecture.md, "The
// shaders"): the stored vertex, the vertex in this pose (gPosition,
// gNormal: every use below reads these), the model-view-projection, the
// tiling, the two outputs every pass writes, and two safe helpers.

#ifdef FUR_FINS
#define FUR_PER_SHELL smooth // a fin spans every height: the per-shell values vary on it
#else
#define FUR_PER_SHELL flat
#endif

#include "uniform_blocks.glsl"

layout(location = 0) in vec3 aPosition; // relative to the mesh's bounds centre
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aUv;
layout(location = 3) in float aLength;

// The vertex in this pose (as stored without FUR_SKIN/FUR_MORPH).
vec3 gPosition;
vec3 gNormal;

out vec2 vUv;
out vec4 vColour;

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

#include "tiling.glsl"
