#pragma once
// Scene files (.furscene; docs/scene-format.md): what a user sets up around a
// preset, kept and sent as one document: the preset (a file, a built-in or
// embedded), the mesh (a file or a built-in shape), which parts grow fur,
// the fur scale, the clip and its time, the wind's clock and the
// turntable, the camera and the light stage. `furstudio` opens and saves
// them; `fur render --scene` draws them. Every reader throws one fur::Error
// naming the file, the JSON path, the value and the rule.

#include <fur/lighting/stage.hpp>
#include <fur/preset/preset.hpp>

#include <glm/vec3.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fur {

constexpr std::string_view kSceneFormat = "fur-studio-scene";
constexpr int kSceneVersion = 1;
constexpr std::string_view kSceneSuffix = ".furscene";

struct SceneCamera {
    glm::dvec3 eye{0.0};
    glm::dvec3 target{0.0};
    double fovYDegrees = 30.0; // vertical; up is the mesh's up axis
    bool operator==(const SceneCamera&) const = default;
};

struct SceneAnimation {
    std::string clip;  // the clip's name (fur info lists them)
    double time = 0.0; // seconds into it (looped)
    bool operator==(const SceneAnimation&) const = default;
};

struct SceneFile {
    // A preset file (absolute once read) or a built-in preset's id; unused
    // when the preset is embedded in the scene.
    std::string preset = "leopard";
    std::optional<Preset> embeddedPreset; // its texture files relative to the scene's folder
    std::string mesh = "box";             // a mesh file (absolute once read) or a built-in shape's name
    // Node, mesh or material names (fur::bareParts); both empty: the
    // default assignment (fur on a character's skinned parts).
    std::vector<std::string> furOn, furOff;
    std::string furScale;                    // "fit", "real" or a number > 0; empty: the mesh's default
    std::optional<SceneAnimation> animation; // absent: the rest pose
    double time = 0.0;                       // the wind's clock, and the turntable's
    // The model turns at kDemoTurnRate x time about its bounds' centre and
    // the mesh's up axis, as the editor's turntable turns it.
    bool turntable = false;
    std::optional<SceneCamera> camera;    // absent: the tools' default view (the demo's for the box)
    std::optional<Stage> stage;           // absent: the default stage
    std::optional<glm::dvec3> background; // the clear colour, 0-1; absent: the tool's own
    bool operator==(const SceneFile&) const = default;
};

// `source` names the text in messages; relative files (the preset, the
// mesh, the embedded preset's textures, the stage's environment) are read
// relative to `baseDirectory`, and are absolute in the result. Files are
// not opened here except the stage's environment image.
SceneFile parseScene(std::string_view jsonText, std::string_view source, const std::string& baseDirectory);
SceneFile loadSceneFile(const std::string& path);
// Files inside `baseDirectory`'s tree (or beside it) are written relative
// to it, so a folder of scene, mesh and preset moves as one.
std::string sceneToJson(const SceneFile& scene, const std::string& baseDirectory);
void saveSceneFile(const SceneFile& scene, const std::string& path); // atomic

// Whether `path` names a scene file (by its suffix, any case).
bool isScenePath(std::string_view path);

} // namespace fur
