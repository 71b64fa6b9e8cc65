#pragma once
// Preset files: JSON with a format tag and a version. Every error names the
// file, the JSON path, the offending value and what is allowed.

#include <fur/preset/preset.hpp>

#include <string>
#include <string_view>

namespace fur {

constexpr std::string_view kPresetFormat = "fur-studio-preset";
constexpr int kPresetVersion = 1;

// `source` names the text in error messages (usually the file path).
Preset parsePreset(std::string_view jsonText, std::string_view source);
// Canonical JSON text (2-space indent, trailing newline): every key written,
// so parsePreset(presetToJson(p)) == p and text → parse → text is identical.
std::string presetToJson(const Preset& preset);

Preset loadPresetFile(const std::string& path);
// Atomic: writes a temporary file in the same folder, flushes it to disk and
// renames it over `path`, so a crash never leaves a truncated preset. On
// failure the old file is untouched and fur::Error names the file.
void savePresetFile(const Preset& preset, const std::string& path);

// A texture slot's file as stored in a preset, resolved against the folder of
// the preset file (absolute paths stay as they are; an empty presetPath means
// the current directory).
std::string resolvePresetRelativePath(const std::string& file, const std::string& presetPath);
// The inverse, for saving: `absoluteFile` relative to the preset's folder.
std::string makePresetRelativePath(const std::string& absoluteFile, const std::string& presetPath);

// The preset with its file slots rewritten so that, saved at `toPresetPath`,
// they name the same files they named at `fromPresetPath` (Save As into
// another folder). Absolute paths stay absolute; generator slots are untouched.
Preset rebasePresetFiles(Preset preset, const std::string& fromPresetPath, const std::string& toPresetPath);

} // namespace fur
