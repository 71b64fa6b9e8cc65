#pragma once
// What the reference takes from a frame's camera, by its own code rather
// than fur::Camera's: the view and projection matrices from their
// definitions (OpenGL's conventions: the eye looks down -Z of a
// right-handed view space; clip depth from -w at the near plane to w at the
// far one), and the stage's light directions for that view.

#include <fur/lighting/stage.hpp>
#include <fur/render/camera.hpp>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace fur::reference {

// World to view: the eye at the origin, the target along -Z, `up` as near
// to +Y as it is to the view direction's perpendicular.
glm::dmat4 viewMatrix(const Camera& camera);
// View to clip for a vertical field of view and an aspect of width/height.
glm::dmat4 projectionMatrix(const Camera& camera, double aspect);

// The unit vector towards a light (docs/shading.md, "The stage"): World
// lights by azimuth about +Z from +X and elevation above the XY plane;
// Camera lights the same angles in the view's frame (azimuth from the
// direction back towards the eye towards the view's right, elevation
// towards its up).
// World lights' axes are the stage frame's columns (fur::stageFrame, a
// convention of the scene, not computed here).
glm::dvec3 towardsLight(const DirectionalLight& light, const Camera& camera, const glm::dmat3& stage);

} // namespace fur::reference
