#include "brush_tool.hpp"

#include "direction_overlay.hpp"
#include "document_controller.hpp"
#include "shown_triangles.hpp"
#include "viewport.hpp"

#include <QLineF>
#include <QPolygonF>
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

namespace furstudio {

namespace {

constexpr double kSpacing = 0.25; // dabs apart along a drag, in radii
constexpr int kMaxDabsPerMove = 64;
constexpr int kOutlinePoints = 48;

QRect rectOf(const fur::MapPatch& patch)
{
    return patch.empty() ? QRect() : QRect(patch.x, patch.y, patch.width, patch.height);
}

} // namespace

PaintableMap BrushTool::mapOf(Mode mode)
{
    return mode == Mode::Comb || mode == Mode::SmoothDirection ? PaintableMap::Direction
                                                               : PaintableMap::Length;
}

fur::BrushMode BrushTool::brushModeOf(Mode mode)
{
    switch (mode) {
    case Mode::Comb:
        return fur::BrushMode::Comb;
    case Mode::Lengthen:
        return fur::BrushMode::Lengthen;
    case Mode::Shorten:
        return fur::BrushMode::Shorten;
    case Mode::Cut:
        return fur::BrushMode::Cut;
    case Mode::SmoothDirection:
    case Mode::SmoothLength:
        break;
    }
    return fur::BrushMode::Smooth;
}

QString BrushTool::nameOf(Mode mode)
{
    switch (mode) {
    case Mode::Comb:
        return tr("Comb");
    case Mode::SmoothDirection:
        return tr("Smooth direction");
    case Mode::Lengthen:
        return tr("Lengthen");
    case Mode::Shorten:
        return tr("Shorten");
    case Mode::Cut:
        return tr("Cut");
    case Mode::SmoothLength:
        break;
    }
    return tr("Smooth length");
}

QString BrushTool::keyOf(Mode mode)
{
    switch (mode) {
    case Mode::Comb:
        return "comb";
    case Mode::SmoothDirection:
        return "smooth-direction";
    case Mode::Lengthen:
        return "lengthen";
    case Mode::Shorten:
        return "shorten";
    case Mode::Cut:
        return "cut";
    case Mode::SmoothLength:
        break;
    }
    return "smooth-length";
}

BrushTool::BrushTool(DocumentController& controller, Viewport& viewport, QObject* parent)
    : QObject(parent), m_controller(controller), m_viewport(viewport)
{
    connect(&viewport, &Viewport::paintPressed, this, &BrushTool::press);
    connect(&viewport, &Viewport::paintDragged, this, &BrushTool::drag);
    connect(&viewport, &Viewport::paintReleased, this, &BrushTool::release);
    connect(&viewport, &Viewport::pointerMoved, this, &BrushTool::hover);
    connect(&viewport, &Viewport::pointerLeft, this, &BrushTool::leave);
    connect(&viewport, &Viewport::frameRendered, this, &BrushTool::refreshDirections);
    // A document replaced under a stroke (Open, New): the stroke was the old one's.
    connect(&controller.document(), &Document::aboutToReset, this, [this] {
        if (m_stroke) {
            m_stroke.reset();
            emit strokeFinished(false);
        }
    });
}

void BrushTool::setSettings(const Settings& settings)
{
    const bool showDirection = m_settings.showDirection;
    m_settings = settings;
    m_settings.radius = std::clamp(std::isfinite(settings.radius) ? settings.radius : 0.1, 1e-4, 1.0);
    m_settings.radiusPixels =
        std::clamp(std::isfinite(settings.radiusPixels) ? settings.radiusPixels : 40.0, 1.0, 2000.0);
    m_settings.strength = std::clamp(std::isfinite(settings.strength) ? settings.strength : 0.5, 0.0, 1.0);
    m_settings.falloff = std::clamp(std::isfinite(settings.falloff) ? settings.falloff : 0.5, 0.0, 1.0);
    if (m_settings.showDirection != showDirection)
        m_viewport.update(); // the overlay comes or goes with the next frame
    m_viewport.setMapInset(m_settings.showMap);
}

void BrushTool::refreshDirections()
{
    if (!m_settings.showDirection || !m_viewport.paintMode() || m_viewport.mesh().indices.empty()) {
        if (m_directionsShown) {
            m_directionsShown.reset();
            m_viewport.setDirectionStrokes({});
        }
        return;
    }
    Surface& s = surface();
    const DirectionsShown now{s.projection, m_surfaceBuilds, m_viewport.texturesRevision()};
    if (m_directionsShown && m_directionsShown->projection == now.projection &&
        m_directionsShown->surfaceBuild == now.surfaceBuild &&
        m_directionsShown->texturesRevision == now.texturesRevision)
        return;
    m_directionsShown = now;
    m_viewport.setDirectionStrokes(directionStrokes(*s.brush, m_viewport.directionMap(), now.projection));
}

BrushTool::Surface& BrushTool::surface()
{
    // Built again only for another mesh or pose: a still mesh is picked on
    // one hierarchy for the whole session.
    const fur::FrameParams params = m_viewport.frameParams();
    const fur::Pose& pose = params.pose;
    if (!m_surface.brush || m_surface.meshRevision != m_viewport.meshRevision() ||
        !(m_surface.pose == pose) || m_surface.hidden != params.hiddenParts) {
        const fur::Mesh& shown = m_viewport.mesh();
        if (m_surface.meshRevision != m_viewport.meshRevision())
            m_surface.mirrorX = shown.bounds().centre().x; // the rest pose's, whatever the pose
        // Isolating: only the parts drawn are there to paint (and to hide
        // what lies behind them); the vertices and UV space are the same.
        fur::Mesh visible;
        if (!params.hiddenParts.empty()) {
            visible = shown;
            visible.indices = shownTriangles(shown, params.hiddenParts).indices;
            visible.parts.clear(); // one part now: the triangles shown
        }
        const fur::Mesh& mesh = params.hiddenParts.empty() ? shown : visible;
        m_surface.brush = pose.empty() ? std::make_unique<fur::BrushSurface>(mesh)
                                       : std::make_unique<fur::BrushSurface>(mesh, pose);
        m_surface.meshRevision = m_viewport.meshRevision();
        m_surface.pose = pose;
        m_surface.hidden = params.hiddenParts;
        ++m_surfaceBuilds;
        m_surface.bounds = fur::Bounds();
        for (const glm::dvec3& p : m_surface.brush->picker().positions())
            m_surface.bounds.extend(p);
    }
    m_surface.projection = m_viewport.meshProjection(params);
    return m_surface;
}

double BrushTool::radiusAt(const Surface& surface, const Settings& settings, const glm::dvec3& point) const
{
    const double meshShare = settings.radius * glm::length(surface.bounds.size());
    if (settings.unit == RadiusUnit::Mesh)
        return meshShare;
    const double pixelsPerUnit = surface.projection.pixelsPerUnitAt(point);
    return pixelsPerUnit > 0.0 ? settings.radiusPixels / pixelsPerUnit : meshShare;
}

double BrushTool::radiusPixelsAt(const QPointF& point)
{
    if (m_settings.unit == RadiusUnit::Screen)
        return m_settings.radiusPixels;
    const Surface& s = surface();
    const std::optional<Hit> hit = pick(s, point);
    const glm::dvec3 at = hit ? hit->position : s.bounds.centre();
    return std::max(radiusAt(s, m_settings, at) * s.projection.pixelsPerUnitAt(at), 1.0);
}

void BrushTool::beginAdjusting(Adjust what, const QPointF& pointer)
{
    if (m_stroke)
        return;
    if (m_adjusting)
        return finishAdjusting(true); // the key again keeps it
    Adjusting a;
    a.what = what;
    a.before = m_settings;
    a.start = pointer;
    a.startPixels = radiusPixelsAt(pointer);
    // The circle as it is now, its edge under the pointer.
    a.centre = pointer - QPointF(a.startPixels, 0.0);
    m_adjusting = a;
    emit adjustingChanged(true);
    showAdjusting(pointer);
}

void BrushTool::finishAdjusting(bool keep)
{
    if (!m_adjusting)
        return;
    const Settings before = m_adjusting->before;
    m_adjusting.reset();
    emit adjustingChanged(false);
    m_viewport.setBrushOutline({});
    if (!keep && !(before == m_settings)) {
        setSettings(before);
        emit settingsEdited(m_settings);
    }
}

void BrushTool::showAdjusting(const QPointF& pointer)
{
    const Adjusting& a = *m_adjusting;
    Settings s = m_settings;
    double pixels = a.startPixels;
    if (a.what == Adjust::Radius) {
        pixels = std::clamp(QLineF(a.centre, pointer).length(), 1.0, 2000.0); // the radius's own limits
        if (s.unit == RadiusUnit::Screen)
            s.radiusPixels = std::round(pixels);
        else
            s.radius = a.before.radius * pixels / a.startPixels;
    } else {
        s.strength =
            std::clamp(a.before.strength + (pointer.x() - a.start.x()) * kStrengthPerPixel, 0.0, 1.0);
    }
    if (!(s == m_settings)) {
        setSettings(s);
        emit settingsEdited(m_settings);
    }
    // The circle on screen, and the falloff's inner edge inside it.
    const auto circle = [&](double r) {
        QPolygonF c;
        for (int i = 0; i < kOutlinePoints; ++i) {
            const double t = 2.0 * glm::pi<double>() * i / kOutlinePoints;
            c << a.centre + QPointF(r * std::cos(t), r * std::sin(t));
        }
        return c;
    };
    m_viewport.setBrushOutline(
        circle(pixels), m_settings.falloff > 0.0 ? circle(pixels * (1.0 - m_settings.falloff)) : QPolygonF());
}

std::optional<BrushTool::Hit> BrushTool::pick(const Surface& surface, const QPointF& point) const
{
    const ScreenProjection::Ray ray = surface.projection.ray(point);
    const std::optional<fur::PickHit> hit = surface.brush->picker().pick(ray.origin, ray.direction, 1.0);
    if (!hit)
        return std::nullopt;
    return Hit{hit->position, -glm::normalize(ray.direction), surface.brush->normalAt(*hit)};
}

void BrushTool::press(const QPointF& point)
{
    if (m_adjusting) {
        finishAdjusting(true); // the click keeps the change; it paints nothing (no stroke to drag)
        return;
    }
    if (m_stroke)
        release(); // one whose release never came (a dialog took it)
    m_stroke.emplace();
    m_stroke->settings = m_settings;
    m_stroke->lastPoint = point;
    emit strokeStarted();
    drag(point);
}

void BrushTool::drag(const QPointF& point)
{
    if (!m_stroke)
        return;
    const Surface& s = surface(); // one pose for the whole move
    const std::optional<Hit> target = pick(s, point);
    const glm::dvec3 at = target ? target->position : m_stroke->lastDab.value_or(s.bounds.centre());
    const double spacing = kSpacing * radiusAt(s, m_stroke->settings, at);
    // Steps along the pointer's path, so a fast drag leaves no gaps: by the
    // distance on the surface when both ends are on it, else by pixels.
    int steps = 1;
    const QPointF screen = point - m_stroke->lastPoint;
    if (target && m_stroke->lastDab)
        steps = int(std::ceil(glm::length(target->position - *m_stroke->lastDab) / spacing));
    else if (m_stroke->lastDab)
        steps = int(std::ceil(std::hypot(screen.x(), screen.y()) / 4.0));
    steps = std::clamp(steps, 1, kMaxDabsPerMove);
    QRect written; // by this move's dabs
    for (int k = 1; k <= steps; ++k) {
        const std::optional<Hit> hit =
            k == steps ? target : pick(s, m_stroke->lastPoint + screen * (double(k) / steps));
        if (!hit) {
            m_stroke->lastDab.reset(); // off the mesh: the next hit starts afresh
            continue;
        }
        if (!m_stroke->lastDab) {
            m_stroke->lastDab = hit->position;
            if (m_stroke->settings.mode != Mode::Comb) // a comb needs a direction to comb along
                written |= dab(s, *hit, glm::dvec3(0.0));
            continue;
        }
        const glm::dvec3 moved = hit->position - *m_stroke->lastDab;
        if (k < steps && glm::length(moved) < spacing)
            continue;
        written |= dab(s, *hit, moved);
        m_stroke->lastDab = hit->position;
    }
    m_stroke->lastPoint = point;
    showOutline(target);
    m_stroke->changed |= written;
    if (!written.isEmpty())
        m_controller.document().notifyPainted(*m_stroke->map, written);
}

QRect BrushTool::dab(const Surface& s, const Hit& hit, const glm::dvec3& drag)
{
    Stroke& stroke = *m_stroke;
    if (!stroke.map) {
        stroke.map = m_controller.beginPainting(mapOf(stroke.settings.mode), stroke.presetChange);
        stroke.before = stroke.map->image;
    }
    fur::BrushSettings brush;
    brush.mode = brushModeOf(stroke.settings.mode);
    brush.radius = radiusAt(s, stroke.settings, hit.position);
    brush.strength = stroke.settings.strength;
    brush.falloff = stroke.settings.falloff;
    QRect written =
        rectOf(fur::CombBrush::dab(stroke.map->image, *s.brush, hit.position, hit.facing, drag, brush));
    if (stroke.settings.mirrorX) {
        const double c = s.mirrorX;
        const auto mirror = [c](glm::dvec3 p) { return glm::dvec3(2.0 * c - p.x, p.y, p.z); };
        const auto flip = [](glm::dvec3 v) { return glm::dvec3(-v.x, v.y, v.z); };
        written |= rectOf(fur::CombBrush::dab(stroke.map->image, *s.brush, mirror(hit.position),
                                              flip(hit.facing), flip(drag), brush));
    }
    return written;
}

void BrushTool::release()
{
    if (!m_stroke)
        return;
    Stroke stroke = std::move(*m_stroke);
    m_stroke.reset();
    if (!stroke.map)
        return emit strokeFinished(false); // never met the mesh
    std::unique_ptr<PaintStrokeCommand> command = PaintStrokeCommand::fromStroke(
        m_controller.document(), stroke.map, stroke.before, stroke.changed, stroke.presetChange,
        tr("%1 stroke").arg(nameOf(stroke.settings.mode)));
    if (!command) { // no value changed, e.g. lengthening full-length fur
        m_controller.abandonPainting(stroke.map, stroke.presetChange);
        return emit strokeFinished(false);
    }
    m_controller.document().push(std::move(command));
    emit strokeFinished(true);
}

void BrushTool::hover(const QPointF& point)
{
    if (m_adjusting)
        showAdjusting(point);
    else if (!m_stroke)
        showOutline(pick(surface(), point));
}

void BrushTool::leave()
{
    if (!m_stroke && !m_adjusting)
        m_viewport.setBrushOutline({});
}

void BrushTool::showOutline(const std::optional<Hit>& hit)
{
    if (!hit) {
        m_viewport.setBrushOutline({});
        return;
    }
    // A circle of the radius in the surface's tangent plane at the hit.
    const glm::dvec3 n = glm::normalize(hit->normal);
    const glm::dvec3 helper = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    const glm::dvec3 a = glm::normalize(glm::cross(n, helper)), b = glm::cross(n, a);
    const Settings& settings = m_stroke ? m_stroke->settings : m_settings;
    const Surface& s = surface();
    const double r = radiusAt(s, settings, hit->position);
    const ScreenProjection& projection = s.projection;
    // The radius, and inside it where the falloff begins.
    const auto circle = [&](double radius) {
        QPolygonF c;
        for (int i = 0; i < kOutlinePoints; ++i) {
            const double t = 2.0 * glm::pi<double>() * i / kOutlinePoints;
            if (const auto p =
                    projection.project(hit->position + radius * (std::cos(t) * a + std::sin(t) * b)))
                c << *p;
        }
        return c;
    };
    m_viewport.setBrushOutline(circle(r),
                               settings.falloff > 0.0 ? circle(r * (1.0 - settings.falloff)) : QPolygonF());
}

} // namespace furstudio
