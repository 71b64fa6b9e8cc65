#pragma once
// The triangle mesh the fur grows on: what built-in shapes and the glTF
// importer produce and what the renderer uploads.

#include <fur/mesh/bounds.hpp>
#include <fur/mesh/deformation.hpp>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fur {

// An image a glTF material's base colour names, kept as the file stores it
// and decoded only when a frame shows it (fur/material/base_colours.hpp):
// the encoded bytes (a GLB's buffer view, a data URI) or a file beside the
// .gltf.
struct MeshImage {
    std::string label; // "<file>: image 2 \"skin\"", for messages
    std::string path;  // a file (resolved against the glTF's folder), or ""
    std::shared_ptr<const std::vector<unsigned char>> bytes; // or the encoded bytes
    std::string mimeType;                                    // as the file says, may be ""

    bool operator==(const MeshImage& other) const;
};

// Fur Studio's own fur on a glTF material, the FURSTUDIO_shell_fur extension
// (docs/gltf-extension.md) as the file holds it: read back into a preset by
// fur/exchange/gltf_fur.hpp, which the mesh module does not know.
inline constexpr std::string_view kFurExtensionName = "FURSTUDIO_shell_fur";

struct MaterialFur {
    std::string extension; // the extension's JSON object, as text
    // Each texture slot the preset names ("diffuse", "alpha", "length",
    // "direction") and its image (into Mesh::images), or -1 and why not.
    struct SlotImage {
        std::string slot;
        int image = -1;
        std::string problem;
        bool operator==(const SlotImage&) const = default;
    };
    std::vector<SlotImage> images;
    // The up axis the fur was authored with where it is not glTF's +Y (the
    // built-in shapes' +Z): the importer makes it the mesh's up.
    std::optional<glm::vec3> up;

    bool operator==(const MaterialFur&) const = default;
};

// A glTF material as the preview draws it: its base colour (glTF's
// baseColorFactor, RGBA) times its base colour texture where it has one
// (an index into Mesh::images, read with TEXCOORD_0), lit by the stage, on
// parts without fur and, with a diffuse slot of source "mesh", under fur.
struct MeshMaterial {
    std::string name;
    glm::dvec4 baseColour{1.0};
    int baseColourImage = -1;       // into Mesh::images; -1: none
    std::optional<MaterialFur> fur; // the fur exported on it, where there is some

    bool operator==(const MeshMaterial&) const = default;
};

// One drawn primitive of one scene node: a run of triangles in
// Mesh::indices and what the file calls it, so fur can be switched off by
// node, mesh or material name (fur/mesh/fur_parts.hpp).
struct MeshPart {
    std::uint32_t firstIndex = 0; // into Mesh::indices
    std::uint32_t indexCount = 0;
    int material = -1; // into Mesh::materials; -1: glTF's default material (white)
    std::string node;
    std::string mesh;
    // Where it came from in a glTF file: the node and the index of the
    // primitive in its mesh (-1 for the built-in shapes), so an export can
    // find it again (fur/exchange/gltf_fur.hpp).
    int sourceNode = -1;
    int sourcePrimitive = -1;

    bool operator==(const MeshPart&) const = default;
};

struct Mesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals; // unit length, one per position
    std::vector<glm::vec2> uvs;     // one per position
    // Tangent frames (glTF TANGENT): xyz the unit tangent along +u, w the
    // handedness, +1 or -1: bitangent = w cross(normal, tangent). Empty, or
    // one per position; tangentFrames() makes them from the UVs when empty.
    std::vector<glm::vec4> tangents;
    std::vector<float> lengthFactors;   // empty, or one per position (fur length multiplier >= 0)
    std::vector<std::uint32_t> indices; // triangles, counter-clockwise front faces
    // The file's parts (empty: one part, the whole mesh) and materials.
    std::vector<MeshPart> parts;
    std::vector<MeshMaterial> materials;
    std::vector<MeshImage> images;
    // How the mesh bends and morphs with a Pose (empty: a static mesh).
    // Skinned and morphed vertices are stored as bound, before any pose.
    MeshDeformation deformation;
    // The mesh's up axis, unit: the orbit camera, the turntable and --yaw
    // turn about it (+Z for the built-in shapes, the demo's; +Y for glTF).
    glm::vec3 up{0.0f, 0.0f, 1.0f};
    // The length of one unit of `positions` in metres, where the file says
    // (glTF: 1, the metre); the built-in shapes are in the demo's units,
    // which fur/render/fur_scale.hpp defines as centimetres.
    double unitMetres = 0.01;

    std::size_t vertexCount() const { return positions.size(); }
    std::size_t triangleCount() const { return indices.size() / 3; }
    bool hasLengthFactors() const { return !lengthFactors.empty(); }
    Bounds bounds() const;
};

enum class NormalWeighting { Area, Angle };

// Smooth vertex normals: each face contributes to every vertex that shares
// its corner's position (so split UV seams stay smooth), weighted by face area
// or corner angle. Degenerate faces contribute nothing; a vertex with no
// usable face gets +Z rather than NaN.
void generateNormals(Mesh& mesh, NormalWeighting weighting = NormalWeighting::Angle);

// Box-projected UVs per face: each triangle takes the axis its face normal
// is closest to, every axis the same scale (the bounds' largest side), and
// a vertex shared by faces that chose different axes is split (all its
// attributes copied): seams, never the smear of corners projected along
// different axes. A texture's frequency on the surface then varies by at
// most sqrt 3 (a face equally inclined to the three axes). Triangles whose
// corners are all `known` keep their UVs.
void generateBoxUvs(Mesh& mesh, const std::vector<char>* known = nullptr);

// Per-vertex tangent frames by MikkTSpace (Mikkelsen 2008), as glTF 2.0
// asks for a primitive without TANGENT (core/src/mesh/mikktspace.cpp): corners
// equal in position, normal and UV (within a part) are one vertex; at each
// vertex the triangles of one UV orientation that reach each other across
// edges form a group, whose tangent is the sum of their dp/du, each
// projected into the normal's plane, made unit and weighted by the corner's
// angle there, and whose handedness is that orientation (+1 where u, v and
// the normal are right-handed). A vertex with two groups (a mirror seam's) is
// split, every attribute copied. A triangle without UV area takes a group's
// frame at its vertex, or a direction in the tangent plane and +1. Vertices
// with `known` set keep theirs.
void generateTangents(Mesh& mesh, const std::vector<char>* known = nullptr);
// The mesh's tangents, or MikkTSpace's when it has none; a vertex with two
// groups (which only generateTangents can split) takes its first one's.
std::vector<glm::vec4> tangentFrames(const Mesh& mesh);

// Throws fur::Error naming `source` when attribute sizes disagree, an index
// is out of range, the index count is not a multiple of 3, there is no
// triangle, a material names an image that is not there or an image has
// neither path nor bytes, a position/normal/uv/length is not finite, a
// tangent is not unit length with handedness +-1, or the deformation
// data does not fit the mesh (fur/mesh/deformation.hpp).
void validateMesh(const Mesh& mesh, std::string_view source);

} // namespace fur
