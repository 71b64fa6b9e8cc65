#include "stage_options.hpp"

#include <fur/base/error.hpp>
#include <fur/lighting/stage_io.hpp>

#include <filesystem>
#include <iostream>

namespace furcli {

fur::Stage StageOptions::build() const
{
    std::vector<std::string> warnings;
    fur::Stage stage = !stageFile.empty() ? fur::loadStageFile(stageFile, &warnings)
                       : base             ? *base
                                          : fur::defaultStage();
    if (!lights.empty()) {
        if (lights.size() > std::size_t(fur::kMaxStageLights))
            throw fur::Error::at("--light", "",
                                 std::to_string(lights.size()) + " lights given; a stage has at most " +
                                     std::to_string(fur::kMaxStageLights));
        stage.lights.clear();
        for (const std::string& l : lights)
            stage.lights.push_back(fur::parseLightFlag(l));
    }
    if (!environment.empty()) {
        fur::LoadedEnvironment env = fur::loadEnvironment(environment);
        warnings.insert(warnings.end(), env.warnings.begin(), env.warnings.end());
        stage.ambient = {};
        fur::useEnvironment(stage.ambient, std::filesystem::absolute(environment).string(), env);
    }
    if (environmentRotation) {
        if (!(*environmentRotation >= fur::limits::kEnvironmentRotation.min &&
              *environmentRotation <= fur::limits::kEnvironmentRotation.max))
            throw fur::Error::at("--environment-rotation", std::to_string(*environmentRotation),
                                 "expected degrees from -360 to 360 (about the mesh's up)");
        if (stage.ambient.kind != fur::AmbientKind::Environment)
            throw fur::Error::at("--environment-rotation", std::to_string(*environmentRotation),
                                 "turns an environment: give --environment or a --stage with one");
        stage.ambient.rotationDegrees = *environmentRotation;
    }
    if (backdrop) {
        if (*backdrop == "colour")
            stage.backdrop = fur::Backdrop::Colour;
        else if (*backdrop == "environment")
            stage.backdrop = fur::Backdrop::Environment;
        else if (*backdrop == "blurred")
            stage.backdrop = fur::Backdrop::BlurredEnvironment;
        else
            throw fur::Error::at("--backdrop", *backdrop, "expected colour, environment or blurred");
        if (stage.backdrop != fur::Backdrop::Colour && stage.ambient.kind != fur::AmbientKind::Environment)
            throw fur::Error::at("--backdrop", *backdrop,
                                 "shows an environment: give --environment or a --stage with one");
    }
    if (exposure) {
        if (!(*exposure >= fur::limits::kExposure.min && *exposure <= fur::limits::kExposure.max))
            throw fur::Error::at("--exposure", std::to_string(*exposure),
                                 "expected stops from -8 to 8 (the frame times 2^exposure)");
        stage.exposure = *exposure;
    }
    if (toneMapping) {
        if (*toneMapping != "none" && *toneMapping != "filmic")
            throw fur::Error::at("--tone-mapping", *toneMapping, "expected none or filmic");
        stage.toneMapping = *toneMapping == "filmic" ? fur::ToneMapping::Filmic : fur::ToneMapping::None;
    }
    if (shadows) {
        if (*shadows != "on" && *shadows != "off")
            throw fur::Error::at("--shadows", *shadows, "expected on or off (every light's shadows)");
        for (fur::DirectionalLight& light : stage.lights)
            light.shadows = *shadows == "on";
    }
    if (shadowMapSize) {
        if (*shadowMapSize < fur::limits::kMinShadowMapSize ||
            *shadowMapSize > fur::limits::kMaxShadowMapSize)
            throw fur::Error::at("--shadow-map-size", std::to_string(*shadowMapSize),
                                 "expected " + std::to_string(fur::limits::kMinShadowMapSize) + " to " +
                                     std::to_string(fur::limits::kMaxShadowMapSize) + " texels on a side");
        stage.shadowMapSize = *shadowMapSize;
    }
    for (const std::string& w : warnings)
        std::cerr << "warning: " << w << "\n";
    return stage;
}

void addStageOptions(CLI::App& app, StageOptions& o)
{
    app.add_option(
           "--stage", o.stageFile,
           "light stage file (lights and ambient, docs/shading.md); default: key, fill and rim lights "
           "fixed to the camera under a soft hemisphere. Lights only presets with \"shading\": hair")
        ->type_name("FILE");
    app.add_option(
           "--light", o.lights,
           "a directional light fixed to the world, degrees: azimuth about the mesh's up (+Z for the shapes, "
           "+Y for glTF) from its front, elevation; "
           "repeat for up to 4; replaces the stage's lights")
        ->type_name("AZ,EL,INTENSITY[,R,G,B]")
        ->take_all()
        ->allow_extra_args(false);
    app.add_option("--environment", o.environment,
                   "equirectangular HDR/EXR image as the ambient light (9 SH coefficients of its irradiance)")
        ->type_name("FILE.hdr");
    app.add_option("--environment-rotation", o.environmentRotation,
                   "the environment (its light and its backdrop) turned about the mesh's up")
        ->type_name("DEGREES");
    app.add_option("--backdrop", o.backdrop,
                   "lit presets: behind the fur, the background colour, the environment image, or it blurred")
        ->type_name("colour|environment|blurred");
    app.add_option("--exposure", o.exposure,
                   "lit presets: the frame brighter or darker in stops (times 2^EV), replacing the stage's")
        ->type_name("EV");
    app.add_option("--tone-mapping", o.toneMapping,
                   "lit presets: none (clip at white) or filmic (the ACES film curve: bright fur rolls off)")
        ->type_name("none|filmic");
    app.add_option(
           "--shadows", o.shadows,
           "lit presets: every light of the stage casts the body's shadow (a shadow map each), or none "
           "does; replaces the stage's choice")
        ->type_name("on|off");
    app.add_option("--shadow-map-size", o.shadowMapSize,
                   "each shadowed light's map, texels on a side (default 2048)")
        ->type_name("N");
}

} // namespace furcli
