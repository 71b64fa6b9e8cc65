#pragma once
// Writing a file so that readers only ever see the old or the new content.

#include <string>
#include <string_view>

namespace fur {

// Writes `content` to a new temporary file in the folder of `path`, flushes
// it to disk (fsync), renames it over `path` and syncs the folder. A failure
// at any step removes the temporary file, leaves `path` as it was and throws
// fur::Error naming the file and the system's reason.
void writeFileAtomically(const std::string& path, std::string_view content);

} // namespace fur
