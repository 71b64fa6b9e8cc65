#pragma once
// The light stage the fur is previewed under: up to four directional lights
// and an ambient term. It belongs to the preview (the editor's session, a
// stage file, the CLI's flags), never to a preset (docs/shading.md).

#include <fur/base/range.hpp>
#include <fur/lighting/environment_backdrop.hpp>
#include <fur/lighting/spherical_harmonics.hpp>
#include <fur/lighting/tone_mapping.hpp>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include <memory>
#include <string>
#include <vector>

namespace fur {

enum class LightSpace {
    World,  // fixed in the scene: the model turns under it
    Camera, // fixed to the view: it orbits with the camera
};

struct DirectionalLight {
    // Where the light comes from. World: azimuth about +Z from +X (the
    // demo camera's side) towards +Y, elevation above the XY plane. Camera:
    // azimuth from the eye towards the view's right, elevation towards the
    // view's up; (0, 0) is a light at the eye.
    double azimuthDegrees = 0.0;
    double elevationDegrees = 45.0;
    glm::dvec3 colour{1.0};
    double intensity = 1.0;
    LightSpace space = LightSpace::Camera;
    // Casts the posed body's shadow onto lit fur and the parts below it (a
    // shadow map from the light; docs/shading.md, "Shadows cast by the body").
    bool shadows = false;

    bool operator==(const DirectionalLight&) const = default;
};

enum class AmbientKind {
    None,
    Hemisphere,  // mix(ground, sky, (1 + n.up) / 2)
    Environment, // an equirectangular HDR/EXR image as 9 SH coefficients
};

struct Ambient {
    AmbientKind kind = AmbientKind::None;
    glm::dvec3 sky{0.0};
    glm::dvec3 ground{0.0};
    std::string environmentFile; // as written in the stage file (relative to it) or absolute
    IrradianceSH environment;    // the file's irradiance, its values as stored (computed when it is read)
    // The same in linear light: an LDR image's values decoded from sRGB
    // first (an HDR image's are linear already: the same coefficients).
    IrradianceSH environmentLinear;
    // The file's image for the backdrop (made when it is read; shared by
    // the stage's copies, compared by value).
    std::shared_ptr<const EnvironmentPicture> picture;
    // The environment turned about the world's up (+Z, +X towards +Y), for
    // its light and its backdrop alike; a hemisphere is the same at any.
    double rotationDegrees = 0.0;
    double intensity = 1.0;

    bool operator==(const Ambient& other) const;
    // The ambient as SH in the scene whose stage frame is `frame`
    // (stageFrame): the hemisphere converted exactly, the environment's
    // coefficients turned by the rotation, zero for none; times the
    // intensity, then turned into the frame. `linear`: for a frame lit in
    // linear light (a lit preset's, docs/shading.md "Linear light"): the
    // hemisphere's colours decoded from sRGB, the environment's linear
    // coefficients; otherwise the values as stored (an unlit preset's bare
    // parts).
    IrradianceSH irradiance(const glm::dmat3& frame, bool linear) const;
};

inline constexpr int kMaxStageLights = 4;
inline constexpr int kDefaultShadowMapSize = 2048;

struct Stage {
    std::vector<DirectionalLight> lights; // at most kMaxStageLights
    Ambient ambient;
    // The lit frame's look (fur/lighting/tone_mapping.hpp): times 2^exposure,
    // then the tone curve; the defaults leave every frame as it was.
    double exposure = 0.0;
    ToneMapping toneMapping = ToneMapping::None;
    bool graded() const { return exposure != 0.0 || toneMapping != ToneMapping::None; }
    // Behind the lit fur: the preset's colour, or the environment (only
    // where the ambient is one; otherwise the colour).
    Backdrop backdrop = Backdrop::Colour;
    // The image the backdrop shows (the environment's, sharp or blurred),
    // nullptr for the colour.
    const Image* backdropImage() const;
    // The side of each shadowed light's shadow map, in texels.
    int shadowMapSize = kDefaultShadowMapSize;
    bool anyShadows() const;

    bool operator==(const Stage&) const = default;
};

// Key light from the upper front left (casting the body's shadow), fill
// from the right, rim from behind, all fixed to the camera; a soft
// hemisphere.
Stage defaultStage();

// The stage's own axes in the scene (docs/shading.md, "The stage's frame"),
// as the columns X, Y, Z: Z the mesh's up (`sceneUp`, any length > 0; +Z
// otherwise), X the side an orbit's yaw 0 looks from (+X for the demo's +Z
// up, +Z, a glTF model's front, for +Y up), Y completing a right-handed
// frame. World lights, the hemisphere's sky and the environment are placed
// in it, so they stand the same way round every mesh.
glm::dmat3 stageFrame(const glm::dvec3& sceneUp);

// The unit vector towards the light, in world space, for a view from `eye`
// towards `target` with `up` (a camera's; lighting sits below rendering)
// of a scene whose stage frame is `frame` (stageFrame).
glm::dvec3 lightDirection(const DirectionalLight& light, const glm::dvec3& eye, const glm::dvec3& target,
                          const glm::dvec3& up, const glm::dmat3& frame);
// The inverse: `light` turned (azimuth and elevation in its own space, the
// rest as it was) so that it comes from `direction` (any length > 0), for
// the same view. Straight up or down the view's (or the stage's) up, where
// every azimuth is the same light, the azimuth stays as it was.
DirectionalLight lightFromDirection(DirectionalLight light, const glm::dvec3& direction,
                                    const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& up,
                                    const glm::dmat3& frame);

namespace limits {
constexpr Range kLightAngle{-360.0, 360.0};
constexpr Range kLightElevation{-90.0, 90.0};
constexpr Range kLightIntensity{0.0, 100.0};
constexpr Range kLightColour{0.0, 16.0};
constexpr int kMinShadowMapSize = 256;
constexpr int kMaxShadowMapSize = 8192;
} // namespace limits

} // namespace fur
