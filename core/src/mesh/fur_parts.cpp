#include <fur/mesh/fur_parts.hpp>

#include <fur/base/error.hpp>

#include <algorithm>

namespace fur {
namespace {

bool matches(const Mesh& mesh, const MeshPart& part, const std::string& name)
{
    if (name.empty())
        return false;
    if (part.node == name || part.mesh == name)
        return true;
    return part.material >= 0 && mesh.materials[std::size_t(part.material)].name == name;
}

void requireMatch(const Mesh& mesh, const std::string& name, const char* flag)
{
    for (const MeshPart& part : mesh.parts)
        if (matches(mesh, part, name))
            return;
    std::string names;
    for (const std::string& n : partNames(mesh))
        names += (names.empty() ? "" : ", ") + ("'" + n + "'");
    throw Error::at(flag, name,
                    "matches no node, mesh or material" + (names.empty()
                                                               ? std::string(" (the mesh has no named parts)")
                                                               : " (there are " + names + ")"));
}

} // namespace

std::vector<std::string> partNames(const Mesh& mesh)
{
    std::vector<std::string> names;
    const auto add = [&](const std::string& n) {
        if (!n.empty() && std::find(names.begin(), names.end(), n) == names.end())
            names.push_back(n);
    };
    for (const MeshPart& part : mesh.parts) {
        add(part.node);
        add(part.mesh);
        if (part.material >= 0)
            add(mesh.materials[std::size_t(part.material)].name);
    }
    return names;
}

std::vector<std::uint32_t> bareParts(const Mesh& mesh, const std::vector<std::string>& furOn,
                                     const std::vector<std::string>& furOff)
{
    for (const std::string& name : furOn)
        requireMatch(mesh, name, "--fur-on");
    for (const std::string& name : furOff)
        requireMatch(mesh, name, "--fur-off");
    std::vector<std::uint32_t> bare;
    for (std::size_t i = 0; i < mesh.parts.size(); ++i) {
        const MeshPart& part = mesh.parts[i];
        const auto any = [&](const std::vector<std::string>& list) {
            return std::any_of(list.begin(), list.end(),
                               [&](const std::string& name) { return matches(mesh, part, name); });
        };
        const bool fur = (furOn.empty() || any(furOn)) && !any(furOff);
        if (!fur)
            bare.push_back(std::uint32_t(i));
    }
    return bare;
}

} // namespace fur
