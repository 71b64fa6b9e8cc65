#pragma once
// The shell fur renderer: one render path for the editor, the CLI and the
// tests. It draws into the framebuffer it is handed and restores the GL state
// it changed. Needs a current OpenGL 3.3+ core context for its whole life
// (construction, every call and destruction).

#include <fur/material/material_textures.hpp>
#include <fur/mesh/mesh.hpp>
#include <fur/preset/preset.hpp>
#include <fur/render/render_types.hpp>

#include <memory>
#include <string>

namespace fur {

struct RendererState; // render/renderer_state.hpp
struct UploadCounts;  // fur/render/renderer_diagnostics.hpp

class Renderer {
public:
    // Throws fur::Error when the context is older than OpenGL 3.3 or the
    // shaders do not compile.
    Renderer();
    ~Renderer();
    Renderer(Renderer&&) noexcept;
    Renderer& operator=(Renderer&&) noexcept;
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Uploads the mesh (positions relative to its bounds centre, so far-away
    // meshes keep their precision) unless it has the content already on the
    // GPU. Throws fur::Error for an invalid mesh.
    void setMesh(const Mesh& mesh);
    // Uploads the textures whose content changed; empty images become 1x1
    // neutral textures.
    void setTextures(const MaterialTextures& textures);
    // The maps a brush paints (fur/groom/comb_brush.hpp).
    enum class PaintableMap { Length, Direction };
    // A painted map written in place: the rectangle [x, x + width) x
    // [y, y + height) of `map`, the whole map as it now is, goes into the
    // GPU's length or direction texture without the rest being uploaded
    // (fur/render/renderer_diagnostics.hpp). Returns false, changing nothing, when the
    // texture there is not a map of that size and channel count or the
    // rectangle is not inside it, or the map's precision is not the
    // texture's (highDynamicRange: float, else 8-bit): hand the map over
    // with setTextures then.
    bool updatePaintedMap(PaintableMap which, const Image& map, int x, int y, int width, int height);
    // Parameters only: no upload. Mipmaps follow preset.textures.mipmaps.
    // A preset the file format would refuse (validatePreset) throws
    // fur::Error naming the field's path, and the renderer keeps the last.
    void setPreset(const Preset& preset);

    const Preset& preset() const;
    Bounds meshBounds() const;
    // The mesh bounds grown by the longest the fur can get (shell length,
    // length factors, sway and bend amplitude): for framing and clip planes.
    Bounds furBounds() const;
    // ... of the mesh in `pose` with the fur at `furScale` (FrameParams').
    Bounds furBounds(const Pose& pose, double furScale) const;
    // `surface` (mesh space: some parts' bounds, fur/mesh/fur_parts.hpp's
    // furredBounds) grown by the fur as furBounds grows the whole mesh's.
    Bounds furBoundsAround(const Bounds& surface, double furScale) const;

    FrameStats render(const FrameParams& params, const RenderTarget& target);

    // Whether rendering `params` into `target` now would give a different
    // image than the last render(): false when nothing changed since (mesh,
    // textures, preset, camera, target...) and nothing animates (the time
    // only matters while the wind blows). Callers skip idle frames with it.
    bool frameWouldChange(const FrameParams& params, const RenderTarget& target) const;

    // "vendor renderer version" of the current context.
    static std::string contextDescription();
    // GL_MAX_TEXTURE_SIZE of the current context: pass it to the texture
    // loaders so larger images are downscaled (with a warning) before upload.
    static int maxTextureSize();

    // Waits until the GPU has finished every command (for timing).
    static void finish();

private:
    // The probes, checks and counters (fur/render/renderer_diagnostics.hpp).
    friend class RendererDiagnostics;
    friend UploadCounts uploadCounts(const Renderer& renderer);

    std::unique_ptr<RendererState> m_state;
};

} // namespace fur
