#include "furtest/gltf_writer.hpp"

#include <filesystem>
#include <fstream>

namespace furtest {

namespace {

void appendU32(std::vector<unsigned char>& out, std::uint32_t v)
{
    for (int i = 0; i < 4; ++i)
        out.push_back(static_cast<unsigned char>(v >> (8 * i)));
}

} // namespace

std::string base64(const std::vector<unsigned char>& in)
{
    static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < in.size(); i += 3) {
        const std::uint32_t n = std::uint32_t(in[i]) << 16 | (i + 1 < in.size() ? in[i + 1] << 8 : 0) |
                                (i + 2 < in.size() ? in[i + 2] : 0);
        for (std::size_t k = 0; k < 4; ++k)
            out += i + k <= in.size() ? digits[(n >> (18 - 6 * k)) & 63] : '=';
    }
    return out;
}

void writeBytes(const std::string& path, const void* data, std::size_t size)
{
    std::ofstream out(path, std::ios::binary);
    out.write(static_cast<const char*>(data), std::streamsize(size));
}

std::string Gltf::write(const std::string& path, Storage storage) const
{
    namespace fs = std::filesystem;
    json d = doc;
    if (!bin.empty() && !d.contains("buffers")) {
        json buffer = {{"byteLength", bin.size()}};
        if (storage == Storage::Embedded) {
            buffer["uri"] = "data:application/octet-stream;base64," + base64(bin);
        } else if (storage == Storage::External) {
            const std::string name = fs::path(path).stem().string() + ".bin";
            writeBytes((fs::path(path).parent_path() / name).string(), bin.data(), bin.size());
            buffer["uri"] = name;
        }
        d["buffers"] = json::array({buffer});
    }
    if (storage != Storage::Glb) {
        const std::string text = d.dump(1);
        writeBytes(path, text.data(), text.size());
        return path;
    }
    std::string text = d.dump();
    text.resize((text.size() + 3) / 4 * 4, ' ');
    std::vector<unsigned char> chunk = bin;
    chunk.resize((chunk.size() + 3) / 4 * 4, 0);
    std::vector<unsigned char> glb;
    appendU32(glb, 0x46546C67);
    appendU32(glb, 2);
    appendU32(glb, std::uint32_t(12 + 8 + text.size() + (chunk.empty() ? 0 : 8 + chunk.size())));
    appendU32(glb, std::uint32_t(text.size()));
    appendU32(glb, 0x4E4F534A);
    glb.insert(glb.end(), text.begin(), text.end());
    if (!chunk.empty()) {
        appendU32(glb, std::uint32_t(chunk.size()));
        appendU32(glb, 0x004E4942);
        glb.insert(glb.end(), chunk.begin(), chunk.end());
    }
    writeBytes(path, glb.data(), glb.size());
    return path;
}

} // namespace furtest
