// The sRGB transfer function (IEC 61966-2-1; fur/image/colour_space.hpp
// has the same in C++): linear light's decode of what arrives encoded and
// encode of the frame at its resolve (docs/shading.md, "Linear light").

vec3 srgbToLinear(vec3 c)
{
    c = max(c, vec3(0.0));
    return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), greaterThan(c, vec3(0.04045)));
}

// [0, 1] in, [0, 1] out.
vec3 linearToSrgb(vec3 c)
{
    c = clamp(c, 0.0, 1.0);
    return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, greaterThan(c, vec3(0.0031308)));
}
