#pragma once
// Cameras in double precision: the renderer composes view and model in
// double and makes them eye-relative before anything becomes float.

#include <fur/mesh/bounds.hpp>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace fur {

struct Camera {
    glm::dvec3 eye{0.0, 0.0, 1.0};
    glm::dvec3 target{0.0};
    glm::dvec3 up{0.0, 0.0, 1.0};
    double fovYDegrees = 30.0;
    double nearPlane = 0.1;
    double farPlane = 100.0;

    glm::dmat4 view() const;
    glm::dmat4 projection(double aspect) const;
    bool operator==(const Camera&) const = default;
};

// The original demo's camera: eye (190, 0, 270), target 0, up +Z, 15°
// vertical field of view, near 20, far 1000.
Camera demoCamera();

// Near and far planes that enclose `bounds` seen from `eye`, with a margin,
// keeping far/near under ~1e4 so depth stays precise. For meshes from 0.01 to
// 10,000 units.
void fitClipPlanes(Camera& camera, const Bounds& bounds);

// The directions an orbit's yaw 0 and yaw pi/2 look from, for a mesh's up
// axis: +X and +Y about +Z (the demo's), +Z and +X about +Y (glTF: yaw 0
// looks at a model's front); any other axis gets a perpendicular pair.
// Right-handed: forward x side = up.
struct OrbitBasis {
    glm::dvec3 forward, side, up;
};
OrbitBasis orbitBasis(const glm::dvec3& up);

// Yaw about the up axis, pitch above the plane across it, at a distance
// from the target.
struct OrbitCamera {
    double yaw = 0.0;   // radians
    double pitch = 0.5; // radians, kept inside (-pi/2, pi/2)
    double distance = 100.0;
    glm::dvec3 target{0.0};
    double fovYDegrees = 30.0;
    glm::dvec3 up{0.0, 0.0, 1.0}; // the mesh's up axis (Mesh::up), unit

    // The camera, with clip planes fitted to `bounds`.
    Camera toCamera(const Bounds& bounds) const;
    // Target the bounds' centre and back off so the bounding sphere fills
    // the view (both vertically and horizontally for `aspect`).
    void frame(const Bounds& bounds, double aspect);
    void orbit(double deltaYaw, double deltaPitch);
    // Moves the target in the view plane, by fractions of the view height.
    void pan(double dx, double dy);
    // Multiplies the distance (factor > 0).
    void zoom(double factor);
    // The orbit camera whose eye and target these are (eye != target), up
    // the mesh's up axis: toCamera gives the eye back up to rounding.
    static OrbitCamera lookingAt(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& up,
                                 double fovYDegrees);
};

// The model's turn: rotation about `up` (the mesh's up axis; the demo's +Z
// by default) by `yaw` radians (the demo turns at 1/12 rad per second).
glm::dmat4 turntable(double yaw, const glm::dvec3& up = {0.0, 0.0, 1.0});
// ... about `centre` instead of the origin: the editor's turntable, which
// turns a mesh where it stands (and a scene file's "turntable").
glm::dmat4 turntableAbout(double yaw, const glm::dvec3& up, const glm::dvec3& centre);
constexpr double kDemoTurnRate = 1.0 / 12.0;

} // namespace fur
