#version 330 core
// One texel of a prefiltered shell layer (core/include/fur/render/
// prefiltered_shells.hpp): the authored shells [uGroupBegin, uGroupEnd)
// composited inner first at this texel, as N shells blend there seen along
// the normal (fur.frag's plain shell: diffuse x ramp, alpha x the mask's
// red, each clamped), premultiplied. The textures are read trilinearly
// with this level's footprint, so each level composites the textures' own
// filtered level.

uniform sampler2D uDiffuse;
uniform sampler2D uAlphaMap;
uniform vec2 uLevelSize; // texels of the level being made
uniform int uGroupBegin;
uniform int uGroupEnd;
layout(std140) uniform ShellColours {
    vec4 uShellColour[256]; // the ramp at j / N (fur.frag's block)
};

out vec4 fragColour;

void main()
{
    // Texel centres: level texel (i + 0.5) / size, the layer's v = 0 at row 0.
    vec2 uv = gl_FragCoord.xy / uLevelSize;
    vec2 dx = vec2(1.0 / uLevelSize.x, 0.0);
    vec2 dy = vec2(0.0, 1.0 / uLevelSize.y);
    vec4 diffuse = textureGrad(uDiffuse, uv, dx, dy);
    float strand = textureGrad(uAlphaMap, uv, dx, dy).r;
    vec3 premultiplied = vec3(0.0);
    float alpha = 0.0;
    for (int j = uGroupBegin; j < uGroupEnd; ++j) {
        vec4 c = diffuse * uShellColour[j];
        float a = clamp(c.a * strand, 0.0, 1.0);
        premultiplied = clamp(c.rgb, 0.0, 1.0) * a + premultiplied * (1.0 - a);
        alpha = a + alpha * (1.0 - a);
    }
    fragColour = vec4(premultiplied, alpha);
}
