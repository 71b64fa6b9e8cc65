#pragma once
// The comb brush in the editor (docs/grooming.md): turns the viewport's
// pointer in paint mode into dabs on the document's painted maps
// (fur/groom/comb_brush.hpp) and each stroke into one undo step. It picks on
// the mesh as the viewport shows it (the current pose), spaces dabs a
// quarter of the radius apart along the drag, mirrors them across the
// mesh's centre plane when asked, hands each changed rectangle to the
// viewport (written in place, not the whole map) and keeps the outline
// under the cursor on the surface.
#include "map_inset.hpp"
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

    // The radius in screen pixels (it stays the same size on screen as the
    // view zooms, as in Blender and Substance) or as a share of the mesh.
    enum class RadiusUnit { Screen, Mesh };
    struct Settings {
        Mode mode = Mode::Comb;
        RadiusUnit unit = RadiusUnit::Screen;
        double radiusPixels = 40.0; // Screen: pixels at the surface under the dab
        double radius = 0.1;        // Mesh: a fraction of the mesh's size (its bounds' diagonal)
        double strength = 0.5;      // [0, 1]: how far each dab goes towards its target
        double falloff = 0.5;       // [0, 1]: 0 a hard edge, 1 fading from the centre
        bool mirrorX = false;       // also paints the mirror image across the plane x = the mesh's centre
        bool showDirection = false; // the direction overlay (direction_overlay.hpp) while painting
        MapInset showMap = MapInset::None; // the map view (map_inset.hpp) while painting
        bool operator==(const Settings&) const = default;
    };

    BrushTool(DocumentController& controller, Viewport& viewport, QObject* parent = nullptr);

    void setSettings(const Settings& settings);
    const Settings& settings() const { return m_settings; }
    // F / Shift+F in paint mode (docs/editor.md, "Brush"): the pointer's
    // moves then set the radius (its distance from the circle's centre, the
    // circle drawn on screen with the falloff's inner edge) or the strength
    // (right raises it, 1/200 a pixel); a left press, or the key again,
    // keeps the change, Esc takes it back.
    enum class Adjust { Radius, Strength };
    static constexpr double kStrengthPerPixel = 1.0 / 200.0;
    void beginAdjusting(Adjust what, const QPointF& pointer);
    void finishAdjusting(bool keep);
    bool adjusting() const { return m_adjusting.has_value(); }

    // A stroke, at widget points of the viewport (its paint signals call these).
    void press(const QPointF& point);
    void drag(const QPointF& point);
    void release();
    bool stroking() const { return m_stroke.has_value(); }
    // The outline follows the surface under the pointer; none off the mesh.
    void hover(const QPointF& point);
    void leave();

signals:
    // The settings changed here (F, Shift+F), not in the bar.
    void settingsEdited(const Settings& settings);
    // F or Shift+F began (true) or ended adjusting.
    void adjustingChanged(bool adjusting);
    void strokeStarted();
    // A stroke ended; `changed`: it made an undo step.
    void strokeFinished(bool changed);

private:
    struct Surface {
        int meshRevision = -1;
        fur::Pose pose;
        std::vector<std::uint32_t> hidden; // parts left out (isolate)
        fur::Bounds bounds;                // as posed: the radius's scale
        double mirrorX = 0.0;              // the rest pose's centre: the mirror plane
        std::unique_ptr<fur::BrushSurface> brush;
        // The view's, as surface() last found it: one pose and camera for
        // every pick and radius of a move (each of the viewport's would
        // pose the rig again).
        ScreenProjection projection;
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
    // The radius in mesh units at a surface point (the screen unit's
    // pixels are as many mesh units as they cover there).
    double radiusAt(const Surface& surface, const Settings& settings, const glm::dvec3& point) const;
    // The radius in pixels at a widget point (over the surface, else its middle).
    double radiusPixelsAt(const QPointF& point);
    void showAdjusting(const QPointF& pointer);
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
    struct Adjusting {
        Adjust what = Adjust::Radius;
        Settings before;
        QPointF start;            // the pointer when it began
        QPointF centre;           // the circle's, on screen
        double startPixels = 1.0; // its radius then
    };
    std::optional<Adjusting> m_adjusting;
};

} // namespace furstudio
