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
    // (UploadCounts::regions). Returns false, changing nothing, when the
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

    // Draws the shells one instance per draw call instead of one instanced
    // draw (for the benchmark's comparison; the image must be identical).
    void setSeparateShellDraws(bool separate);

    // Trimming of invisible shells and culling of fur outside the view are
    // on by default; off draws everything, to measure what skipping saves
    // (the image is the same either way).
    void setSkipInvisible(bool skip);

    // Where a shell fragment's time goes (fur bench, docs/benchmarks.md):
    // each switch takes one part of the shell pass out, so the frame's time
    // shows what that part costs. Diagnostics, not looks: noDiffuseRead,
    // noMaskRead, noDepthTest and noVertexWind change the image everywhere,
    // cullBackFaces past the outline, unpackedReads nowhere, drawHiddenShells
    // by at most a few 1/255 steps at a few pixels. Off (the
    // default) draws as always. noDiffuseRead and noMaskRead apply to plain
    // shells (not grouped, lit or shaped) and keep the two textures apart;
    // unpackedReads applies wherever the packed read would.
    struct ShellPassProbe {
        bool noDiffuseRead = false; // the ramp's colour alone: no diffuse texture read
        bool noMaskRead = false;    // alpha x 0.5 for the mask's red: no strand mask read
        bool noDepthTest = false;   // shells neither tested against depth nor writing it
        bool noVertexWind = false;  // the wind's vertex maths off (the shells stand still)
        bool cullBackFaces = false; // shells of back-facing triangles not drawn
        // The diffuse and the mask read from their own textures even where
        // one packed texture holds both (render/packed_shell_texels.hpp).
        bool unpackedReads = false;
        // The shells hidden behind a closed mesh drawn too, as before they
        // were clipped (fur/render/hidden_shells.hpp).
        bool drawHiddenShells = false;
        bool operator==(const ShellPassProbe&) const = default;
    };
    void setShellPassProbe(const ShellPassProbe& probe);

    // Checks of the fur shader for tests (tests/stress): with flagNonFinite
    // the frame shows only the fragments whose colour is not finite before
    // the final clamp (which hides a NaN from any image: GLSL leaves clamp
    // of NaN undefined, llvmpipe returns a bound), in magenta (1, 0, 1); every
    // other fragment leaves the target as it was, and the base pass writes
    // transparent black. injectNaN is the mutation that shows the check sees
    // one: a NaN made at run time in every fragment's green. Off (the
    // default) draws as always; the user's frame is always clamped.
    struct ShaderChecks {
        bool flagNonFinite = false;
        bool injectNaN = false;
        bool operator==(const ShaderChecks&) const = default;
    };
    void setShaderChecks(const ShaderChecks& checks);

    // Counts the samples the shell pass writes (an occlusion query, read back
    // at the end of the frame, so it stalls the pipeline): FrameStats::shellFragments.
    void setCountShellFragments(bool count);
    // Waits until the GPU has finished every command (for timing).
    static void finish();

    // How many uploads have happened (mesh, texture): tests check that a
    // parameter change uploads nothing.
    struct UploadCounts {
        int meshes = 0;
        int textures = 0;
        // The authored shells' colours that fewer drawn shells composite
        // (fur/shell_groups.hpp): one per change of ramp or authored count.
        int shellColours = 0;
        // The index buffer arranged for another choice of parts without
        // fur (FrameParams::bareParts): one per change of that choice.
        int partArrangements = 0;
        // Rectangles of a painted map written in place (updatePaintedMap).
        int regions = 0;
        // The fins' doubled vertices (once per mesh, on its first frame
        // with fins) and their triangles (once per arrangement of parts).
        int finMeshes = 0;
        int finArrangements = 0;
        // Prefiltered shells' arrays (fur/render/prefiltered_shells.hpp):
        // one per drawn count, made again only when the diffuse, the mask,
        // the ramp or the authored count change.
        int prefilteredLayers = 0;
        // The diffuse and mask packed in one texture for the shells' single
        // read (plain, lit, grouped): made again when either changes, where
        // they pack.
        int packedTexels = 0;
    };
    UploadCounts uploadCounts() const;

private:
    // Draws the frame into `target` (the caller's, or the float blend
    // target); `callerTarget` is what the frame is remembered by.
    FrameStats renderInto(const FrameParams& params, const RenderTarget& target,
                          const RenderTarget& callerTarget);

    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace fur
