#version 330 core
// The base pass's vertex shader: the furred triangles themselves (diffuse x
// ramp(0); FUR_LIT: Lambert and ambient under the stage), or with FUR_BARE a
// part without fur (its material's base colour, uDiffuse with
// FUR_MESH_COLOUR in fur.frag, lit). Modules: shaders/modules/.

#include "deformation.glsl"
#include "lighting.glsl"
#include "ramp.glsl"

void main()
{
    deform();
    vUv = tiledUv();
#ifdef FUR_BARE
    vColour = vec4(1.0); // the material's colour is the texture (fur.frag)
#else
    vColour = sampleRamp(0.0);
#endif
    gl_Position = uModelViewProjection * vec4(gPosition, 1.0);
#ifdef FUR_LIT
    passLighting(gPosition, gNormal, 0.0);
#endif
}
