#version 330 core
// The fin pass's vertex shader (FUR_FINS with FUR_SHELLS): vertices from
// uFinTipFirst on are copies standing at a fin's tip (gl/gpu_fins.hpp), each
// corner placed as a shell at height 0 or 1, faded by (1 - |N.V|)^fade.
// Modules: shaders/modules/.

#include "lighting.glsl"
#include "ramp.glsl"
#include "shell_position.glsl"

out float vFinFade;
smooth out float vHeight; // the corner's height, for the strand's shape (fur.frag)

void main()
{
    float hairLength = shellRoot();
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
#ifdef FUR_SHADOW_MAP
    passShadowHeight(vertex, furLength * (1.0 - layer));
#endif
#endif
}
