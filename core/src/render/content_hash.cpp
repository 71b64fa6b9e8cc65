#include <fur/render/content_hash.hpp>

#include <xxhash.h>

#include <memory>

namespace fur {

namespace {

// XXH3-64 over every field, each vector preceded by its length so that
// [a][bc] and [ab][c] differ: a 1M-triangle mesh hashes in milliseconds,
// far below an upload's cost.
class Hasher {
public:
    Hasher() : m_state(XXH3_createState(), &XXH3_freeState) { XXH3_64bits_reset(m_state.get()); }
    template <class T> void vector(const std::vector<T>& v)
    {
        value(std::uint64_t(v.size()));
        if (!v.empty())
            XXH3_64bits_update(m_state.get(), v.data(), v.size() * sizeof(T));
    }
    void value(std::uint64_t v) { XXH3_64bits_update(m_state.get(), &v, sizeof v); }
    std::uint64_t digest() const { return XXH3_64bits_digest(m_state.get()); }

private:
    std::unique_ptr<XXH3_state_t, decltype(&XXH3_freeState)> m_state;
};

} // namespace

std::uint64_t contentHash(const Mesh& mesh)
{
    Hasher h;
    h.vector(mesh.positions);
    h.vector(mesh.normals);
    h.vector(mesh.uvs);
    h.vector(mesh.tangents);
    h.vector(mesh.lengthFactors);
    h.vector(mesh.indices);
    const MeshDeformation& d = mesh.deformation;
    static_assert(sizeof(SkinInfluences) == 48 && sizeof(MorphRange) == 12, "hashed as bytes: no padding");
    h.vector(d.influences);
    h.value(std::uint64_t(d.paletteSize));
    h.vector(d.morphs);
    h.vector(d.positionDeltas);
    h.vector(d.normalDeltas);
    h.value(std::uint64_t(d.morphWeightCount));
    // The up axis changes no upload but does change what the mesh is.
    h.vector(std::vector<glm::vec3>{mesh.up});
    h.vector(std::vector<double>{mesh.unitMetres});
    for (const MeshPart& part : mesh.parts) {
        h.value(part.firstIndex);
        h.value(part.indexCount);
        h.value(std::uint64_t(std::int64_t(part.material)));
        h.vector(std::vector<char>(part.node.begin(), part.node.end()));
        h.vector(std::vector<char>(part.mesh.begin(), part.mesh.end()));
    }
    for (const MeshMaterial& m : mesh.materials) {
        h.vector(std::vector<char>(m.name.begin(), m.name.end()));
        h.vector(std::vector<double>{m.baseColour.r, m.baseColour.g, m.baseColour.b, m.baseColour.a});
        h.value(std::uint64_t(std::int64_t(m.baseColourImage)));
    }
    for (const MeshImage& image : mesh.images) {
        h.vector(std::vector<char>(image.path.begin(), image.path.end()));
        h.vector(image.bytes ? *image.bytes : std::vector<unsigned char>{});
    }
    return h.digest();
}

std::uint64_t contentHash(const Image& image)
{
    Hasher h;
    h.value(std::uint64_t(image.width));
    h.value(std::uint64_t(image.height));
    h.value(std::uint64_t(image.channels));
    h.value(image.highDynamicRange ? 1 : 0);
    h.vector(image.pixels);
    return h.digest();
}

} // namespace fur
