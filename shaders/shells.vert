#version 330 core
// The shell pass's vertex shader (the original WebGL 2 demo's maths,
// docs/design.md, "The original demo"): shell i of the M drawn, (i + 1)
// spacings out along the strand with the coefficient i / M, coloured by the
// ramp there; every shell one instance. Variant defines: the modules' own
// (shaders/modules/), FUR_STRAND_SHAPE (the shell's height for fur.frag's
// strand shape) and FUR_HIDDEN_SHELL_CULL.

#include "hidden_shells.glsl"
#include "lighting.glsl"
#include "ramp.glsl"
#include "shell_position.glsl"

#ifdef FUR_FUR_CASTER
out float vCasterCos; // |N.L| of the caster's light (fur.frag)
#endif
#ifdef FUR_STRAND_SHAPE
flat out float vHeight; // the shell's height, for the strand's shape (fur.frag)
#endif

void main()
{
    float hairLength = shellRoot();
#ifdef FUR_FUR_CASTER
    // The fur's shadow pass draws uFurShadow.w of the M shells, each the
    // middle one of its share of them.
    int shellIndex = int((float(gl_InstanceID) + 0.5) * uShellCount / uFurShadow[uShadowLight].w);
#else
    int shellIndex = gl_InstanceID + uFirstShell;
#endif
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
#ifdef FUR_SELF_SHADOW
    passSelfShadow(vertex, uShellCount * uShellSpacing * hairLength, layerCoeff);
#endif
#ifdef FUR_SHADOW_MAP
    passShadowHeight(vertex, uShellCount * uShellSpacing * hairLength * (1.0 - layerCoeff));
#endif
#endif
#ifdef FUR_FUR_CASTER
    // The fur's shadow pass: the map's [0, 1]^3 of the light uShadowLight
    // (orthographic, as base.vert's caster), and how squarely it meets the shell.
    vec3 s = (uShadowFromWorld[uShadowLight] * vec4(uModelLinear * vertex, 1.0)).xyz;
    gl_Position = vec4(s * 2.0 - 1.0, 1.0);
    vCasterCos = abs(dot(safeNormalize(uNormalMatrix * gNormal, vec3(0.0, 0.0, 1.0)), uLightDirection[uShadowLight]));
#endif
#ifdef FUR_HIDDEN_SHELL_CULL
    clipHiddenShell();
#endif
}
