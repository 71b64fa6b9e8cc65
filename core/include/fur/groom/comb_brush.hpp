#pragma once
// The comb brush (docs/grooming.md): dabs that write into a map in the
// mesh's UV space at the texels whose surface points lie under the brush, so
// a stroke across a UV seam paints both sides. Comb writes the drag, in each
// texel's tangent frame, into a direction map (red along +T, green along +B,
// 0.5 = none); the length modes scale a length map; smooth evens either out.
// Pure CPU: the editor hands the changed region to the renderer.

#include <fur/image/image.hpp>
#include <fur/mesh/mesh.hpp>
#include <fur/mesh/mesh_picker.hpp>
#include <fur/mesh/pose.hpp>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <optional>
#include <vector>

namespace fur {

enum class BrushMode {
    Comb,     // direction map: towards the drag direction
    Lengthen, // length map: towards 1 (full length)
    Shorten,  // length map: halved at full weight
    Cut,      // length map: to 0 at full weight
    Smooth,   // either map: towards the mean under the brush
};

struct BrushSettings {
    BrushMode mode = BrushMode::Comb;
    double radius = 1.0;   // mesh units: a sphere about the brush centre
    double strength = 0.5; // [0, 1]: the fraction of the way to the target at full weight, per dab
    double falloff = 0.5;  // [0, 1]: 0 a hard edge; 1 fading all the way from the centre
};

// The weight of a texel at distance d from the centre: strength inside
// radius (1 - falloff), then smoothly down to 0 at the radius.
double brushWeight(const BrushSettings& brush, double distance);

// The surface a brush paints: the mesh's triangles and UVs with vertex
// positions, normals and tangent frames as posed (an animated mesh paints
// on its current pose; the map lives in UV space), and a picker over them.
class BrushSurface {
public:
    // The rest pose (the mesh as stored, its tangents or generated ones).
    explicit BrushSurface(const Mesh& mesh);
    // The mesh in `pose` (fur::poseSurface): an animated mesh paints on the
    // pose it shows.
    BrushSurface(const Mesh& mesh, const Pose& pose);
    // `positions`, `normals` (unit) and `tangents` (xyz, w the handedness)
    // per vertex of `mesh`, as posed.
    BrushSurface(const Mesh& mesh, std::vector<glm::dvec3> positions, std::vector<glm::dvec3> normals,
                 std::vector<glm::vec4> tangents);

    const MeshPicker& picker() const { return m_picker; }
    // The interpolated, unit normal of a picked point.
    glm::dvec3 normalAt(const PickHit& hit) const;

    // A picked point's UV and tangent frame as the comb writes a direction
    // in it: the unit normal interpolated, the tangent interpolated and made
    // orthogonal to it, the bitangent cross(N, T) times the triangle's first
    // corner's handedness. `valid` is false where the tangent vanishes.
    struct Frame {
        glm::dvec2 uv{0.0};
        glm::dvec3 normal{0.0, 0.0, 1.0}, tangent{1.0, 0.0, 0.0}, bitangent{0.0, 1.0, 0.0};
        bool valid = false;
    };
    Frame frameAt(const PickHit& hit) const;

private:
    friend class CombBrush;
    BrushSurface(const Mesh& mesh, PosedSurface posed);
    // The tangent at barycentric `b` of the triangle with vertices `v`, made
    // orthogonal to the unit `normal` and unit; none where it vanishes.
    std::optional<glm::dvec3> tangentAt(const std::uint32_t* v, const glm::dvec3& b,
                                        const glm::dvec3& normal) const;
    std::vector<glm::vec2> m_uvs;
    std::vector<glm::dvec3> m_normals;
    std::vector<glm::vec4> m_tangents;
    MeshPicker m_picker;
};

// A rectangle of a map as it was before a change: writing it back undoes
// the change exactly. A region across the map's right or bottom edge wraps.
struct MapPatch {
    int x = 0, y = 0, width = 0, height = 0, channels = 0;
    std::vector<float> before; // row-major, width x height x channels

    bool empty() const { return width <= 0 || height <= 0; }
};
// The rectangle [x, x + width) x [y, y + height) of `map` as it is now.
MapPatch snapshot(const Image& map, int x, int y, int width, int height);
// Writes the patch's values back into `map`.
void restore(Image& map, const MapPatch& patch);
// The smallest rectangle holding both (no wrap: a rectangle past the edge
// is clipped to the map).
MapPatch boundingPatch(const Image& map, const MapPatch& a, const MapPatch& b);

class CombBrush {
public:
    // One dab at `centre` (a point on the surface, e.g. a pick's position),
    // whose surface faces `facing` (texels facing away, the far side of a
    // thin part, are left alone), moved by `drag` since the last dab (comb:
    // its direction; other modes ignore it), into `map`: 2 channels for
    // Comb, 1 for the length modes, either for Smooth. Returns the texels'
    // rectangle as it was before (empty when nothing changed: a dab off the
    // mesh, or a comb without drag). Throws fur::Error for a map of the
    // wrong channel count.
    static MapPatch dab(Image& map, const BrushSurface& surface, const glm::dvec3& centre,
                        const glm::dvec3& facing, const glm::dvec3& drag, const BrushSettings& brush);
};

} // namespace fur
