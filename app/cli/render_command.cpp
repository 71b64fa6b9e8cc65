#include "commands.hpp"

#include <fur/base/error.hpp>
#include <fur/image/image_io.hpp>
#include <fur/preset/builtin_presets.hpp>
#include <fur/preset/sources.hpp>
#include <fur/render/offscreen.hpp>
#include <fur/render/renderer.hpp>
#include <fur/texture/material_textures.hpp>

#include <glm/geometric.hpp>

#include <chrono>
#include <filesystem>
#include <iostream>

namespace furcli {

const char* const kRenderHelp = R"(usage: fur render [OPTIONS]

Renders a preset on a mesh into a PNG, headless (EGL, no display needed).

  --preset FILE|NAME     preset file or built-in (leopard, cow, chick, timber-wolf, moss);
                         default leopard
  --mesh FILE|SHAPE      .gltf/.glb file or box, sphere, torus, plane; default box
  --size WxH             image size; default 1280x720
  --time SECONDS         animation time for the wind (default 0)
  --yaw RADIANS          the model's turn about +Z (default 0)
  --camera demo|orbit    demo: the original demo's fixed camera (default for the box);
                         orbit: frames the mesh automatically (default for other meshes)
  --eye X,Y,Z --target X,Y,Z --fov DEG
                         a camera of your own (near/far fitted to the mesh)
  --orbit-yaw RAD --orbit-pitch RAD
                         direction of the orbit camera (default 0.6, 0.5)
  --shells N|auto        draw N shells instead of the authored count; auto: as many as the
                         fur's depth on screen needs (the preset's LOD settings)
  --diffuse IMAGE        use this file for the diffuse slot
  --alpha IMAGE          use this file for the alpha (strand mask) slot
  --background R,G,B     clear colour (default 0.3,0.3,0.3)
  --samples N            multisampling (default 0: none, as the original demo's parity)
  --stats                print frame statistics
  --out FILE.png         output (default fur.png)
)";

