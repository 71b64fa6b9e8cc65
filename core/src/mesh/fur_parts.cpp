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
    if (furOn.empty() && furOff.empty())
        return defaultBareParts(mesh);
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

bool partSkinned(const Mesh& mesh, std::size_t part)
{
    const std::vector<SkinInfluences>& influences = mesh.deformation.influences;
    if (influences.empty() || part >= mesh.parts.size())
        return false;
    const MeshPart& p = mesh.parts[part];
    for (std::uint32_t i = p.firstIndex; i < p.firstIndex + p.indexCount; ++i) {
        const SkinInfluences& v = influences[mesh.indices[i]];
        if (std::any_of(v.weights.begin(), v.weights.end(), [](float w) { return w > 0.0f; }))
            return true;
    }
    return false;
}

std::vector<std::uint32_t> defaultBareParts(const Mesh& mesh)
{
    std::vector<std::uint32_t> unskinned;
    for (std::size_t i = 0; i < mesh.parts.size(); ++i)
        if (!partSkinned(mesh, i))
            unskinned.push_back(std::uint32_t(i));
    // All skinned or none: fur everywhere.
    if (unskinned.size() == mesh.parts.size())
        return {};
    return unskinned;
}

Bounds furredBounds(const Mesh& mesh, const std::vector<std::uint32_t>& bare)
{
    if (mesh.parts.empty() || bare.empty() || bare.size() >= mesh.parts.size())
        return mesh.bounds();
    Bounds b;
    for (std::size_t i = 0; i < mesh.parts.size(); ++i) {
        if (std::binary_search(bare.begin(), bare.end(), std::uint32_t(i)))
            continue;
        const MeshPart& p = mesh.parts[i];
        for (std::uint32_t k = p.firstIndex; k < p.firstIndex + p.indexCount; ++k)
            b.extend(glm::dvec3(mesh.positions[mesh.indices[k]]));
    }
    return b.empty() ? mesh.bounds() : b;
}

Bounds furredBounds(const Mesh& mesh, const std::vector<std::uint32_t>& bare, const Pose& pose)
{
    if (mesh.parts.empty() || bare.empty() || bare.size() >= mesh.parts.size())
        return DeformationBounds(mesh).at(pose);
    std::vector<char> furred(mesh.parts.size(), 0);
    for (std::size_t i = 0; i < mesh.parts.size(); ++i)
        furred[i] = std::binary_search(bare.begin(), bare.end(), std::uint32_t(i)) ? 0 : 1;
    return partsDeformationBounds(mesh, furred).at(pose);
}

DeformationBounds partsDeformationBounds(const Mesh& mesh, const std::vector<char>& included)
{
    // The parts' vertices alone, with their influences and morphs (the
    // delta arrays as they are: each vertex's range still names its own).
    std::vector<char> used(mesh.vertexCount(), 0);
    for (std::size_t i = 0; i < mesh.parts.size() && i < included.size(); ++i)
        if (included[i]) {
            const MeshPart& p = mesh.parts[i];
            for (std::uint32_t k = p.firstIndex; k < p.firstIndex + p.indexCount; ++k)
                used[mesh.indices[k]] = 1;
        }
    Mesh furred;
    furred.deformation.paletteSize = mesh.deformation.paletteSize;
    furred.deformation.morphWeightCount = mesh.deformation.morphWeightCount;
    furred.deformation.positionDeltas = mesh.deformation.positionDeltas;
    furred.deformation.normalDeltas = mesh.deformation.normalDeltas;
    for (std::size_t v = 0; v < used.size(); ++v) {
        if (!used[v])
            continue;
        furred.positions.push_back(mesh.positions[v]);
        if (mesh.deformation.skinned())
            furred.deformation.influences.push_back(mesh.deformation.influences[v]);
        if (mesh.deformation.morphed())
            furred.deformation.morphs.push_back(mesh.deformation.morphs[v]);
    }
    return furred.positions.empty() ? DeformationBounds(mesh) : DeformationBounds(furred);
}

} // namespace fur
