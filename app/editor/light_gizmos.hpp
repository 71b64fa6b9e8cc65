#pragma once
// Light gizmos (docs/editor.md, "Light gizmos"): each light of the stage as
// a handle on a sphere round the fur, on the side the light comes from,
// with an arrow towards the fur; a handle dragged over the sphere turns its
// light (the handle stays under the pointer). Pure geometry: the viewport
// draws the gizmos over its frame and hands them its mouse.
#include "screen_projection.hpp"

#include <fur/lighting/stage.hpp>
#include <fur/render/camera.hpp>

#include <QColor>
#include <QPointF>
#include <QSizeF>
#include <glm/vec3.hpp>
#include <vector>

namespace furstudio {

// What the gizmos are drawn for: the frame's camera and widget, and the
// sphere the handles sit on (round the fur's bounds).
struct GizmoFrame {
    fur::Camera camera;
    ScreenProjection projection; // the world's
    glm::dvec3 centre{0.0};
    double radius = 1.0;
    glm::dmat3 stageAxes{1.0}; // fur::stageFrame of the mesh's up: where world lights stand

    // The sphere for `bounds`: its centre, kSphereScale of its half diagonal.
    static constexpr double kSphereScale = 0.75;
    static GizmoFrame around(const fur::Camera& camera, const QSizeF& size, const glm::dvec3& boundsMin,
                             const glm::dvec3& boundsMax, const glm::dvec3& sceneUp);
};

struct LightGizmo {
    int light = 0;
    glm::dvec3 direction{0.0}; // towards the light, world
    QPointF handle;            // where the light sits on the sphere
    QPointF tip;               // the arrow's tip, towards the fur
    bool behind = false;       // the sphere hides the handle from the eye
    QColor colour;             // the light's colour, for the handle's fill
};

// Handles drawn this many pixels across their radius; picked within kPickRadius.
constexpr double kGizmoHandleRadius = 6.0;
constexpr double kGizmoPickRadius = 10.0;
// A dragged light's angles are kept to the Lighting dock's tenth of a degree.
constexpr double kGizmoAngleStep = 0.1;
// The arrow runs from the handle this fraction of the way to the centre.
constexpr double kGizmoArrowLength = 0.35;

// The stage's lights as gizmos (none for a light whose handle is behind the eye).
std::vector<LightGizmo> lightGizmos(const fur::Stage& stage, const GizmoFrame& frame);

// The light whose handle is nearest `point` within kGizmoPickRadius, those
// in front of the sphere first; -1: none.
int gizmoAt(const std::vector<LightGizmo>& gizmos, const QPointF& point);

// The direction towards the light whose handle is dragged to `point`: where
// the eye's ray through it meets the sphere on its near side (`front`) or
// far side; a point off the sphere takes the sphere's point towards the
// ray's nearest approach to the centre, perpendicular to the ray.
glm::dvec3 dragDirection(const GizmoFrame& frame, const QPointF& point, bool front);

// `light` turned to come from where its handle is dragged to `point`, its
// angles rounded to kGizmoAngleStep.
fur::DirectionalLight draggedLight(const fur::DirectionalLight& light, const GizmoFrame& frame,
                                   const QPointF& point, bool front);

} // namespace furstudio
