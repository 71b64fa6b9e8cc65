#pragma once
// How the fur answers light: the material's part of lit fur (docs/shading.md).
// The stage (lights, environment) is the preview's, never the preset's
// (fur/lighting/stage.hpp).

#include <fur/base/range.hpp>

#include <glm/vec3.hpp>

namespace fur {

enum class ShadingModel {
    Unlit, // the original demo's: diffuse x ramp, no light (the five demo presets)
    Hair,  // Kajiya-Kay diffuse, two shifted specular lobes, rim, occlusion
};

// A specular lobe in the manner of Scheuermann (ATI, 2004): with the shifted
// tangent T' = normalize(T + shift N) and H = normalize(L + V),
// S = smoothstep(-1, 0, T'.H) * sin(T', H)^exponent.
struct SpecularLobe {
    glm::dvec3 colour{1.0};
    double strength = 0.0;
    double exponent = 64.0;
    double shift = 0.0;

    bool operator==(const SpecularLobe&) const = default;
};

// What breaks up the secondary lobe.
enum class SpecularMask {
    None,   // 1 everywhere
    Strand, // the strand mask (the alpha slot's value at the fragment)
    Noise,  // value noise over UV: `maskScale` cells per UV unit, `maskSeed`
};

struct ShadingSettings {
    ShadingModel model = ShadingModel::Unlit;
    // Diffuse: mix(Kajiya-Kay sin(T, L), wrapped Lambert of N, normalBlend).
    double normalBlend = 0.5;
    double wrap = 0.5; // saturate((N.L + wrap) / (1 + wrap))
    // Primary lobe in the light's colour; secondary tinted by the fur colour
    // and multiplied by the mask.
    SpecularLobe primary{{1.0, 1.0, 1.0}, 0.3, 96.0, 0.1};
    SpecularLobe secondary{{1.0, 1.0, 1.0}, 0.2, 24.0, -0.1};
    SpecularMask secondaryMask = SpecularMask::Strand;
    double maskScale = 16.0;
    unsigned maskSeed = 1;
    // Rim / back light: pow(1 - |N.V|, rimPower) * pow(max(-L.V, 0), rimFocus).
    glm::dvec3 rimColour{1.0};
    double rimStrength = 0.0;
    double rimPower = 3.0;
    double rimFocus = 2.0;
    // Self-shadowing: direct and ambient light times 1 - occlusion (1 - h)^occlusionCurve.
    double occlusion = 0.5;
    double occlusionCurve = 1.5;
    // Light through the fur (docs/shading.md, "Light through the fur"):
    // each light's diffuse and lobes times 1 - selfShadow (1 - T), T the
    // transmittance towards the light through the strands above the shaded
    // point, exp(-density x the coverage the path crosses / cos). 0: off
    // (no variant: the frame is as without it).
    double selfShadow = 0.0;
    double selfShadowDensity = 4.0; // optical depth of full coverage over the whole fur length

    bool operator==(const ShadingSettings&) const = default;
    bool lit() const { return model != ShadingModel::Unlit; }
    bool selfShadowed() const { return lit() && selfShadow > 0.0; }
};

namespace limits {
constexpr Range kUnitInterval{0.0, 1.0};
constexpr Range kShadingColour{0.0, 16.0};
constexpr Range kLobeStrength{0.0, 16.0};
constexpr Range kLobeExponent{1.0, 4096.0};
constexpr Range kLobeShift{-1.0, 1.0};
constexpr Range kMaskScale{1e-3, 1e3};
constexpr Range kRimPower{0.0, 64.0};
constexpr Range kOcclusionCurve{0.01, 16.0};
constexpr Range kSelfShadowDensity{0.0, 64.0};
} // namespace limits

} // namespace fur
