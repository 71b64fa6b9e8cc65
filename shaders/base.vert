#version 330 core
// The base pass's vertex shader: the furred triangles themselves (diffuse x
// ramp(0); FUR_LIT: Lambert and ambient under the stage), or with FUR_BARE a
// part without fur (its material's base colour, uDiffuse with
// FUR_MESH_COLOUR in fur.frag, lit); with FUR_SHADOW_CASTER the posed
// triangles into a light's shadow map (shadow.frag; render/passes/
// shadow_pass.hpp). Modules: shaders/modules/.

#include "deformation.glsl"
#include "lighting.glsl"
#include "ramp.glsl"

void main()
{
    deform();
#ifdef FUR_SHADOW_CASTER
    // The map's [0, 1]^3 of the light uShadowLight to clip space (an
    // orthographic view: w = 1).
    vec3 s = (uShadowFromWorld[uShadowLight] * vec4(uModelLinear * gPosition, 1.0)).xyz;
    gl_Position = vec4(s * 2.0 - 1.0, 1.0);
    vUv = vec2(0.0);
    vColour = vec4(0.0);
    return;
#endif
    vUv = tiledUv();
#ifdef FUR_BARE
    vColour = vec4(1.0); // the material's colour is the texture (fur.frag)
#else
    vColour = sampleRamp(0.0);
#endif
    gl_Position = uModelViewProjection * vec4(gPosition, 1.0);
#ifdef FUR_LIT
    passLighting(gPosition, gNormal, 0.0);
#if defined(FUR_SHADOW_MAP) && !defined(FUR_BARE)
    // The furred base's coat: the fur's full length at the preset's length
    // (the base pass reads no length factors).
    passCoatAbove(uShellCount * uShellSpacing * uLengthScale);
#endif
#endif
}
