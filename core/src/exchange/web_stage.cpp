#include <fur/exchange/web_stage.hpp>

#include <nlohmann/json.hpp>

namespace fur {

namespace {

nlohmann::json vec3Json(const glm::dvec3& v)
{
    return nlohmann::json::array({v.x, v.y, v.z});
}

} // namespace

WebStage webStageJson(const Stage& stage, const glm::dvec3& up)
{
    WebStage out;
    const glm::dmat3 frame = stageFrame(up);
    nlohmann::json lights = nlohmann::json::array();
    for (std::size_t i = 0; i < stage.lights.size(); ++i) {
        const DirectionalLight& light = stage.lights[i];
        // A camera light's direction for a view from +Z towards the origin
        // with +Y up: the view's back, right and up are the axes themselves.
        const glm::dvec3 direction = lightDirection(light, glm::dvec3(0.0, 0.0, 1.0), glm::dvec3(0.0),
                                                    glm::dvec3(0.0, 1.0, 0.0), frame);
        lights.push_back({{"space", light.space == LightSpace::Camera ? "camera" : "world"},
                          {"direction", vec3Json(direction)},
                          {"colour", vec3Json(light.colour)},
                          {"intensity", light.intensity},
                          {"shadows", light.shadows}});
        if (light.shadows)
            out.warnings.push_back("light " + std::to_string(i) +
                                   " casts the body's shadow in fur render; the web preview draws none");
    }
    // Lit in linear light (a lit preset's frame), and as stored (an unlit
    // preset's bare parts, docs/shading.md "Linear light").
    nlohmann::json ambient = nlohmann::json::array(), asStored = nlohmann::json::array();
    for (const glm::dvec3& c : stage.ambient.irradiance(frame, true).coefficients)
        ambient.push_back(vec3Json(c));
    for (const glm::dvec3& c : stage.ambient.irradiance(frame, false).coefficients)
        asStored.push_back(vec3Json(c));
    if (stage.backdrop != Backdrop::Colour && stage.ambient.kind == AmbientKind::Environment)
        out.warnings.push_back(
            "the web preview shows the background colour, not the environment, behind the fur");
    const nlohmann::json j = {{"format", "fur-studio-web-stage"},
                              {"version", 1},
                              {"lights", lights},
                              {"ambient", ambient},
                              {"ambientAsStored", asStored},
                              {"exposure", stage.exposure},
                              {"toneMapping", stage.toneMapping == ToneMapping::Filmic ? "filmic" : "none"}};
    out.json = j.dump(2) + "\n";
    return out;
}

} // namespace fur