int renderCommand(Arguments& args)
{
    const std::string presetArg = args.option("--preset").value_or("leopard");
    const std::string meshArg = args.option("--mesh").value_or("box");
    const auto [width, height] = parseSize(args.option("--size").value_or("1280x720"), "--size");
    const double time = parseNumber(args.option("--time").value_or("0"), "--time");
    const double yaw = parseNumber(args.option("--yaw").value_or("0"), "--yaw");
    const auto cameraKind = args.option("--camera");
    const auto eye = args.option("--eye");
    const auto target = args.option("--target");
    const auto fov = args.option("--fov");
    const double orbitYaw = parseNumber(args.option("--orbit-yaw").value_or("0.6"), "--orbit-yaw");
    const double orbitPitch = parseNumber(args.option("--orbit-pitch").value_or("0.5"), "--orbit-pitch");
    const auto shells = args.option("--shells");
    const auto diffuse = args.option("--diffuse");
    const auto alpha = args.option("--alpha");
    const auto background = parseList(args.option("--background").value_or("0.3,0.3,0.3"), 3, "--background");
    const int samples = parseInteger(args.option("--samples").value_or("0"), "--samples");
    const bool printStats = args.flag("--stats");
    const std::string out = args.option("--out").value_or("fur.png");
    if (!args.positionals().empty())
        throw UsageError("unexpected argument " + args.positionals().front());
    if (cameraKind && *cameraKind != "demo" && *cameraKind != "orbit")
        throw UsageError("--camera must be demo or orbit, got '" + *cameraKind + "'");
    if (eye.has_value() != target.has_value())
        throw UsageError("--eye and --target go together");

    fur::PresetSource source = fur::loadPresetByNameOrFile(presetArg);
    if (diffuse)
        source.preset.textures.diffuse =
            fur::TextureSlot::fromFile(std::filesystem::absolute(*diffuse).string());
    if (alpha)
        source.preset.textures.alpha = fur::TextureSlot::fromFile(std::filesystem::absolute(*alpha).string());
    const fur::ImportedMesh mesh = fur::loadMeshByNameOrFile(meshArg);
    for (const std::string& w : mesh.warnings)
        std::cerr << "warning: " << meshArg << ": " << w << "\n";

    fur::OffscreenContext context;
    fur::Renderer renderer;
    fur::MaterialTextures textures =
        fur::loadMaterialTextures(source.preset.textures, source.path, fur::Renderer::maxTextureSize());
    for (const std::string& w : textures.warnings)
        std::cerr << "warning: " << w << "\n";
    renderer.setPreset(source.preset);
    renderer.setMesh(mesh.mesh);
    renderer.setTextures(textures);
    fur::OffscreenFramebuffer framebuffer(width, height, samples);

    fur::FrameParams frame;
    frame.model = fur::turntable(yaw);
    frame.timeSeconds = time;
    frame.background = {background[0], background[1], background[2], 1.0};
    if (shells && *shells == "auto") {
        // The preset's LOD rule, even when the preset itself keeps the authored count.
        source.preset.lod.enabled = true;
        renderer.setPreset(source.preset);
    } else if (shells) {
        frame.shellCount = parseInteger(*shells, "--shells");
        if (frame.shellCount < 1 || frame.shellCount > fur::limits::kMaxLayers)
            throw UsageError("--shells must be 1.." + std::to_string(fur::limits::kMaxLayers) + " or auto");
    }
    // The fur's reach (sway included) must stay inside the clip planes.
    const fur::Bounds furBounds = renderer.furBounds().transformed(frame.model);
    const bool useDemoCamera = cameraKind ? *cameraKind == "demo" : meshArg == "box";
    if (eye) {
        const auto e = parseList(*eye, 3, "--eye");
        const auto t = parseList(*target, 3, "--target");
        frame.camera.eye = {e[0], e[1], e[2]};
        frame.camera.target = {t[0], t[1], t[2]};
        frame.camera.up = {0.0, 0.0, 1.0};
        if (std::abs(glm::dot(glm::normalize(frame.camera.target - frame.camera.eye), frame.camera.up)) >
            0.999)
            frame.camera.up = {0.0, 1.0, 0.0};
        frame.camera.fovYDegrees = fov ? parseNumber(*fov, "--fov") : 30.0;
        fur::fitClipPlanes(frame.camera, furBounds);
    } else if (useDemoCamera) {
        frame.camera = fur::demoCamera();
        if (fov)
            frame.camera.fovYDegrees = parseNumber(*fov, "--fov");
        // The demo's near 20 / far 1000 suit its box; other meshes get planes
        // from their own bounds (DESIGN.md §8).
        if (meshArg != "box")
            fur::fitClipPlanes(frame.camera, furBounds);
    } else {
        fur::OrbitCamera orbit;
        orbit.yaw = orbitYaw;
        orbit.pitch = orbitPitch;
        if (fov)
            orbit.fovYDegrees = parseNumber(*fov, "--fov");
        orbit.frame(furBounds, double(width) / height);
        frame.camera = orbit.toCamera(furBounds);
    }
    if (frame.camera.fovYDegrees <= 0.0 || frame.camera.fovYDegrees >= 180.0)
        throw UsageError("--fov must be between 0 and 180 degrees");

    const auto start = std::chrono::steady_clock::now();
    const fur::FrameStats stats =
        renderer.render(frame, {framebuffer.framebuffer(), 0, 0, framebuffer.width(), framebuffer.height()});
    const fur::Image image = framebuffer.read();
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    fur::writePng(image, out);
    if (printStats) {
        std::cout << "renderer:   " << fur::Renderer::contextDescription() << " (EGL " << context.platform()
                  << ")\n"
                  << "preset:     " << source.preset.name << "\n"
                  << "mesh:       " << meshArg << " (" << mesh.mesh.vertexCount() << " vertices, "
                  << mesh.mesh.triangleCount() << " triangles)\n"
                  << "shells:     " << stats.shellsDrawn << " drawn / " << stats.shellsAuthored << " authored"
                  << " (sampled with " << stats.shellCount << (stats.adaptive ? ", adaptive" : "") << "; "
                  << stats.shellsTrimmed << " trimmed as invisible)\n"
                  << "fur depth:  " << stats.furDepthPixels << " px on screen\n"
                  << "culled:     " << (stats.culled ? "yes, the fur is outside the view" : "no") << "\n"
                  << "triangles:  " << stats.triangles << "\n"
                  << "draw calls: " << stats.drawCalls << " (" << stats.instancedDrawCalls << " instanced)\n"
                  << "variant:    " << stats.variant << "\n"
                  << "frame:      " << ms << " ms (first frame, includes read-back)\n";
    }
    std::cout << "wrote " << out << " (" << width << "x" << height << ")\n";
    return 0;
}

} // namespace furcli
