#pragma once
// The light stage as the web preview takes it (docs/web-runtime.md, "The
// stage"): `fur export --web` writes it beside the page as stage.json, and
// the page makes three.js lights of it that the runtime's fur turns back
// into this stage (runtimes/three/src/fur_lights.js).

#include <fur/lighting/stage.hpp>

#include <glm/vec3.hpp>

#include <string>
#include <vector>

namespace fur {

struct WebStage {
    std::string json;
    // What the preview does not draw of the stage: a light's body shadow,
    // the environment as backdrop.
    std::vector<std::string> warnings;
};

// `stage` for a mesh whose up axis is `up` (Mesh::up: the stage's frame,
// docs/shading.md): each light's direction towards it as a unit vector,
// for a camera light in the camera's own axes (x its right, y its up, z
// back towards the eye: a three.js camera's), for a world light in the
// scene's; its colour as the stage holds it (sRGB-encoded) and its
// intensity; the ambient as the nine SH coefficients a lit frame uses
// (linear light, the scene's axes: Ambient::irradiance) and those an unlit
// preset's bare parts are lit by (the colours as stored); the exposure and
// the tone curve.
WebStage webStageJson(const Stage& stage, const glm::dvec3& up);

} // namespace fur
