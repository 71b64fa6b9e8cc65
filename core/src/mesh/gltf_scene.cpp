#include "mesh/gltf_scene.hpp"

#include <fur/base/error.hpp>

#include <glm/mat3x3.hpp>

#include <cmath>

namespace fur::gltf {
namespace {

bool allFinite(const std::vector<double>& values)
{
    for (const double v : values)
        if (!std::isfinite(v))
            return false;
    return true;
}

glm::dquat unitQuaternion(const std::vector<double>& q, const std::string& path, const std::string& place)
{
    const double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (!(len > 1e-12))
        throw Error::at(path, place, "rotation quaternion has zero length");
    // Exporters write unit quaternions to ~7 digits; renormalising keeps the
    // rotation a rotation rather than a slight scale.
    return glm::dquat(q[3] / len, q[0] / len, q[1] / len, q[2] / len);
}

glm::dmat3 rotationMatrix(const glm::dquat& q)
{
    const double x = q.x, y = q.y, z = q.z, w = q.w;
    glm::dmat3 m;
    m[0] = {1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)};
    m[1] = {2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x)};
    m[2] = {2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)};
    return m;
}

// The node's rest transform as a rig node (name and parent left to the caller).
RigNode restTransform(const tinygltf::Node& node, const std::string& path, const std::string& place)
{
    auto expectSize = [&](const std::vector<double>& v, std::size_t n, const char* what) {
        if (!v.empty() && v.size() != n)
            throw Error::at(path, place,
                            std::string(what) + " has " + std::to_string(v.size()) + " values, not " +
                                std::to_string(n));
        if (!allFinite(v))
            throw Error::at(path, place, std::string(what) + " is not finite");
    };
    RigNode rest;
    if (!node.matrix.empty()) {
        expectSize(node.matrix, 16, "matrix");
        glm::dmat4 m(1.0);
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                m[c][r] = node.matrix[std::size_t(c * 4 + r)]; // glTF matrices are column-major
        rest.matrix = m;
        return rest;
    }
    expectSize(node.translation, 3, "translation");
    expectSize(node.rotation, 4, "rotation");
    expectSize(node.scale, 3, "scale");
    if (!node.rotation.empty())
        rest.rotation = unitQuaternion(node.rotation, path, place);
    if (!node.scale.empty())
        rest.scale = {node.scale[0], node.scale[1], node.scale[2]};
    if (!node.translation.empty())
        rest.translation = {node.translation[0], node.translation[1], node.translation[2]};
    return rest;
}

glm::dmat4 localMatrix(const RigNode& rest)
{
    if (rest.matrix)
        return *rest.matrix;
    glm::dmat4 m(rotationMatrix(rest.rotation));
    for (int c = 0; c < 3; ++c)
        m[c] *= rest.scale[c];
    m[3] = glm::dvec4(rest.translation, 1.0);
    return m; // T * R * S
}

std::vector<int> sceneRoots(const tinygltf::Model& model, const std::string& path)
{
    if (model.defaultScene != -1 || !model.scenes.empty()) {
        const int scene = model.defaultScene != -1 ? model.defaultScene : 0;
        if (scene < 0 || static_cast<std::size_t>(scene) >= model.scenes.size())
            throw Error::at(path, "",
                            "default scene " + std::to_string(scene) + " is out of range (the file has " +
                                std::to_string(model.scenes.size()) + " scenes)");
        return model.scenes[static_cast<std::size_t>(scene)].nodes;
    }
    // No scene at all: every node that is nobody's child.
    std::vector<char> isChild(model.nodes.size(), 0);
    for (const tinygltf::Node& node : model.nodes)
        for (const int child : node.children)
            isChild[static_cast<std::size_t>(child)] = 1; // range checked by the caller
    std::vector<int> roots;
    for (std::size_t i = 0; i < model.nodes.size(); ++i)
        if (!isChild[i])
            roots.push_back(int(i));
    return roots;
}

} // namespace

std::string named(const char* kind, std::size_t index, const std::string& name)
{
    std::string s = std::string(kind) + " " + std::to_string(index);
    if (!name.empty())
        s += " '" + name + "'";
    return s;
}

// The scene's node tree, depth first with an explicit stack (a chain of a
// million nodes must not overflow the call stack), accumulating in double.
SceneTree flattenScene(const tinygltf::Model& model, const std::string& path)
{
    const std::size_t nodeCount = model.nodes.size();
    auto checkNode = [&](int index, const std::string& where) {
        if (index < 0 || static_cast<std::size_t>(index) >= nodeCount)
            throw Error::at(path, where,
                            "node " + std::to_string(index) + " is out of range (the file has " +
                                std::to_string(nodeCount) + " nodes)");
    };
    for (std::size_t i = 0; i < nodeCount; ++i)
        for (const int child : model.nodes[i].children)
            checkNode(child, named("node", i, model.nodes[i].name) + " children");
    const std::vector<int> roots = sceneRoots(model, path);
    for (const int root : roots)
        checkNode(root, "scene nodes");

    struct Pending {
        int node;
        glm::dmat4 parent;
        int parentRig;
    };
    std::vector<Pending> stack;
    for (auto it = roots.rbegin(); it != roots.rend(); ++it)
        stack.push_back({*it, glm::dmat4(1.0), -1});
    std::vector<char> visited(nodeCount, 0);
    SceneTree tree;
    tree.rigIndex.assign(nodeCount, -1);
    std::vector<Instance>& instances = tree.instances;
    while (!stack.empty()) {
        const Pending item = stack.back();
        stack.pop_back();
        const tinygltf::Node& node = model.nodes[static_cast<std::size_t>(item.node)];
        const std::string place = named("node", std::size_t(item.node), node.name);
        // A node reached twice would also be instanced twice per path: a
        // small file could then expand exponentially (or forever, in a cycle).
        if (visited[static_cast<std::size_t>(item.node)])
            throw Error::at(path, place, "is reached twice: the node hierarchy must be a tree");
        visited[static_cast<std::size_t>(item.node)] = 1;
        RigNode rest = restTransform(node, path, place);
        rest.name = node.name;
        rest.parent = item.parentRig;
        const glm::dmat4 world = item.parent * localMatrix(rest);
        const int rigIndex = int(tree.nodes.size());
        tree.rigIndex[std::size_t(item.node)] = rigIndex;
        tree.gltfIndex.push_back(item.node);
        tree.nodes.push_back(std::move(rest));
        if (node.mesh != -1) {
            if (node.mesh < 0 || static_cast<std::size_t>(node.mesh) >= model.meshes.size())
                throw Error::at(path, place,
                                "mesh " + std::to_string(node.mesh) + " is out of range (the file has " +
                                    std::to_string(model.meshes.size()) + " meshes)");
            instances.push_back({item.node, node.mesh, world});
        }
        for (auto it = node.children.rbegin(); it != node.children.rend(); ++it)
            stack.push_back({*it, world, rigIndex});
    }
    return tree;
}

} // namespace fur::gltf
