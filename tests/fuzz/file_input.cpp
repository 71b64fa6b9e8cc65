#include "file_input.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <unistd.h>

namespace furfuzz {

namespace {
std::string folder()
{
    static const std::string path = [] {
        const char* base = std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : "/tmp";
        std::string templ = std::string(base) + "/fur-fuzz-XXXXXX";
        if (!::mkdtemp(templ.data()))
            std::abort();
        return templ;
    }();
    return path;
}
} // namespace

std::string writeInput(const std::uint8_t* data, std::size_t size, const std::string& suffix)
{
    const std::string path = folder() + "/input" + suffix;
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f)
        std::abort();
    if (size > 0 && std::fwrite(data, 1, size, f) != size)
        std::abort();
    std::fclose(f);
    return path;
}

} // namespace furfuzz
