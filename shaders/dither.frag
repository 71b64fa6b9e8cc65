#version 330 core
// Resolves the half-float blend target into an 8-bit one with ordered
// dithering (an 8x8 Bayer matrix): each value v becomes floor(255 v + t) / 255
// with t the pixel's threshold in (0, 1), so over any 8x8 tile the 8-bit
// values average to v within 1/128 of a level instead of rounding every
// faint shell's contribution away. A frame lit in linear light is encoded
// to sRGB first (after its grade, before the dither: the levels are the
// encoded ones).
#include "colour_space.glsl"

uniform sampler2D uFloatColour;
uniform ivec2 uOrigin; // the viewport's corner in the target
// A lit frame's look (fur/lighting/tone_mapping.hpp): the colour times the
// exposure, then the filmic curve when asked; 1 and off leave it as blended.
uniform float uExposure;
uniform int uFilmic;
uniform int uEncodeSrgb;
out vec4 outColour;

// The Bayer index of (x, y) in 0..63, built bit by bit (x and y interleaved,
// reversed): the standard recursive matrix M(2n) = 4 M(n) + M(2).
float bayer8(ivec2 p)
{
    int x = p.x & 7;
    int y = p.y & 7;
    int xy = x ^ y;
    int index = ((xy & 1) << 5) | ((x & 1) << 4) | ((xy & 2) << 2) | ((x & 2) << 1) | ((xy & 4) >> 1) |
                ((x & 4) >> 2);
    return (float(index) + 0.5) / 64.0;
}

void main()
{
    ivec2 pixel = ivec2(gl_FragCoord.xy) - uOrigin;
    vec4 v = texelFetch(uFloatColour, pixel, 0);
    vec3 c = max(v.rgb * uExposure, vec3(0.0));
    if (uFilmic != 0) // Narkowicz's ACES fit
        c = c * (2.51 * c + 0.03) / (c * (2.43 * c + 0.59) + 0.14);
    if (uEncodeSrgb != 0)
        c = linearToSrgb(c);
    v = clamp(vec4(c, v.a), 0.0, 1.0);
    outColour = min(floor(v * 255.0 + bayer8(pixel)), vec4(255.0)) / 255.0;
}
