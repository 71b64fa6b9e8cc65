#include "base/embedded_file.hpp"

namespace fur {

const EmbeddedFile* findEmbedded(std::span<const EmbeddedFile> files, std::string_view name)
{
    for (const EmbeddedFile& f : files)
        if (f.name == name)
            return &f;
    return nullptr;
}

} // namespace fur
