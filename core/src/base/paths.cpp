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

std::string relativeTo(const std::string& file, const std::string& folder)
{
    const std::filesystem::path p(file);
    if (!p.is_absolute())
        return file;
    const std::filesystem::path rel =
        p.lexically_relative(std::filesystem::absolute(folder.empty() ? "." : folder));
    return rel.empty() ? file : rel.generic_string();
}

} // namespace fur
