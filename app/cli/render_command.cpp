// render: one frame of a preset on a mesh to a PNG, on the GPU (headless
// EGL) or with the CPU reference renderer.

#include "commands.hpp"
#include "stage_options.hpp"

#include <fur/base/error.hpp>
#include <fur/exchange/gltf_fur.hpp>
#include <fur/image/image_io.hpp>
#include <fur/material/base_colours.hpp>
#include <fur/material/material_textures.hpp>
#include <fur/mesh/fur_parts.hpp>
#include <fur/reference/reference_renderer.hpp>
#include <fur/render/fur_scale.hpp>
#include <fur/render/offscreen.hpp>
#include <fur/render/posed_frame.hpp>
#include <fur/render/renderer.hpp>
#include <fur/render/shell_plan.hpp>
#include <fur/scene/scene_file.hpp>
#include <fur/sources/sources.hpp>

#include <glm/geometric.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

namespace furcli {

namespace {

struct RenderOptions {
    std::string preset = "leopard";
    std::string mesh = "box";
    std::string size = "1280x720";
    double time = 0.0;
    double yaw = 0.0;
    std::string camera; // empty: demo for the box, orbit otherwise
    std::vector<double> eye, target;
    double fov = 0.0;
    double orbitYaw = 0.6, orbitPitch = 0.5;
    std::string shells;
    bool prefiltered = false;
    bool prefilteredStack = false;
    std::string diffuse, alpha;
    std::vector<double> background{0.3, 0.3, 0.3};
    int samples = 0;
    std::string precision = "8bit";
    bool reference = false;
    bool stats = false;
    std::string out = "fur.png";
    StageOptions stage;
    std::string animation;                  // a clip's name or index; empty: the rest pose
    std::string furScale;                   // fit, real or a number; empty: the mesh's default
    std::vector<std::string> furOn, furOff; // node, mesh or material names
    CLI::Option* fovOption = nullptr;
    // --scene FILE: its fields where no flag gave them (applyScene).
    std::string scene;
    CLI::App* app = nullptr;
    std::optional<fur::Preset> scenePreset; // the scene's embedded preset
    std::optional<double> clipTime;         // the scene's clip time (else --time)
    bool turntable = false;                 // the scene's turntable: the editor's turn at `time`
    bool sceneFov = false;                  // the scene's camera gave the field of view
};

// The scene file's fields (docs/scene-format.md) where no flag gave them:
// flags override the scene, field by field.
void applyScene(RenderOptions& o)
{
    const fur::SceneFile scene = fur::loadSceneFile(o.scene);
    const auto given = [&](const char* flag) { return o.app->count(flag) > 0; };
    if (!given("--preset")) {
        if (scene.embeddedPreset)
            o.scenePreset = scene.embeddedPreset;
        else
            o.preset = scene.preset;
    }
    if (!given("--mesh"))
        o.mesh = scene.mesh;
    if (!given("--fur-on") && !given("--fur-off")) {
        o.furOn = scene.furOn;
        o.furOff = scene.furOff;
    }
    if (!given("--fur-scale"))
        o.furScale = scene.furScale;
    if (!given("--animation") && scene.animation) {
        o.animation = scene.animation->clip;
        if (!given("--time"))
            o.clipTime = scene.animation->time;
    }
    if (!given("--time"))
        o.time = scene.time;
    o.turntable = scene.turntable && !given("--yaw");
    if (scene.camera && !given("--eye") && !given("--camera")) {
        o.eye = {scene.camera->eye.x, scene.camera->eye.y, scene.camera->eye.z};
        o.target = {scene.camera->target.x, scene.camera->target.y, scene.camera->target.z};
        if (!given("--fov")) {
            o.fov = scene.camera->fovYDegrees;
            o.sceneFov = true;
        }
    }
    if (!given("--stage") && scene.stage)
        o.stage.base = scene.stage;
    if (!given("--background") && scene.background)
        o.background = {scene.background->r, scene.background->g, scene.background->b};
}

// What the renderer's furBounds() gives, from the same public pieces, for
// the mesh in `pose`, so that --reference frames it without a GL context.
fur::Bounds furBoundsOf(const fur::Preset& preset, const fur::Mesh& mesh, const fur::Pose& pose,
                        double furScale, const fur::MaterialTextures& t)
{
    return fur::furBounds(preset, fur::DeformationBounds(mesh).at(pose),
                          fur::contentMaxima(preset, mesh, t).length, furScale);
}

// ... of the parts with fur alone: what the orbit camera frames, so a
// character is framed, not the platform it stands on.
fur::Bounds furredFurBoundsOf(const fur::Preset& preset, const fur::Mesh& mesh, const fur::FrameParams& frame,
                              const fur::MaterialTextures& t)
{
    return fur::furBounds(preset, fur::furredBounds(mesh, frame.bareParts, frame.pose),
                          fur::contentMaxima(preset, mesh, t).length, frame.furScale);
}

// The --animation clip's index (-1: none, the rest pose).
int clipFor(const RenderOptions& o, const fur::ImportedMesh& mesh)
{
    int clip = -1;
    if (!o.animation.empty()) {
        const std::optional<int> found = mesh.rig.findClip(o.animation);
        if (!found) {
            std::string names;
            for (std::size_t i = 0; i < mesh.rig.clips.size(); ++i)
                names += (i ? ", " : "") + std::to_string(i) + " '" + mesh.rig.clips[i].name + "'";
            throw UsageError("--animation " + o.animation + ": " + o.mesh +
                             (names.empty() ? " has no animations" : " has " + names));
        }
        clip = *found;
    }
    return clip;
}

fur::Camera cameraFor(const RenderOptions& o, const fur::Bounds& furBounds, const fur::Bounds& framed,
                      double aspect, const glm::dvec3& up)
{
    const bool fov = o.fovOption->count() > 0 || o.sceneFov;
    if (!o.eye.empty()) {
        fur::Camera camera;
        camera.eye = {o.eye[0], o.eye[1], o.eye[2]};
        camera.target = {o.target[0], o.target[1], o.target[2]};
        camera.up = up;
        if (std::abs(glm::dot(glm::normalize(camera.target - camera.eye), camera.up)) > 0.999)
            camera.up = fur::orbitBasis(up).side;
        camera.fovYDegrees = fov ? o.fov : 30.0;
        fur::fitClipPlanes(camera, furBounds);
        return camera;
    }
    if (o.camera.empty() ? o.mesh == "box" : o.camera == "demo") {
        fur::Camera camera = fur::demoCamera();
        if (fov)
            camera.fovYDegrees = o.fov;
        // The demo's near 20 / far 1000 suit its box; other meshes get planes
        // from their own bounds (docs/design.md, "Numerical stability").
        if (o.mesh != "box")
            fur::fitClipPlanes(camera, furBounds);
        return camera;
    }
    fur::OrbitCamera orbit;
    orbit.up = up;
    orbit.yaw = o.orbitYaw;
    orbit.pitch = o.orbitPitch;
    if (fov)
        orbit.fovYDegrees = o.fov;
    orbit.frame(framed, aspect);
    return orbit.toCamera(furBounds); // the clip planes hold everything there is
}

void printStats(const fur::FrameStats& stats, const fur::Preset& preset, const RenderOptions& o,
                const fur::Mesh& mesh, const fur::FrameParams& frame, double ms, const std::string& renderer)
{
    std::cout << "renderer:   " << renderer << "\n"
              << "preset:     " << preset.name << "\n"
              << "mesh:       " << o.mesh << " (" << mesh.vertexCount() << " vertices, "
              << mesh.triangleCount() << " triangles)\n"
              << "fur scale:  " << frame.furScale << " mesh units per preset unit (1 cm)\n";
    if (!mesh.parts.empty())
        std::cout << "parts:      " << frame.bareParts.size() << " of " << mesh.parts.size()
                  << " without fur\n";
    if (!o.reference)
        std::cout << "shells:     " << stats.shellsDrawn << " drawn / " << stats.shellsAuthored << " authored"
                  << " (sampled with " << stats.shellCount << (stats.adaptive ? ", adaptive" : "")
                  << (stats.prefiltered ? stats.prefilteredStack ? ", prefiltered, stacked" : ", prefiltered"
                                        : "")
                  << (stats.addedShells ? ", close-up: shells added" : "") << "; " << stats.shellsTrimmed
                  << " trimmed as invisible)\n"
                  << "blending:   " << (stats.floatBlended ? "half float" : "in the 8-bit target")
                  << (stats.addedShells ? " (the added shells need it)" : "") << "\n"
                  << "fur depth:  " << stats.furDepthPixels << " px on screen\n"
                  << "culled:     " << (stats.culled ? "yes, the fur is outside the view" : "no") << "\n"
                  << "triangles:  " << stats.triangles << "\n"
                  << "draw calls: " << stats.drawCalls << " (" << stats.instancedDrawCalls << " instanced)\n"
                  << "variant:    " << stats.variant << "\n";
    std::cout << "frame:      " << ms << " ms (first frame, includes read-back)\n";
}

int run(RenderOptions& o)
{
    const auto [width, height] = parseSize(o.size, "--size");
    const bool floatBlend = o.precision == "float";
    if (o.reference && o.samples > 0)
        throw UsageError("--reference draws without multisampling: leave --samples at 0");
    if (!o.scene.empty())
        applyScene(o);

    const fur::ImportedMesh mesh = fur::loadMeshByNameOrFile(o.mesh);
    for (const std::string& w : mesh.warnings)
        std::cerr << "warning: " << o.mesh << ": " << w << "\n";
    // Fur exported with the mesh (fur export --gltf) is drawn where no flag
    // or scene names a preset; its parts and scale go with it.
    const bool presetNamed = o.app->count("--preset") > 0 || !o.scene.empty();
    std::optional<fur::EmbeddedFur> embedded;
    if (!presetNamed && !fur::isBuiltinShapeName(o.mesh))
        embedded = fur::readEmbeddedFur(mesh.mesh, o.mesh);
    if (embedded)
        for (const std::string& w : embedded->warnings)
            std::cerr << "warning: " << o.mesh << ": " << w << "\n";

    fur::PresetSource source = embedded        ? fur::PresetSource{embedded->preset, o.mesh}
                               : o.scenePreset ? fur::PresetSource{*o.scenePreset, o.scene}
                                               : fur::loadPresetByNameOrFile(o.preset);
    if (!o.diffuse.empty())
        source.preset.textures.diffuse =
            fur::TextureSlot::fromFile(std::filesystem::absolute(o.diffuse).string());
    if (!o.alpha.empty())
        source.preset.textures.alpha =
            fur::TextureSlot::fromFile(std::filesystem::absolute(o.alpha).string());

    fur::FrameParams frame;
    const glm::dvec3 up(mesh.mesh.up);
    frame.model = o.turntable
                      ? fur::turntableAbout(o.time * fur::kDemoTurnRate, up, mesh.mesh.bounds().centre())
                      : fur::turntable(o.yaw, up);
    frame.timeSeconds = o.time;
    fur::poseFrame(frame, mesh.rig, clipFor(o, mesh), o.clipTime.value_or(o.time), source.preset);
    try {
        frame.bareParts = embedded && o.furOn.empty() && o.furOff.empty()
                              ? embedded->bareParts
                              : fur::bareParts(mesh.mesh, o.furOn, o.furOff);
    } catch (const fur::Error& e) {
        throw UsageError(e.what());
    }
    // Fitted to the parts with fur: a character's, not its props'.
    const fur::FurScale scale = !o.furScale.empty() ? *fur::parseFurScale(o.furScale)
                                : embedded ? fur::FurScale{fur::FurScale::Mode::Value, embedded->furScale}
                                           : fur::defaultFurScale(mesh.mesh);
    frame.furScale = scale.resolve(mesh.mesh, frame.bareParts);
    frame.background = {o.background[0], o.background[1], o.background[2], 1.0};
    frame.precision = floatBlend ? fur::BlendPrecision::Float : fur::BlendPrecision::Target;
    frame.stage = o.stage.build();
    if (o.shells == "auto")
        source.preset.lod.enabled = true; // the preset's LOD rule, even where the preset keeps its count
    else if (!o.shells.empty())
        frame.shellCount = std::stoi(o.shells); // checked by the option
    frame.prefiltered = o.prefiltered;
    frame.prefilteredStack = o.prefilteredStack;

    // The GL context first: its texture size limit decides how textures load.
    std::unique_ptr<fur::OffscreenContext> context;
    if (!o.reference)
        context = std::make_unique<fur::OffscreenContext>();
    const int maxTextureSize = o.reference ? 16384 : fur::Renderer::maxTextureSize();
    fur::MaterialTextures textures =
        fur::loadMaterialTextures(source.preset.textures, source.path, maxTextureSize);
    // The mesh's own colours, decoded only where this frame shows them.
    textures.baseColours =
        fur::loadBaseColours(mesh.mesh, fur::baseColoursInUse(mesh.mesh, source.preset, frame.bareParts),
                             maxTextureSize, &textures.warnings);
    for (const std::string& w : textures.warnings)
        std::cerr << "warning: " << w << "\n";
    // The fur's reach (sway included) must stay inside the clip planes.
    const fur::Bounds furBounds =
        furBoundsOf(source.preset, mesh.mesh, frame.pose, frame.furScale, textures).transformed(frame.model);
    const fur::Bounds framed =
        furredFurBoundsOf(source.preset, mesh.mesh, frame, textures).transformed(frame.model);
    frame.camera = cameraFor(o, furBounds, framed, double(width) / height, up);

    const auto start = std::chrono::steady_clock::now();
    fur::Image image;
    fur::FrameStats stats;
    std::string rendererName;
    if (o.reference) {
        std::cerr << "rendering with the CPU reference renderer (double precision, all cores; much slower "
                     "than the GPU)\n";
        fur::ReferenceOptions options;
        options.quantizeFramebuffer = !floatBlend;
        image = fur::renderReference(source.preset, mesh.mesh, textures, frame, width, height, options);
        if (floatBlend)
            fur::ditherTo8Bit(image); // as the GPU resolves its float target
        rendererName = "CPU reference renderer";
    } else {
        fur::Renderer renderer;
        renderer.setPreset(source.preset);
        renderer.setMesh(mesh.mesh);
        renderer.setTextures(textures);
        fur::OffscreenFramebuffer framebuffer(width, height, o.samples);
        stats = renderer.render(frame, {framebuffer.framebuffer(), 0, 0, width, height});
        image = framebuffer.read();
        rendererName = fur::Renderer::contextDescription() + " (EGL " + context->platform() + ")";
    }
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    fur::writePng(image, o.out);
    if (o.stats)
        printStats(stats, source.preset, o, mesh.mesh, frame, ms, rendererName);
    std::cout << "wrote " << o.out << " (" << width << "x" << height << ")\n";
    return 0;
}

} // namespace

Command addRenderCommand(CLI::App& fur)
{
    auto o = std::make_shared<RenderOptions>();
    CLI::App* app = fur.add_subcommand("render", "render a preset on a mesh to a PNG (the default command)");
    app->footer("Renders a preset on a mesh into a PNG, headless (EGL, no display needed).");
    o->app = app;
    app->add_option(
           "--scene", o->scene,
           "a scene file (.furscene: preset, mesh, fur parts and scale, clip, time, camera, stage, as "
           "the editor saves it); the other flags override its fields")
        ->type_name("FILE")
        ->check(CLI::ExistingFile);
    app->add_option("--preset", o->preset,
                    "preset file or built-in (leopard, cow, chick, timber-wolf, moss); without it a mesh "
                    "exported by fur export --gltf draws its own fur")
        ->type_name("FILE|NAME")
        ->capture_default_str();
    app->add_option("--mesh", o->mesh, ".gltf/.glb file or box, sphere, torus, plane")
        ->type_name("FILE|SHAPE")
        ->capture_default_str();
    app->add_option("--size", o->size, "image size")
        ->check(sizeCheck())
        ->type_name("WxH")
        ->capture_default_str();
    app->add_option("--time", o->time, "time for the wind and the --animation clip, seconds")
        ->check(finiteCheck())
        ->type_name("SECONDS")
        ->capture_default_str();
    app->add_option("--animation", o->animation,
                    "pose the mesh by this glTF animation clip at --time (looped; fur info lists the clips)")
        ->type_name("NAME|INDEX");
    app->add_option("--fur-scale", o->furScale,
                    "mesh units per preset unit (a centimetre): fit sizes the fur as on the demo box by the "
                    "mesh's bounding sphere (default for files), real uses the file's units (glTF: metres; "
                    "default for the built-in shapes: 1)")
        ->type_name("fit|real|N")
        ->check(CLI::Validator(
            [](std::string& s) -> std::string {
                return fur::parseFurScale(s) ? std::string()
                                             : "must be fit, real or a number > 0, got '" + s + "'";
            },
            ""));
    app->add_option(
           "--fur-on", o->furOn,
           "grow fur only on the parts with these node, mesh or material names (fur info lists them); "
           "the others show their material's base colour")
        ->delimiter(',')
        ->type_name("NAME,...");
    app->add_option("--fur-off", o->furOff, "no fur on the parts with these node, mesh or material names")
        ->delimiter(',')
        ->type_name("NAME,...");
    app->add_option("--yaw", o->yaw,
                    "the model's turn about its up axis (+Z for shapes, +Y for glTF), radians")
        ->check(finiteCheck())
        ->type_name("RADIANS")
        ->capture_default_str();
    app->add_option("--camera", o->camera,
                    "demo: the original demo's fixed camera (default for the box); orbit: frames the mesh "
                    "(default for other meshes)")
        ->check(CLI::IsMember({"demo", "orbit"}));
    CLI::Option* eye =
        app->add_option("--eye", o->eye, "a camera of your own: eye position (near/far fitted)")
            ->expected(3)
            ->delimiter(',')
            ->check(finiteCheck())
            ->type_name("X,Y,Z");
    CLI::Option* target = app->add_option("--target", o->target, "the point the --eye camera looks at")
                              ->expected(3)
                              ->delimiter(',')
                              ->check(finiteCheck())
                              ->type_name("X,Y,Z");
    eye->needs(target);
    target->needs(eye);
    o->fovOption =
        app->add_option("--fov", o->fov, "vertical field of view in degrees (default: the camera's)")
            ->check(CLI::Range(0.01, 179.99))
            ->type_name("DEG");
    app->add_option("--orbit-yaw", o->orbitYaw, "direction of the orbit camera, radians")
        ->check(finiteCheck())
        ->type_name("RAD")
        ->capture_default_str();
    app->add_option("--orbit-pitch", o->orbitPitch, "elevation of the orbit camera, radians")
        ->check(finiteCheck())
        ->type_name("RAD")
        ->capture_default_str();
    app->add_option("--shells", o->shells,
                    "draw N shells instead of the authored count (1..256); auto: as many as the fur's depth "
                    "on screen needs (the preset's LOD settings)")
        ->type_name("N|auto")
        ->check(CLI::Validator(
            [](std::string& s) -> std::string {
                if (s == "auto")
                    return {};
                return CLI::Range(1, 256)(s).empty() ? std::string()
                                                     : "must be 1..256 or auto, got '" + s + "'";
            },
            ""));
    app->add_flag("--prefiltered", o->prefiltered,
                  "with --shells N below the authored count: prefiltered shells (one read each of its "
                  "group's composite) instead of the view-ray groups; unlit unshaped presets only")
        ->needs("--shells");
    app->add_flag("--stacked", o->prefilteredStack,
                  "with --prefiltered: one drawn shell reads every prefiltered layer along the view ray "
                  "(the mesh's triangles drawn once)")
        ->needs("--prefiltered");
    app->add_option("--diffuse", o->diffuse, "use this file for the diffuse slot")->type_name("IMAGE");
    app->add_option("--alpha", o->alpha, "use this file for the alpha (strand mask) slot")
        ->type_name("IMAGE");
    app->add_option("--background", o->background, "clear colour")
        ->expected(3)
        ->delimiter(',')
        ->check(finiteCheck())
        ->type_name("R,G,B")
        ->default_str("0.3,0.3,0.3");
    app->add_option("--samples", o->samples,
                    "multisampling (0: none; the original demo's canvas has 4, as its parity frames do: "
                    "docs/parity.md)")
        ->check(CLI::Range(0, 64))
        ->capture_default_str();
    app->add_option("--precision", o->precision,
                    "8bit: shells blend in the 8-bit target (the demo); float: in half float, resolved with "
                    "ordered dithering (faint shells are not rounded away)")
        ->check(CLI::IsMember({"8bit", "float"}))
        ->capture_default_str();
    app->add_flag("--reference", o->reference,
                  "render with the CPU reference renderer (the tests' oracle) instead of the GPU; same "
                  "options, no --samples, much slower");
    addStageOptions(*app, o->stage);
    app->add_flag("--stats", o->stats, "print frame statistics");
    app->add_option("--out", o->out, "output PNG")->type_name("FILE.png")->capture_default_str();
    return {app, [o] { return run(*o); }};
}

} // namespace furcli
