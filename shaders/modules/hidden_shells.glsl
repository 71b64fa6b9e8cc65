// The shells hidden behind a closed mesh clipped (FUR_HIDDEN_SHELL_CULL,
// shells only, not fins; fur/render/hidden_shells.hpp).

#include "vertex_common.glsl"

#ifdef FUR_HIDDEN_SHELL_CULL
// c of n.v < -c for this vertex: 0.5, more where its normal leans off its
// faces (fur/render/hidden_shells.hpp, hiddenShellClipFacing)
layout(location = 10) in float aHiddenFacing;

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
