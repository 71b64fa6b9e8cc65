#pragma once
// Paths a file names relative to the folder it lies in (presets' textures,
// stage files' environments).

#include <string>

namespace fur {

// `file` as written: an absolute path stays as it is, a relative one is
// taken from `folder` (the working directory when `folder` is empty);
// lexically normalised either way.
std::string resolveRelativeTo(const std::string& file, const std::string& folder);

// ... and back, for writing: an absolute `file` relative to `folder` (the
// working directory when empty) where that needs no more than climbing out
// of it; a relative one (or a built-in's name) as it is.
std::string relativeTo(const std::string& file, const std::string& folder);

} // namespace fur
