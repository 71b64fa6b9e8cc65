#version 330 core
// A frame lit in linear light that blends over what its target held
// (render/float_blend_target.hpp): that colour, copied here, decoded.
#include "colour_space.glsl"

uniform sampler2D uHeld;
out vec4 outColour;

void main()
{
    vec4 held = texelFetch(uHeld, ivec2(gl_FragCoord.xy), 0);
    outColour = vec4(srgbToLinear(held.rgb), held.a);
}
