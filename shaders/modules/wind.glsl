// The wind (FUR_WIND): the original demo's sway and the directional bend.

#include "vertex_common.glsl"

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
