#include <fur/content_hash.hpp>

#include <cstring>

namespace fur {

namespace {

// FNV-1a over 64-bit words with a final mix: fast enough for a 1M-triangle
// mesh (tens of ms) and far below an upload's cost.
class Hasher {
public:
    void bytes(const void* data, std::size_t size)
    {
        const auto* p = static_cast<const unsigned char*>(data);
        std::size_t i = 0;
        for (; i + 8 <= size; i += 8) {
            std::uint64_t word;
            std::memcpy(&word, p + i, 8);
            mix(word);
        }
        std::uint64_t tail = 0;
        std::memcpy(&tail, p + i, size - i);
        mix(tail ^ (std::uint64_t(size) << 56));
    }
    template <class T> void vector(const std::vector<T>& v)
    {
        mix(v.size());
        if (!v.empty())
            bytes(v.data(), v.size() * sizeof(T));
    }
    void mix(std::uint64_t v)
    {
        m_state ^= v;
        m_state *= 0x100000001b3ULL;
        m_state ^= m_state >> 29;
    }
    std::uint64_t value() const { return m_state ^ (m_state >> 32); }

private:
    std::uint64_t m_state = 0xcbf29ce484222325ULL;
};

} // namespace

std::uint64_t contentHash(const Mesh& mesh)
{
    Hasher h;
    h.vector(mesh.positions);
    h.vector(mesh.normals);
    h.vector(mesh.uvs);
    h.vector(mesh.lengthFactors);
    h.vector(mesh.indices);
    return h.value();
}

std::uint64_t contentHash(const Image& image)
{
    Hasher h;
    h.mix(std::uint64_t(image.width));
    h.mix(std::uint64_t(image.height));
    h.mix(std::uint64_t(image.channels));
    h.mix(image.highDynamicRange ? 1 : 0);
    h.vector(image.pixels);
    return h.value();
}

} // namespace fur
