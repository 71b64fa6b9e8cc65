#version 330 core
// Shell fur fragment shader: diffuse times the ramp colour, alpha masked by
// the strand map (the original demo's .r), optionally opacity-corrected.
// Variant defines: FUR_SHELLS, FUR_OPACITY_CORRECTION.

in vec2 vUv;
in vec4 vColour;

uniform sampler2D uDiffuse;
#ifdef FUR_SHELLS
uniform sampler2D uAlphaMap;
#ifdef FUR_OPACITY_CORRECTION
uniform float uOpacityExponent; // N / M
#endif
#endif

out vec4 fragColour;

void main()
{
    vec4 colour = texture(uDiffuse, vUv) * vColour;
#ifdef FUR_SHELLS
    colour.a *= texture(uAlphaMap, vUv).r;
#ifdef FUR_OPACITY_CORRECTION
    // M shells drawn for N authored keep the look of N: 1 - (1 - a)^(N/M).
    // a is clamped first, so a = 1 gives pow(0, k > 0) = 0, never NaN.
    float a = clamp(colour.a, 0.0, 1.0);
    colour.a = 1.0 - pow(1.0 - a, uOpacityExponent);
#endif
#endif
    // What an 8-bit target does to blend inputs anyway; done here so a float
    // target (the benchmark's many-shell reference) blends the same values.
    fragColour = clamp(colour, 0.0, 1.0);
}
