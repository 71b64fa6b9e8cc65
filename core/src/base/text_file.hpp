#pragma once
// A whole text file read at once, for the JSON readers (presets, stages).

#include <string>
#include <string_view>

namespace fur {

// Throws fur::Error naming the file: "cannot open the <what> for reading",
// or a read error.
std::string readTextFile(const std::string& path, std::string_view what);

} // namespace fur
