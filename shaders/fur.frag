#version 330 core
// Shell fur fragment shader: diffuse times the ramp colour, alpha masked by
// the strand map (the original demo's .r), optionally opacity-corrected; or,
// for a drawn shell standing for several authored ones, their composite.
// Variant defines: FUR_SHELLS, FUR_OPACITY_CORRECTION, FUR_SHELL_GROUPS.

in vec2 vUv;
in vec4 vColour;

uniform sampler2D uDiffuse;
#ifdef FUR_SHELLS
uniform sampler2D uAlphaMap;
#ifdef FUR_OPACITY_CORRECTION
uniform float uOpacityExponent; // N / M
#endif
#ifdef FUR_SHELL_GROUPS
// M < N shells: this fragment composites the authored shells
// [vGroupBegin, vGroupEnd) as the N shell draw would blend them here, each
// read where the view ray meets it: the shells' texture positions move
// along vGroupSpan (window pixels to the innermost) through the UV
// derivatives (core/include/fur/shell_groups.hpp).
// A uniform block: 256 vec4 fit its guaranteed 16 KB, and on llvmpipe an
// indexed block read costs far less than a texelFetch from a float texture.
layout(std140) uniform ShellColours {
    vec4 uShellColour[256]; // the ramp at j / N for authored shell j (limits::kMaxLayers)
};
flat in int vGroupBegin;
flat in int vGroupEnd;
noperspective in vec2 vGroupSpan;
#endif
#endif

out vec4 fragColour;

#ifdef FUR_SHELL_GROUPS
vec4 shellGroup()
{
    vec2 uvDx = dFdx(vUv);
    vec2 uvDy = dFdy(vUv);
    vec2 uvStep = vec2(0.0);
    if (vGroupEnd - vGroupBegin > 1)
        uvStep = (uvDx * vGroupSpan.x + uvDy * vGroupSpan.y) / float(vGroupEnd - 1 - vGroupBegin);
    vec3 premultiplied = vec3(0.0);
    float alpha = 0.0;
    // Inner first, as instances are drawn. Shell j lies (end - 1 - j) steps
    // in: what it shows here is the texel that many steps back along the span.
    // The loop's bounds are flat, the same for a whole primitive and so for
    // every 2x2 quad: texture()'s implicit derivatives stay defined (and
    // cost less than textureGrad on llvmpipe).
    for (int j = vGroupBegin; j < vGroupEnd; ++j) {
        vec2 uv = vUv - uvStep * float(vGroupEnd - 1 - j);
        // As one authored shell's fragment: diffuse * ramp, alpha times the
        // mask, each clamped only at the end.
        vec4 c = texture(uDiffuse, uv) * uShellColour[j];
        float a = clamp(c.a * texture(uAlphaMap, uv).r, 0.0, 1.0);
        premultiplied = clamp(c.rgb, 0.0, 1.0) * a + premultiplied * (1.0 - a);
        alpha = a + alpha * (1.0 - a);
    }
    return vec4(alpha > 0.0 ? premultiplied / alpha : vec3(0.0), alpha);
}
#endif

void main()
{
#ifdef FUR_SHELL_GROUPS
    vec4 colour = shellGroup();
#else
    vec4 colour = texture(uDiffuse, vUv) * vColour;
#ifdef FUR_SHELLS
    colour.a *= texture(uAlphaMap, vUv).r;
#endif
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
