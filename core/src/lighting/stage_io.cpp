#include "base/json_reader.hpp"
#include "base/paths.hpp"
#include "base/text_file.hpp"
#include "image/area_downscale.hpp"

#include <fur/base/atomic_file.hpp>
#include <fur/base/error.hpp>
#include <fur/image/image_io.hpp>
#include <fur/lighting/stage_io.hpp>

#include <fur/image/colour_space.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>

namespace fur {

using Json = nlohmann::ordered_json;
using json::Node;

namespace {

constexpr std::array<std::string_view, 2> kSpaces = {"world", "camera"};
constexpr std::array<std::string_view, 3> kAmbientKinds = {"none", "hemisphere", "environment"};
constexpr std::array<std::string_view, 2> kToneMappings = {"none", "filmic"};
constexpr std::array<std::string_view, 3> kBackdrops = {"colour", "environment", "blurred environment"};

glm::dvec3 readColour(const Node& n)
{
    const auto c = n.numbers(3, limits::kLightColour);
    return {c[0], c[1], c[2]};
}

Json writeColour(const glm::dvec3& c)
{
    return {c.r, c.g, c.b};
}

Stage readStage(const Node& root, const std::string& baseDirectory, std::vector<std::string>* warnings)
{
    root.expectObject(
        {"format", "version", "lights", "ambient", "exposure", "toneMapping", "backdrop", "shadowMapSize"});
    json::expectFormat(root, kStageFormat, kStageVersion);
    Stage stage;
    if (root.has("exposure"))
        stage.exposure = root.child("exposure").number(limits::kExposure);
    if (root.has("toneMapping"))
        stage.toneMapping = static_cast<ToneMapping>(root.child("toneMapping").choice(kToneMappings));
    // Kept with any ambient (the editor keeps the choice for when an
    // environment is chosen again); shown only with an environment.
    if (root.has("backdrop"))
        stage.backdrop = static_cast<Backdrop>(root.child("backdrop").choice(kBackdrops));
    if (root.has("shadowMapSize"))
        stage.shadowMapSize =
            root.child("shadowMapSize").integer(limits::kMinShadowMapSize, limits::kMaxShadowMapSize);
    const Node lights = root.child("lights");
    const std::size_t count = lights.arraySize();
    if (count > std::size_t(kMaxStageLights))
        lights.fail(std::to_string(count) + " lights; a stage has 0 to " + std::to_string(kMaxStageLights));
    for (std::size_t i = 0; i < count; ++i) {
        const Node l = lights.element(i);
        l.expectObject({"azimuth", "elevation", "colour", "intensity", "space", "shadows"});
        DirectionalLight light;
        light.azimuthDegrees = l.child("azimuth").number(limits::kLightAngle);
        light.elevationDegrees = l.child("elevation").number(limits::kLightElevation);
        light.colour = readColour(l.child("colour"));
        light.intensity = l.child("intensity").number(limits::kLightIntensity);
        light.space = static_cast<LightSpace>(l.child("space").choice(kSpaces));
        if (l.has("shadows"))
            light.shadows = l.child("shadows").boolean();
        stage.lights.push_back(light);
    }
    const Node a = root.child("ambient");
    Ambient& ambient = stage.ambient;
    ambient.kind = static_cast<AmbientKind>(a.child("type").choice(kAmbientKinds));
    // The hemisphere needs its colours; the other kinds may keep them (the
    // editor does, for when the hemisphere is chosen again).
    const bool hemisphere = ambient.kind == AmbientKind::Hemisphere;
    const bool environment = ambient.kind == AmbientKind::Environment;
    if (environment)
        a.expectObject({"type", "file", "intensity", "sky", "ground", "rotation"});
    else
        a.expectObject({"type", "sky", "ground", "intensity"});
    if (hemisphere || a.has("sky"))
        ambient.sky = readColour(a.child("sky"));
    if (hemisphere || a.has("ground"))
        ambient.ground = readColour(a.child("ground"));
    if (ambient.kind != AmbientKind::None || a.has("intensity"))
        ambient.intensity = a.child("intensity").number(limits::kLightIntensity);
    if (environment) {
        ambient.environmentFile = a.child("file").string();
        if (ambient.environmentFile.empty())
            a.child("file").fail("the file path is empty");
        if (a.has("rotation"))
            ambient.rotationDegrees = a.child("rotation").number(limits::kEnvironmentRotation);
        LoadedEnvironment env = loadEnvironment(resolveRelativeTo(ambient.environmentFile, baseDirectory));
        useEnvironment(ambient, ambient.environmentFile, env);
        if (warnings)
            warnings->insert(warnings->end(), env.warnings.begin(), env.warnings.end());
    }
    return stage;
}

} // namespace

LoadedEnvironment loadEnvironment(const std::string& path)
{
    // A device or a folder is no image (and /dev/zero would never end).
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw Error::at(path, "environment",
                        std::filesystem::exists(path, ec) ? "not a regular file" : "no such file");
    LoadedImage loaded = loadImage(path, kBackdropMaxWidth);
    const Image& image = loaded.image;
    if (image.width != 2 * image.height && std::abs(image.width - 2 * image.height) > 1)
        throw Error::at(path, "environment",
                        "expected an equirectangular image twice as wide as tall, got " +
                            std::to_string(image.width) + "x" + std::to_string(image.height));
    // Radiance below 0 has no meaning; loadImage already made every texel finite.
    Image radiance = image;
    long long negative = 0;
    for (float& v : radiance.pixels)
        if (v < 0.0f) {
            v = 0.0f;
            ++negative;
        }
    LoadedEnvironment env;
    env.warnings = std::move(loaded.warnings);
    if (negative > 0)
        env.warnings.push_back(path + ": " + std::to_string(negative) + " negative values set to 0");
    // The projection from at most kEnvironmentProjectionSize texels wide,
    // the backdrop from the image as loaded. An LDR image holds sRGB-encoded
    // colours: lit frames (linear light) take it decoded, light and
    // backdrop alike (the backdrop is only ever drawn behind lit fur); an
    // unlit preset's bare parts are lit by its values as stored.
    env.irradiance = irradianceFromEquirectangular(downscaledToWidth(radiance, kEnvironmentProjectionSize));
    Image linear = radiance;
    if (!radiance.highDynamicRange) {
        for (std::size_t i = 0; i < linear.pixels.size(); ++i)
            if (linear.channels != 4 || i % 4 != 3)
                linear.pixels[i] = float(srgbToLinear(double(linear.pixels[i])));
        env.linearIrradiance =
            irradianceFromEquirectangular(downscaledToWidth(linear, kEnvironmentProjectionSize));
    } else {
        env.linearIrradiance = env.irradiance;
    }
    env.picture = std::make_shared<const EnvironmentPicture>(environmentPicture(linear));
    return env;
}

void useEnvironment(Ambient& ambient, const std::string& file, const LoadedEnvironment& loaded)
{
    ambient.kind = AmbientKind::Environment;
    ambient.environmentFile = file;
    ambient.environment = loaded.irradiance;
    ambient.environmentLinear = loaded.linearIrradiance;
    ambient.picture = loaded.picture;
}

Stage parseStage(std::string_view jsonText, std::string_view source, const std::string& baseDirectory,
                 std::vector<std::string>* warnings)
{
    const nlohmann::json doc = json::parse(jsonText, source);
    return readStage(Node(doc, "", source), baseDirectory, warnings);
}

Stage loadStageFile(const std::string& path, std::vector<std::string>* warnings)
{
    return parseStage(readTextFile(path, "stage file"), path,
                      std::filesystem::path(path).parent_path().string(), warnings);
}

std::string stageToJson(const Stage& stage)
{
    Json lights = Json::array();
    for (const DirectionalLight& l : stage.lights) {
        Json light = {{"azimuth", l.azimuthDegrees},
                      {"elevation", l.elevationDegrees},
                      {"colour", writeColour(l.colour)},
                      {"intensity", l.intensity},
                      {"space", kSpaces.at(std::size_t(l.space))}};
        if (l.shadows) // written only when set, as the stage's own options below
            light["shadows"] = true;
        lights.push_back(light);
    }
    const Ambient& a = stage.ambient;
    Json ambient = {{"type", kAmbientKinds.at(std::size_t(a.kind))}};
    if (a.kind == AmbientKind::Environment) {
        ambient["file"] = a.environmentFile;
        if (a.rotationDegrees != 0.0)
            ambient["rotation"] = a.rotationDegrees;
    }
    ambient["sky"] = writeColour(a.sky);
    ambient["ground"] = writeColour(a.ground);
    ambient["intensity"] = a.intensity;
    Json doc = {
        {"format", kStageFormat}, {"version", kStageVersion}, {"lights", lights}, {"ambient", ambient}};
    // Written only when set: a stage without them reads and writes as before.
    if (stage.exposure != 0.0)
        doc["exposure"] = stage.exposure;
    if (stage.toneMapping != ToneMapping::None)
        doc["toneMapping"] = kToneMappings.at(std::size_t(stage.toneMapping));
    if (stage.backdrop != Backdrop::Colour)
        doc["backdrop"] = kBackdrops.at(std::size_t(stage.backdrop));
    if (stage.shadowMapSize != kDefaultShadowMapSize)
        doc["shadowMapSize"] = stage.shadowMapSize;
    return doc.dump(2) + "\n";
}

void saveStageFile(const Stage& stage, const std::string& path)
{
    writeFileAtomically(path, stageToJson(stage));
}

Stage withEnvironmentAbsolute(Stage stage, const std::string& folder)
{
    if (stage.ambient.kind == AmbientKind::Environment)
        stage.ambient.environmentFile = resolveRelativeTo(stage.ambient.environmentFile, folder);
    return stage;
}

Stage withEnvironmentRelative(Stage stage, const std::string& folder)
{
    if (stage.ambient.kind == AmbientKind::Environment)
        stage.ambient.environmentFile = relativeTo(stage.ambient.environmentFile, folder);
    return stage;
}

DirectionalLight parseLightFlag(std::string_view text, std::string_view flag)
{
    std::vector<double> values;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t comma = std::min(text.find(',', start), text.size());
        const std::string_view part = text.substr(start, comma - start);
        double v = 0.0;
        const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), v);
        if (part.empty() || ec != std::errc() || end != part.data() + part.size() || !std::isfinite(v))
            throw Error::at(flag, std::string(text),
                            "expected AZIMUTH,ELEVATION,INTENSITY[,R,G,B] (numbers), \"" + std::string(part) +
                                "\" is not a number");
        values.push_back(v);
        start = comma + 1;
    }
    if (values.size() != 3 && values.size() != 6)
        throw Error::at(flag, std::string(text),
                        "expected AZIMUTH,ELEVATION,INTENSITY[,R,G,B]: 3 or 6 numbers, got " +
                            std::to_string(values.size()));
    const auto check = [&](double v, Range r, const char* what) {
        if (v < r.min || v > r.max)
            throw Error::at(flag, std::string(text),
                            std::string(what) + " " + std::to_string(v) + " is outside " +
                                json::formatRange(r));
        return v;
    };
    DirectionalLight light;
    light.space = LightSpace::World;
    light.azimuthDegrees = check(values[0], limits::kLightAngle, "azimuth");
    light.elevationDegrees = check(values[1], limits::kLightElevation, "elevation");
    light.intensity = check(values[2], limits::kLightIntensity, "intensity");
    if (values.size() == 6)
        for (int c = 0; c < 3; ++c)
            light.colour[c] = check(values[std::size_t(3 + c)], limits::kLightColour, "colour");
    return light;
}

} // namespace fur
