#pragma once
// The prefiltered shells' layers on the GPU (fur/render/prefiltered_shells.hpp):
// per count of drawn shells, a 2D array texture of one layer per drawn
// shell, each its group's authored shells composited at every texel, made
// by drawing into it (shaders/prefilter.frag) from the textures already on
// the GPU. Always mipmapped, each level the composite of the textures' own
// level (made here for textures the preset does not mipmap; their filter
// is left as it was, so the shells still read their level 0). Kept per
// drawn count while what they are made of stays the same (the diffuse, the
// mask, the ramp's colours at j / N), so an object moving through the LOD
// rule's counts makes each array once; bounded, the least recently used
// arrays dropped beyond kByteLimit.

#include "gl_handle.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fur::gl {

// What layers are made of, compared as a whole: any difference makes them anew.
struct PrefilterContent {
    std::uint64_t diffuseHash = 0;
    std::uint64_t maskHash = 0;
    int width = 1, height = 1;  // the layers' level 0: the larger of the two textures on each axis
    std::vector<float> colours; // the ramp at j / N, RGBA (authoredShellColours)

    int authored() const { return int(colours.size() / 4); }
    bool operator==(const PrefilterContent&) const = default;
};

class PrefilteredLayers {
public:
    // 64 MiB of arrays: e.g. 2048² layers (with their levels) for 2 drawn
    // shells, or 512² ones for 24 arrays of 2 shells.
    static constexpr std::size_t kByteLimit = std::size_t(64) << 20;

    // The layers for `drawn` shells (1 <= drawn < content's N): made when
    // not held, reading `diffuse` on unit 0 and `mask` on unit 1 with the
    // shell colours' uniform block bound at kShellColoursBinding. Leaves
    // the draw framebuffer, viewport, program, vertex array and the
    // capabilities it used (blend, depth, cull, scissor off) for the caller
    // to set again. `made` is set to whether it drew. `sourcesMipmapped`:
    // the two textures hold their levels already (the preset mipmaps them,
    // and every upload and painted region regenerates them); otherwise
    // their levels are generated first, as the trilinear reads need.
    const Texture& get(const PrefilterContent& content, int drawn, GLuint diffuse, GLuint mask,
                       bool sourcesMipmapped, bool& made);

    std::size_t bytes() const;
    std::size_t arrays() const { return m_arrays.size(); }
    // The size the layers of `content` are made at: level 0 halved until one
    // array of `drawn` layers fits kByteLimit.
    static void layerSize(const PrefilterContent& content, int drawn, int& width, int& height);
    // Levels of a layer of that size: down to 1 x 1.
    static int levelCount(int width, int height);

private:
    struct Array {
        int drawn = 0;
        Texture texture;
        std::size_t bytes = 0;
        std::uint64_t lastUse = 0;
    };
    void make(Array& array, const PrefilterContent& content, GLuint diffuse, GLuint mask,
              bool sourcesMipmapped);

    PrefilterContent m_content;
    std::vector<Array> m_arrays;
    std::uint64_t m_uses = 0;
    Program m_program;
    GLint m_levelSize = -1, m_groupBegin = -1, m_groupEnd = -1;
    VertexArray m_noVertices;
    Framebuffer m_framebuffer;
    Sampler m_mipmapped; // trilinear with REPEAT: the sources read at each level's footprint
};

} // namespace fur::gl
