#include "base/embedded_file.hpp"

#include <fur/base/error.hpp>
#include <fur/preset/builtin_presets.hpp>
#include <fur/preset/preset_io.hpp>

#include <algorithm>
#include <cctype>

namespace fur {

namespace {

std::string lower(std::string_view s)
{
    std::string out(s);
    std::transform(out.begin(), out.end(), out.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return out;
}

int demoOrder(const std::string& id)
{
    static const char* const kOrder[] = {"leopard", "cow", "chick", "timber-wolf", "moss"};
    for (int i = 0; i < 5; ++i)
        if (id == kOrder[i])
            return i;
    return 5;
}

std::vector<BuiltinPreset> loadAll()
{
    std::vector<BuiltinPreset> all;
    for (const EmbeddedFile& f : embeddedPresets()) {
        std::string id(f.name.substr(0, f.name.rfind('.')));
        // Parsing here checks every shipped preset the first time the list is used.
        const Preset p = parsePreset(f.content, "presets/" + std::string(f.name));
        all.push_back({id, p.name, std::string(f.content)});
    }
    std::stable_sort(all.begin(), all.end(), [](const BuiltinPreset& a, const BuiltinPreset& b) {
        const int oa = demoOrder(a.id), ob = demoOrder(b.id);
        return oa != ob ? oa < ob : a.id < b.id;
    });
    return all;
}

} // namespace

const std::vector<BuiltinPreset>& builtinPresets()
{
    static const std::vector<BuiltinPreset> all = loadAll();
    return all;
}

std::optional<Preset> findBuiltinPreset(std::string_view idOrName)
{
    const std::string key = lower(idOrName);
    for (const BuiltinPreset& b : builtinPresets())
        if (lower(b.id) == key || lower(b.name) == key)
            return parsePreset(b.json, "presets/" + b.id + ".json");
    return std::nullopt;
}

Preset defaultPreset()
{
    if (auto p = findBuiltinPreset("leopard"))
        return *p;
    throw Error::at("fur_core", "built-in presets", "the default preset 'leopard' is not embedded");
}

} // namespace fur
