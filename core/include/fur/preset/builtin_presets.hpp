#pragma once
// The presets that ship inside fur_core (from presets/*.json at build time):
// the original demo's four furs and its moss.

#include <fur/preset/preset.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fur {

struct BuiltinPreset {
    std::string id;   // file stem, e.g. "timber-wolf"
    std::string name; // display name, e.g. "Timber Wolf"
    std::string json; // the file's exact text
};

// In a stable order: Leopard, Cow, Chick, Timber Wolf, Moss, then any others by id.
const std::vector<BuiltinPreset>& builtinPresets();

// Looks up by id or by display name, ignoring case ("Timber Wolf", "timber-wolf").
std::optional<Preset> findBuiltinPreset(std::string_view idOrName);

// The embedded default: Leopard.
Preset defaultPreset();

} // namespace fur
