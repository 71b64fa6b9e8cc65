#include <fur/base/error.hpp>
#include <fur/mesh/critter.hpp>
#include <fur/mesh/shapes.hpp>
#include <fur/preset/builtin_presets.hpp>
#include <fur/preset/preset_io.hpp>
#include <fur/sources/sources.hpp>

#include <algorithm>
#include <filesystem>

namespace fur {

PresetSource loadPresetByNameOrFile(const std::string& nameOrPath)
{
    // A file that exists wins over a built-in of the same name.
    if (!std::filesystem::exists(nameOrPath)) {
        if (auto p = findBuiltinPreset(nameOrPath))
            return {*p, {}};
        if (nameOrPath.find('/') == std::string::npos && nameOrPath.find(".json") == std::string::npos) {
            std::string names;
            for (const BuiltinPreset& b : builtinPresets())
                names += (names.empty() ? "" : ", ") + b.id;
            throw Error::at(nameOrPath, "",
                            "no such preset file or built-in preset (built-in: " + names + ")");
        }
    }
    return {loadPresetFile(nameOrPath), nameOrPath};
}

bool isBuiltinShapeName(const std::string& name)
{
    const auto& names = builtinShapeNames();
    return std::find(names.begin(), names.end(), name) != names.end();
}

ImportedMesh loadMeshByNameOrFile(const std::string& nameOrPath)
{
    if (nameOrPath == "critter" && !std::filesystem::exists(nameOrPath))
        return makeCritter();
    if (isBuiltinShapeName(nameOrPath) && !std::filesystem::exists(nameOrPath)) {
        ImportedMesh m;
        m.mesh = *makeBuiltinShape(nameOrPath);
        m.attributes = {"POSITION", "NORMAL", "TEXCOORD_0"};
        m.primitiveCount = 1;
        return m;
    }
    return importGltf(nameOrPath);
}

} // namespace fur
