#pragma once
// The comb brush in the editor (docs/grooming.md): turns the viewport's
// pointer in paint mode into dabs on the document's painted maps
// (fur/groom/comb_brush.hpp) and each stroke into one undo step. It picks on
// the mesh as the viewport shows it (the current pose), spaces dabs a
// quarter of the radius apart along the drag, mirrors them across the
// mesh's centre plane when asked, hands each changed rectangle to the
// viewport (written in place, not the whole map) and keeps the outline
// under the cursor on the surface.
#include "paint_stroke_command.hpp"
#include "painted_map.hpp"
#include "screen_projection.hpp"

#include <fur/groom/comb_brush.hpp>
#include <fur/mesh/bounds.hpp>
#include <fur/mesh/pose.hpp>

#include <QObject>
#include <QPointF>
#include <QRect>
#include <QString>
#include <memory>
#include <optional>

namespace furstudio {

class DocumentController;
class Viewport;

class BrushTool : public QObject {
    Q_OBJECT
public:
    enum class Mode { Comb, SmoothDirection, Lengthen, Shorten, Cut, SmoothLength };
    static constexpr Mode kModes[] = {Mode::Comb, Mode::SmoothDirection, Mode::Lengthen, Mode::Shorten,
                                      Mode::Cut,  Mode::SmoothLength};
    static PaintableMap mapOf(Mode mode);
    static fur::BrushMode brushModeOf(Mode mode);
    static QString nameOf(Mode mode); // "Comb", "Smooth direction", ... (translated)
    static QString keyOf(Mode mode);  // "comb", "smooth-direction", ... (for command lines)

    struct Settings {
        Mode mode = Mode::Comb;
        double radius = 0.1;        // a fraction of the mesh's size (its bounds' diagonal)
        double strength = 0.5;      // [0, 1]: how far each dab goes towards its target
        double falloff = 0.5;       // [0, 1]: 0 a hard edge, 1 fading from the centre
        bool mirrorX = false;       // also paints the mirror image across the plane x = the mesh's centre
        bool showDirection = false; // the direction overlay (direction_overlay.hpp) while painting
        bool operator==(const Settings&) const = default;
    };

    BrushTool(DocumentController& controller, Viewport& viewport, QObject* parent = nullptr);

    void setSettings(const Settings& settings);
    const Settings& settings() const { return m_settings; }
    // The radius in the mesh's units, for the mesh the viewport shows.
    double radiusInMeshUnits();

    // A stroke, at widget points of the viewport (its paint signals call these).
    void press(const QPointF& point);
    void drag(const QPointF& point);
    void release();
    bool stroking() const { return m_stroke.has_value(); }
    // The outline follows the surface under the pointer; none off the mesh.
    void hover(const QPointF& point);
    void leave();

signals:
    void strokeStarted();
    // A stroke ended; `changed`: it made an undo step.
    void strokeFinished(bool changed);

private:
    struct Surface {
        int meshRevision = -1;
        fur::Pose pose;
        fur::Bounds bounds;   // as posed: the radius's scale
        double mirrorX = 0.0; // the rest pose's centre: the mirror plane
        std::unique_ptr<fur::BrushSurface> brush;
    };
    struct Hit {
        glm::dvec3 position{0.0};
        glm::dvec3 facing{0.0}; // towards the eye
        glm::dvec3 normal{0.0};
    };
    struct Stroke {
        Settings settings;               // as the stroke began: a change in the bar waits for the next
        std::shared_ptr<PaintedMap> map; // null until the stroke first meets the mesh
        std::optional<PaintStrokeCommand::PresetChange> presetChange;
        fur::Image before; // the map as the stroke found it
        QRect changed;     // every texel the stroke wrote
        QPointF lastPoint;
        std::optional<glm::dvec3> lastDab; // none: off the mesh since the last dab
    };

    Surface& surface(); // the viewport's mesh in its current pose
    // The direction overlay for the frame the viewport just drew: made again
    // only when the view, the pose or the maps changed.
    void refreshDirections();
    std::optional<Hit> pick(const Surface& surface, const QPointF& point) const;
    double radiusOn(const Surface& surface, const Settings& settings) const;
    // A dab at `hit` (and its mirror image), moved by `drag` since the
    // last; returns the texels' rectangle it wrote.
    QRect dab(const Surface& surface, const Hit& hit, const glm::dvec3& drag);
    void showOutline(const std::optional<Hit>& hit);

    DocumentController& m_controller;
    Viewport& m_viewport;
    Settings m_settings;
    Surface m_surface;
    int m_surfaceBuilds = 0;
    struct DirectionsShown {
        ScreenProjection projection;
        int surfaceBuild = -1;
        long long texturesRevision = -1;
    };
    std::optional<DirectionsShown> m_directionsShown; // none: no overlay drawn
    std::optional<Stroke> m_stroke;
};

} // namespace furstudio
