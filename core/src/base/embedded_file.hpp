#pragma once
// Files compiled into fur_core at build time (shaders, built-in presets).

#include <span>
#include <string_view>

namespace fur {

struct EmbeddedFile {
    std::string_view name; // file name without folder, e.g. "shell.vert"
    std::string_view content;
};

std::span<const EmbeddedFile> embeddedShaders();
std::span<const EmbeddedFile> embeddedPresets();

// nullptr when absent.
const EmbeddedFile* findEmbedded(std::span<const EmbeddedFile> files, std::string_view name);

} // namespace fur
