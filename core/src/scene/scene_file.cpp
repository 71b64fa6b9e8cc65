#include "base/json_reader.hpp"
#include "base/paths.hpp"
#include "base/text_file.hpp"

#include <fur/base/atomic_file.hpp>
#include <fur/base/error.hpp>
#include <fur/lighting/stage_io.hpp>
#include <fur/preset/preset_io.hpp>
#include <fur/scene/scene_file.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <filesystem>

namespace fur {

using Json = nlohmann::ordered_json;
using json::Node;

namespace {

constexpr Range kSceneTime{0.0, 1e6};
constexpr Range kScenePosition{-1e9, 1e9};
constexpr Range kSceneFov{0.01, 179.99};
constexpr Range kSceneFurScale{1e-9, 1e9};

// A file the scene names, absolute: relative ones from the scene's folder.
// A name with no folder that is not a file there stays as written (a
// built-in preset or shape: an existing file wins, as on the command line).
std::string fileOrName(const Node& n, const std::string& baseDirectory)
{
    const std::string written = n.string();
    if (written.empty())
        n.fail("the name or path is empty");
    const std::string resolved = resolveRelativeTo(written, baseDirectory);
    std::error_code ec;
    const bool bare = std::filesystem::path(written).parent_path().empty();
    return bare && !std::filesystem::exists(resolved, ec) ? written : resolved;
}

std::vector<std::string> names(const Node& n)
{
    std::vector<std::string> out;
    for (std::size_t i = 0; i < n.arraySize(); ++i) {
        out.push_back(n.element(i).string());
        if (out.back().empty())
            n.element(i).fail("a part's name is empty");
    }
    return out;
}

glm::dvec3 point(const Node& n)
{
    const std::vector<double> v = n.numbers(3, kScenePosition);
    return {v[0], v[1], v[2]};
}

std::string numberText(double v)
{
    std::array<char, 32> text{};
    const auto [end, ec] = std::to_chars(text.data(), text.data() + text.size(), v);
    return std::string(text.data(), ec == std::errc() ? end : text.data());
}

// The embedded preset's file slots: relative ones taken from `from` to
// absolute, or (writing) absolute ones made relative to `to`.
Preset withFilesResolved(Preset preset, const std::string& baseDirectory, bool toAbsolute)
{
    for (TextureSlot* slot : {&preset.textures.diffuse, &preset.textures.alpha, &preset.textures.length,
                              &preset.textures.direction})
        if (slot->kind == TextureSlot::Kind::File)
            slot->file = toAbsolute ? resolveRelativeTo(slot->file, baseDirectory)
                                    : relativeTo(slot->file, baseDirectory);
    return preset;
}

SceneFile readScene(const Node& root, std::string_view source, const std::string& baseDirectory)
{
    root.expectObject({"format", "version", "preset", "mesh", "furOn", "furOff", "furScale", "animation",
                       "time", "turntable", "camera", "stage", "background"});
    json::expectFormat(root, kSceneFormat, kSceneVersion);
    SceneFile scene;
    const Node preset = root.child("preset");
    if (preset.value().is_object()) {
        // Its own rules, its own messages: the source says where it sits.
        scene.embeddedPreset = withFilesResolved(
            parsePreset(preset.value().dump(), std::string(source) + " (its embedded preset)"), baseDirectory,
            true);
        scene.preset.clear();
    } else {
        scene.preset = fileOrName(preset, baseDirectory);
    }
    if (root.has("mesh"))
        scene.mesh = fileOrName(root.child("mesh"), baseDirectory);
    if (root.has("furOn"))
        scene.furOn = names(root.child("furOn"));
    if (root.has("furOff"))
        scene.furOff = names(root.child("furOff"));
    if (root.has("furScale")) {
        const Node s = root.child("furScale");
        if (s.value().is_number()) {
            scene.furScale = numberText(s.number(kSceneFurScale));
        } else {
            scene.furScale = s.string();
            if (scene.furScale != "fit" && scene.furScale != "real")
                s.fail("expected \"fit\", \"real\" or a number of mesh units per centimetre, got " +
                       json::describe(s.value()));
        }
    }
    if (root.has("animation")) {
        const Node a = root.child("animation");
        a.expectObject({"clip", "time"});
        scene.animation = SceneAnimation{a.child("clip").string(),
                                         a.has("time") ? a.child("time").number(kSceneTime) : 0.0};
        if (scene.animation->clip.empty())
            a.child("clip").fail("the clip's name is empty");
    }
    if (root.has("time"))
        scene.time = root.child("time").number(kSceneTime);
    if (root.has("turntable"))
        scene.turntable = root.child("turntable").boolean();
    if (root.has("camera")) {
        const Node c = root.child("camera");
        c.expectObject({"eye", "target", "fov"});
        SceneCamera camera{point(c.child("eye")), point(c.child("target")),
                           c.has("fov") ? c.child("fov").number(kSceneFov) : 30.0};
        if (camera.eye == camera.target)
            c.child("target").fail("the camera's eye and target are the same point");
        scene.camera = camera;
    }
    if (root.has("background")) {
        const std::vector<double> c = root.child("background").numbers(3, Range{0.0, 1.0});
        scene.background = glm::dvec3(c[0], c[1], c[2]);
    }
    if (root.has("stage")) {
        const Node s = root.child("stage");
        if (!s.value().is_object())
            s.fail("expected a stage object (the stage file format), got " + json::describe(s.value()));
        scene.stage = withEnvironmentAbsolute(
            parseStage(s.value().dump(), std::string(source) + " (its stage)", baseDirectory), baseDirectory);
    }
    return scene;
}

} // namespace

SceneFile parseScene(std::string_view jsonText, std::string_view source, const std::string& baseDirectory)
{
    const Json doc = json::parse(jsonText, source);
    return readScene(Node(doc, "", source), source, baseDirectory);
}

SceneFile loadSceneFile(const std::string& path)
{
    return parseScene(readTextFile(path, "scene file"), path,
                      std::filesystem::path(path).parent_path().string());
}

std::string sceneToJson(const SceneFile& scene, const std::string& baseDirectory)
{
    Json doc = {{"format", kSceneFormat}, {"version", kSceneVersion}};
    if (scene.embeddedPreset)
        doc["preset"] =
            Json::parse(presetToJson(withFilesResolved(*scene.embeddedPreset, baseDirectory, false)));
    else
        doc["preset"] = relativeTo(scene.preset, baseDirectory);
    doc["mesh"] = relativeTo(scene.mesh, baseDirectory);
    if (!scene.furOn.empty())
        doc["furOn"] = scene.furOn;
    if (!scene.furOff.empty())
        doc["furOff"] = scene.furOff;
    if (scene.furScale == "fit" || scene.furScale == "real")
        doc["furScale"] = scene.furScale;
    else if (!scene.furScale.empty())
        doc["furScale"] = std::stod(scene.furScale);
    if (scene.animation)
        doc["animation"] = {{"clip", scene.animation->clip}, {"time", scene.animation->time}};
    doc["time"] = scene.time;
    doc["turntable"] = scene.turntable;
    if (scene.camera)
        doc["camera"] = {{"eye", {scene.camera->eye.x, scene.camera->eye.y, scene.camera->eye.z}},
                         {"target", {scene.camera->target.x, scene.camera->target.y, scene.camera->target.z}},
                         {"fov", scene.camera->fovYDegrees}};
    if (scene.background)
        doc["background"] = {scene.background->r, scene.background->g, scene.background->b};
    if (scene.stage) {
        doc["stage"] = Json::parse(stageToJson(withEnvironmentRelative(*scene.stage, baseDirectory)));
    }
    return doc.dump(2) + "\n";
}

void saveSceneFile(const SceneFile& scene, const std::string& path)
{
    writeFileAtomically(path, sceneToJson(scene, std::filesystem::path(path).parent_path().string()));
}

bool isScenePath(std::string_view path)
{
    if (path.size() < kSceneSuffix.size())
        return false;
    const std::string_view tail = path.substr(path.size() - kSceneSuffix.size());
    return std::equal(tail.begin(), tail.end(), kSceneSuffix.begin(),
                      [](char a, char b) { return std::tolower(static_cast<unsigned char>(a)) == b; });
}

} // namespace fur
