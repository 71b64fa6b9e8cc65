#include "base/paths.hpp"

#include <filesystem>

namespace fur {

std::string resolveRelativeTo(const std::string& file, const std::string& folder)
{
    const std::filesystem::path f(file);
    if (f.is_absolute())
        return f.lexically_normal().string();
    return (std::filesystem::path(folder) / f).lexically_normal().string();
}

} // namespace fur
