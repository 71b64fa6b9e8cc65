#pragma once
// Which shells the reference draws, where they lie and how their alpha is
// corrected, derived from the preset by the reference's own code
// (docs/design.md, "The original demo" and "The fur model"), not by the
// shell planning the GPU renderer uses: a mistake there
// then shows as a difference between the two instead of passing both.

#include <fur/image/image.hpp>
#include <fur/mesh/mesh.hpp>
#include <fur/preset/preset.hpp>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include <glm/vec3.hpp>

#include <utility>
#include <vector>

namespace fur::reference {

enum class ShellAlpha {
    Plain,  // the authored count, or correction off: alpha as the ramp and mask give it
    Power,  // more shells than authored: 1 - (1 - a)^(N/M)
    Groups, // fewer shells than authored: each composites its authored shells
};

struct ShellSet {
    int authored = 0; // N
    int drawn = 0;    // M
    ShellAlpha alpha = ShellAlpha::Plain;
    double exponent = 1.0; // N / M for Power
    // Groups: drawn shell k stands for authored shells [first, last] (inclusive).
    std::vector<std::pair<int, int>> groups;

    // Height of drawn shell k along the normal, per unit hair length: the
    // fur's full length N * thickness sampled by M shells, the first one
    // spacing above the surface.
    double offset(int k, double thickness) const { return (k + 1) * thickness * authored / drawn; }
    // The ramp and wind coordinate of drawn shell k (the demo's layerCoeff).
    double layerCoefficient(int k) const { return double(k) / drawn; }
};

// `drawn` is M, already resolved (the authored count, an override, or the
// LOD rule's count); it is clamped to [1, 256].
ShellSet shellSet(const Preset& preset, int drawn);

// The wind at one time: the original demo's sway (phase and amplitude with
// the gust) and the directional bend.
struct WindState {
    bool moving = false;
    double phase = 0.0;     // radians
    double amplitude = 0.0; // waveScale x gust
    glm::dvec3 bend{0.0};   // unit direction x strength x gust
};
WindState windAt(const WindSettings& wind, double timeSeconds);

// A groomed strand at one vertex (docs/grooming.md), as the reference reads
// the preset: the direction at fraction s of its length is the normal turned
// towards `combDirection` by tipAngle s^profile, then towards `gravity` by
// gravityStrength s^stiffness of the angle between; the strand is the
// integral of that unit direction.
struct StrandShape {
    glm::dvec3 normal{0.0, 0.0, 1.0};
    glm::dvec3 tangent{1.0, 0.0, 0.0};       // unit, orthogonal to the normal: where gravity turns a strand
                                             // that points straight against it
    glm::dvec3 combDirection{1.0, 0.0, 0.0}; // unit, in the tangent plane
    double tipAngle = 0.0;                   // radians
    double profile = 1.0;
    glm::dvec3 gravity{0.0, 0.0, -1.0}; // unit, the mesh's space
    double gravityStrength = 0.0;
    double stiffness = 0.0;
    double length = 1.0; // the whole strand, the same units as the shell heights

    glm::dvec3 direction(double s) const;
    // The root-to-point offset at fraction u of the strand: the integral of
    // direction(s) over [0, u] x length (Gauss-Legendre, 16 x 5 points).
    glm::dvec3 offset(double u) const;
};

// Every vertex's groomed strand (grooming on): the frame from `normals`
// (posed, unit) and `tangents` (the mesh's frames; `posedTangents` when
// posed), the direction map at the vertex's mesh UV (bilinear, level 0; no
// comb without a map), gravity a world direction (the mesh's down by
// default) taken into the mesh's space by `model`'s linear part, the wind's
// stiffness, and the strand's length authored layers x thickness x
// hairLength.
std::vector<StrandShape> strandShapes(const Preset& preset, const Mesh& mesh, const Image& directionMap,
                                      const glm::dmat4& model, const std::vector<glm::dvec3>& normals,
                                      const std::vector<glm::vec4>& tangents,
                                      const std::vector<glm::dvec3>* posedTangents,
                                      const std::vector<double>& hairLength);

// The demo's shell vertex: `p` (relative to the mesh centre) moved `height`
// along `normal` (groomed: `height` along the strand `shape`), swayed by the
// demo's three sines with the height weight pow(layerCoefficient, stiffness)
// x hairLength, and bent.
glm::dvec3 shellPoint(const glm::dvec3& p, const glm::dvec3& normal, double hairLength, double height,
                      double layerCoefficient, const WindState& wind, double stiffness,
                      const StrandShape* shape = nullptr);

} // namespace fur::reference
