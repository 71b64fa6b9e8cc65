#include "viewport.hpp"

#include "qimage_conversion.hpp"
#include "shown_triangles.hpp"

#include <fur/base/error.hpp>
#include <fur/groom/comb_brush.hpp>
#include <fur/material/base_colours.hpp>
#include <fur/mesh/fur_parts.hpp>
#include <fur/mesh/mesh_picker.hpp>
#include <fur/mesh/pose.hpp>
#include <fur/mesh/shapes.hpp>
#include <fur/render/offscreen.hpp>
#include <fur/render/posed_frame.hpp>
#include <fur/render/renderer_diagnostics.hpp>

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QPainter>
#include <QSettings>
#include <QSurfaceFormat>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace furstudio {

namespace {

// Draws the brush's outline over the viewport's frame. A child widget, not
// painting into the GL frame: the frame stays the core's alone.
class OutlineOverlay : public QWidget {
public:
    explicit OutlineOverlay(Viewport* viewport) : QWidget(viewport), m_viewport(viewport)
    {
        setAttribute(Qt::WA_TransparentForMouseEvents);
        setAttribute(Qt::WA_NoSystemBackground);
        setAttribute(Qt::WA_TranslucentBackground);
    }

protected:
    void paintEvent(QPaintEvent*) override
    {
        QPainter painter(this);
        painter.setRenderHint(QPainter::Antialiasing);
        paintGizmos(painter);
        paintMapInset(painter);
        paintShadowMap(painter);
        // The comb's directions: light strokes over a dark edge, a dot at the root.
        const std::vector<QLineF>& strokes = m_viewport->directionStrokes();
        if (!strokes.empty()) {
            painter.setPen(QPen(QColor(0, 0, 0, 150), 3.0, Qt::SolidLine, Qt::RoundCap));
            painter.drawLines(strokes.data(), int(strokes.size()));
            painter.setPen(QPen(QColor(120, 230, 255, 235), 1.25, Qt::SolidLine, Qt::RoundCap));
            painter.drawLines(strokes.data(), int(strokes.size()));
            painter.setPen(QPen(QColor(120, 230, 255, 235), 3.0, Qt::SolidLine, Qt::RoundCap));
            for (const QLineF& l : strokes)
                painter.drawPoint(l.p1());
        }
        // The selected part: a dashed box round it, dark under amber.
        const QRectF selection = m_viewport->selectionRect();
        if (!selection.isEmpty()) {
            painter.setPen(QPen(QColor(0, 0, 0, 160), 3.0));
            painter.drawRect(selection);
            painter.setPen(QPen(QColor(255, 190, 40, 230), 1.5, Qt::DashLine));
            painter.drawRect(selection);
        }
        const QPolygonF& outline = m_viewport->brushOutline();
        if (outline.size() < 2)
            return;
        // Dark under light: visible on pale and on dark fur.
        painter.setPen(QPen(QColor(0, 0, 0, 160), 3.0));
        painter.drawPolygon(outline);
        painter.setPen(QPen(QColor(255, 255, 255, 230), 1.25));
        painter.drawPolygon(outline);
        // Where the falloff begins: dashed, fainter.
        const QPolygonF& falloff = m_viewport->brushFalloffOutline();
        if (falloff.size() >= 2) {
            painter.setPen(QPen(QColor(255, 255, 255, 150), 1.0, Qt::DashLine));
            painter.drawPolygon(falloff);
        }
    }

private:
    // The lights' gizmos, those behind the fur first and fainter; the
    // selected light's handle ringed in amber, each numbered as in the dock.
    void paintGizmos(QPainter& painter) const
    {
        const std::vector<LightGizmo>& gizmos = m_viewport->lightGizmos();
        for (const bool behind : {true, false})
            for (const LightGizmo& g : gizmos) {
                if (g.behind != behind)
                    continue;
                const int alpha = behind ? 110 : 230;
                const QPointF along = g.tip - g.handle;
                const double length = std::hypot(along.x(), along.y());
                if (length > kGizmoHandleRadius + 2.0) {
                    const QPointF unit = along / length;
                    const QPointF start = g.handle + unit * kGizmoHandleRadius;
                    const QPointF side(-unit.y(), unit.x());
                    const QPolygonF head{g.tip, g.tip - unit * 7.0 + side * 4.0,
                                         g.tip - unit * 7.0 - side * 4.0};
                    for (const auto& [colour, width] : {std::pair{QColor(0, 0, 0, alpha * 2 / 3), 3.5},
                                                        std::pair{QColor(255, 230, 150, alpha), 1.5}}) {
                        painter.setPen(QPen(colour, width, behind ? Qt::DashLine : Qt::SolidLine));
                        painter.drawLine(start, g.tip);
                        painter.setBrush(colour);
                        painter.drawPolygon(head);
                    }
                }
                QColor fill = g.colour;
                fill.setAlpha(alpha);
                painter.setPen(QPen(QColor(0, 0, 0, alpha), 1.5));
                painter.setBrush(fill);
                painter.drawEllipse(g.handle, kGizmoHandleRadius, kGizmoHandleRadius);
                if (g.light == m_viewport->selectedLight()) {
                    painter.setBrush(Qt::NoBrush);
                    painter.setPen(QPen(QColor(255, 190, 40, alpha), 2.0));
                    painter.drawEllipse(g.handle, kGizmoHandleRadius + 3.0, kGizmoHandleRadius + 3.0);
                }
                painter.setPen(QColor(255, 255, 255, alpha));
                painter.drawText(g.handle + QPointF(kGizmoHandleRadius + 4.0, -kGizmoHandleRadius),
                                 QString::number(g.light + 1));
            }
        painter.setBrush(Qt::NoBrush);
    }

    // A picture framed at `at`, named above it: the map view, the shadow map.
    static void paintFramed(QPainter& painter, const QImage& picture, const QRect& at, const QString& name,
                            int captionWidth)
    {
        painter.drawImage(at, picture);
        painter.setBrush(Qt::NoBrush);
        painter.setPen(QPen(QColor(0, 0, 0, 200), 2.0));
        painter.drawRect(at.adjusted(-1, -1, 1, 1));
        const QRect caption(at.left(), at.top() - 20, captionWidth, 18);
        painter.setPen(QColor(0, 0, 0, 200));
        painter.drawText(caption.translated(1, 1), Qt::AlignLeft | Qt::AlignVCenter, name);
        painter.setPen(QColor(255, 255, 255, 230));
        painter.drawText(caption, Qt::AlignLeft | Qt::AlignVCenter, name);
    }

    // The map view in the bottom left corner.
    void paintMapInset(QPainter& painter) const
    {
        const QImage& picture = m_viewport->mapInsetPicture();
        if (picture.isNull())
            return;
        const QString name = m_viewport->mapInset() == MapInset::Length ? tr("Length map (mesh UVs)")
                                                                        : tr("Direction map (mesh UVs)");
        paintFramed(painter, picture,
                    QRect(8, height() - 8 - picture.height(), picture.width(), picture.height()), name,
                    picture.width() + 80);
    }

    // The shadow map view in the bottom right corner.
    void paintShadowMap(QPainter& painter) const
    {
        const QImage& picture = m_viewport->shadowMapPicture();
        if (picture.isNull())
            return;
        paintFramed(painter, picture,
                    QRect(width() - 8 - picture.width(), height() - 8 - picture.height(), picture.width(),
                          picture.height()),
                    tr("Shadow map, light %1").arg(m_viewport->shadowMapLight() + 1), picture.width());
    }

    Viewport* m_viewport;
};

} // namespace

void setDefaultSurfaceFormat()
{
    QSurfaceFormat format;
    format.setRenderableType(QSurfaceFormat::OpenGL);
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    format.setStencilBufferSize(8);
    QSurfaceFormat::setDefaultFormat(format);
}

Viewport::Viewport(QWidget* parent) : QOpenGLWidget(parent)
{
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(320, 240);
    m_mesh = fur::makeRoundedBox();
    m_meshBounds = m_mesh.bounds();
    m_outlineOverlay = new OutlineOverlay(this);
    // The input stopped: the full frame follows.
    m_refineTimer.setSingleShot(true);
    m_refineTimer.setInterval(kRefineMs);
    connect(&m_refineTimer, &QTimer::timeout, this, [this] {
        m_interacting = false;
        if (m_previewShown)
            update();
    });
    m_outlineOverlay->hide();
    // Frames are paced by this timer only while something animates; each
    // tick asks the renderer whether the frame would differ before drawing.
    m_tickTimer.setInterval(15);
    connect(&m_tickTimer, &QTimer::timeout, this, &Viewport::tick);
    m_clock.start();
    m_tickTimer.start();
}

Viewport::~Viewport()
{
    // QOpenGLWidget's own destructor destroys the context later, when this
    // object is no longer a Viewport: nothing may call back into it then.
    if (QOpenGLContext* c = context())
        disconnect(c, nullptr, this, nullptr);
    releaseGl();
}

void Viewport::releaseGl()
{
    if (!m_renderer && !m_thumbnailRenderer)
        return;
    // The renderer deletes its GL objects, so its context must be current.
    makeCurrent();
    m_thumbnailRenderer.reset();
    m_msaa.reset();
    m_renderer.reset();
    doneCurrent();
    m_presetDirty = m_texturesDirty = m_meshDirty = true;
}

void Viewport::setPreset(const fur::Preset& preset)
{
    m_preset = preset;
    m_presetDirty = true;
    update();
}

void Viewport::setTextures(const fur::MaterialTextures& textures)
{
    m_textures = textures;
    m_texturesDirty = true;
    ++m_texturesRevision;
    updateMapInset();
    update();
}

void Viewport::setMesh(const fur::ImportedMesh& mesh, bool demoBox)
{
    m_mesh = mesh.mesh;
    m_meshBounds = m_mesh.bounds();
    ++m_meshRevision;
    m_selectedPart = -1; // isolating shows every part until one is selected
    updateOverlay();
    m_rig = mesh.rig;
    m_bareParts = fur::defaultBareParts(m_mesh); // the host may choose others (setBareParts)
    m_baseColoursInUse.reset();
    m_meshIsDemoBox = demoBox;
    m_meshDirty = true;
    m_orbit.up = glm::dvec3(m_mesh.up);
    m_clip = -1;
    m_clipPlaying = false;
    m_clipBase = 0.0;
    m_followAnchor.reset();
    m_furScale = fur::defaultFurScale(m_mesh);
    m_furScaleValue = m_furScale.resolve(m_mesh, m_bareParts);
    updateTicking();
    if (demoBox)
        resetCamera();
    else
        frameMesh();
    update();
}

void Viewport::setBareParts(const std::vector<std::uint32_t>& bare)
{
    std::vector<std::uint32_t> sorted;
    for (const std::uint32_t p : bare)
        if (p < m_mesh.parts.size())
            sorted.push_back(p);
    std::sort(sorted.begin(), sorted.end());
    sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
    m_bareParts = std::move(sorted);
    m_followAnchor.reset(); // other parts' centre: following starts again from here
    m_furScaleValue = m_furScale.resolve(m_mesh, m_bareParts); // fitted to the furred parts
    update();
}

void Viewport::setFurScale(const fur::FurScale& scale)
{
    m_furScale = scale;
    m_furScaleValue = scale.resolve(m_mesh, m_bareParts);
    update();
}

void Viewport::setCameraFollow(bool on)
{
    m_cameraFollow = on;
    m_followAnchor.reset(); // following starts from where the camera is
    update();
}

void Viewport::followClip()
{
    if (!m_cameraFollow || m_clip < 0 || m_mode != CameraMode::Orbit || m_frameOnNextPaint) {
        m_followAnchor.reset();
        return;
    }
    const fur::FrameParams params = frameParams();
    // Measured only when the pose moved, in the mesh's own space (the
    // turntable's turn is not the character moving); the step carried into
    // the world by the model's linear part.
    if (m_followAnchor && params.pose == m_followPose)
        return;
    const fur::Bounds& furred = shownFurredBounds(params.pose);
    if (furred.empty())
        return;
    const glm::dvec3 centre = furred.centre();
    if (m_followAnchor)
        m_orbit.target += glm::dmat3(params.model) * (centre - *m_followAnchor);
    m_followAnchor = centre;
    m_followPose = params.pose;
}

const fur::Bounds& Viewport::shownFurredBounds(const fur::Pose& pose)
{
    const std::vector<std::uint32_t> without = partsWithoutShownFur();
    if (!m_shownFurBounds || m_shownFurBounds->revision != m_meshRevision ||
        !(m_shownFurBounds->pose == pose) || m_shownFurBounds->without != without)
        m_shownFurBounds =
            ShownFurBounds{m_meshRevision, pose, without, fur::furredBounds(m_mesh, without, pose)};
    return m_shownFurBounds->furred;
}

std::vector<std::uint32_t> Viewport::partsWithoutShownFur() const
{
    std::vector<std::uint32_t> parts = m_bareParts;
    const std::vector<std::uint32_t> hidden = hiddenParts();
    parts.insert(parts.end(), hidden.begin(), hidden.end());
    std::sort(parts.begin(), parts.end());
    parts.erase(std::unique(parts.begin(), parts.end()), parts.end());
    return parts;
}

void Viewport::setClip(int clip)
{
    m_followAnchor.reset();
    m_clip = clip >= 0 && std::size_t(clip) < m_rig.clips.size() ? clip : -1;
    m_clipBase = 0.0;
    m_clipClock.restart();
    if (m_clip < 0)
        m_clipPlaying = false;
    updateTicking();
    emit clipTimeChanged(0.0);
    update();
}

void Viewport::setClipPlaying(bool on)
{
    on = on && m_clip >= 0;
    if (on == m_clipPlaying)
        return;
    m_clipBase = clipTime();
    // Play at the end of a held clip starts it again.
    if (on && !m_clipLoop && m_clipBase >= m_rig.clips[std::size_t(m_clip)].duration)
        m_clipBase = 0.0;
    m_clipPlaying = on;
    m_clipClock.restart();
    updateTicking();
    update();
}

void Viewport::setClipTime(double seconds)
{
    m_clipBase = std::isfinite(seconds) ? std::max(seconds, 0.0) : 0.0;
    m_clipClock.restart();
    emit clipTimeChanged(clipTime());
    update();
}

double Viewport::clipTime() const
{
    if (m_clip < 0)
        return 0.0;
    const double duration = m_rig.clips[std::size_t(m_clip)].duration;
    double t = m_clipBase;
    if (m_clipPlaying)
        t += double(m_clipClock.nsecsElapsed()) * 1e-9 * m_clipSpeed;
    if (m_clipLoop)
        return m_rig.wrappedTime(m_clip, t);
    return std::min(t, duration);
}

void Viewport::setClipSpeed(double speed)
{
    m_clipBase = clipTime();
    m_clipClock.restart();
    m_clipSpeed = std::isfinite(speed) ? std::clamp(speed, 0.0, 100.0) : 1.0;
}

void Viewport::setClipLoop(bool loop)
{
    m_clipBase = clipTime();
    m_clipClock.restart();
    m_clipLoop = loop;
    update();
}

void Viewport::updateTicking()
{
    if (m_animating || m_clipPlaying)
        m_tickTimer.start();
    else
        m_tickTimer.stop();
}

void Viewport::setAnimating(bool on)
{
    if (on == m_animating)
        return;
    m_timeBase = timeSeconds();
    m_animating = on;
    m_clock.restart();
    updateTicking();
    update();
}

void Viewport::setTurntable(bool on)
{
    m_turntable = on;
    m_followAnchor.reset();
    update();
}

void Viewport::setMultisampling(bool on)
{
    m_multisampling = on;
    update();
}

void Viewport::setFloatBlending(bool on)
{
    m_floatBlending = on;
    update();
}

void Viewport::setBackground(const QColor& colour)
{
    m_background = colour;
    update();
}

double Viewport::timeSeconds() const
{
    return m_animating ? m_timeBase + double(m_clock.nsecsElapsed()) * 1e-9 : m_timeBase;
}

void Viewport::setTimeSeconds(double seconds)
{
    m_timeBase = seconds;
    m_clock.restart();
    update();
}

void Viewport::frameMesh()
{
    m_followAnchor.reset(); // the framing is where following starts
    m_mode = CameraMode::Orbit;
    m_frameOnNextPaint = true;
    update();
}

void Viewport::resetCamera()
{
    m_mode = CameraMode::Demo;
    m_frameOnNextPaint = false;
    update();
}

void Viewport::noteInteraction()
{
    m_interacting = true;
    m_refineTimer.start();
}

void Viewport::setOrbitCamera(const fur::OrbitCamera& camera)
{
    m_followAnchor.reset();
    m_orbit = camera;
    m_mode = CameraMode::Orbit;
    m_frameOnNextPaint = false;
    update();
}

void Viewport::useOrbitCamera()
{
    if (m_mode == CameraMode::Orbit)
        return;
    // Continue from exactly where the demo camera looks.
    const fur::Camera demo = fur::demoCamera();
    const glm::dvec3 d = demo.eye - demo.target;
    const double distance = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
    m_orbit.target = demo.target;
    m_orbit.distance = distance;
    m_orbit.yaw = std::atan2(d.y, d.x);
    m_orbit.pitch = std::asin(d.z / distance);
    m_orbit.fovYDegrees = demo.fovYDegrees;
    m_orbit.up = {0.0, 0.0, 1.0}; // the demo camera's
    m_mode = CameraMode::Orbit;
}

fur::Bounds Viewport::worldFurBounds(const glm::dmat4& model, const fur::Pose& pose) const
{
    const fur::Bounds local =
        m_renderer && !m_meshDirty ? m_renderer->furBounds(pose, m_furScaleValue) : m_meshBounds;
    return local.transformed(model);
}

glm::dmat4 Viewport::modelMatrix() const
{
    if (!m_turntable)
        return glm::dmat4(1.0);
    return fur::turntableAbout(timeSeconds() * fur::kDemoTurnRate, glm::dvec3(m_mesh.up),
                               m_meshBounds.centre());
}

fur::FrameParams Viewport::frameParams() const
{
    fur::FrameParams params;
    params.timeSeconds = timeSeconds();
    params.model = modelMatrix();
    params.background = {m_background.redF(), m_background.greenF(), m_background.blueF(), 1.0};
    params.precision = m_floatBlending ? fur::BlendPrecision::Float : fur::BlendPrecision::Target;
    params.stage = m_stage;
    fur::poseFrame(params, m_rig, m_clip, clipTime(), m_preset,
                   m_clipLoop ? fur::Rig::Playback::Loop : fur::Rig::Playback::Hold);
    params.bareParts = m_bareParts;
    params.hiddenParts = hiddenParts();
    params.furScale = m_furScaleValue;
    if (m_mode == CameraMode::Demo) {
        params.camera = fur::demoCamera();
        // The demo's near 20 / far 1000 suit its box; other meshes get planes
        // from their own bounds (docs/design.md, "Numerical stability").
        if (!m_meshIsDemoBox)
            fur::fitClipPlanes(params.camera, worldFurBounds(params.model, params.pose));
    } else {
        params.camera = m_orbit.toCamera(worldFurBounds(params.model, params.pose));
    }
    return params;
}

void Viewport::setPaintMode(bool on)
{
    if (m_painting && !on) {
        m_painting = false;
        emit paintReleased(); // the stroke ends where it is
    }
    m_paintMode = on;
    m_painting = false;
    setMouseTracking(on);
    if (!on)
        setBrushOutline({});
    updateMapInset();
    update(); // the light gizmos hide while painting
}

ScreenProjection Viewport::meshProjection() const
{
    return meshProjection(frameParams());
}

ScreenProjection Viewport::meshProjection(const fur::FrameParams& params) const
{
    const double w = std::max(width(), 1), h = std::max(height(), 1);
    return ScreenProjection(params.camera.projection(w / h) * params.camera.view() * params.model,
                            QSizeF(w, h));
}

void Viewport::setMapInset(MapInset which)
{
    if (which == m_mapInset)
        return;
    m_mapInset = which;
    updateMapInset();
}

void Viewport::updateMapInset()
{
    const bool shown = m_paintMode && m_mapInset != MapInset::None;
    const bool had = !m_mapInsetPicture.isNull();
    m_mapInsetPicture =
        shown ? mapInsetImage(m_mapInset == MapInset::Length ? m_textures.length : m_textures.direction,
                              m_mapInset)
              : QImage();
    if (shown && m_mapInsetPicture.isNull()) {
        // Nothing painted or loaded in that slot yet: say so where the map would be.
        m_mapInsetPicture = QImage(kMapInsetSize, kMapInsetSize / 3, QImage::Format_RGB32);
        m_mapInsetPicture.fill(QColor(40, 40, 40));
        QPainter p(&m_mapInsetPicture);
        p.setPen(QColor(220, 220, 220));
        p.drawText(m_mapInsetPicture.rect(), Qt::AlignCenter | Qt::TextWordWrap,
                   tr("No map yet: paint to make one"));
    }
    if (had || !m_mapInsetPicture.isNull())
        updateOverlay();
}

void Viewport::setDirectionStrokes(std::vector<QLineF> strokes)
{
    if (strokes.empty() && m_directionStrokes.empty())
        return;
    m_directionStrokes = std::move(strokes);
    updateOverlay();
}

void Viewport::setBrushOutline(const QPolygonF& outline, const QPolygonF& falloff)
{
    if (outline == m_brushOutline && falloff == m_brushFalloff)
        return;
    m_brushOutline = outline;
    m_brushFalloff = outline.isEmpty() ? QPolygonF() : falloff;
    updateOverlay();
}

void Viewport::updateOverlay()
{
    m_outlineOverlay->setGeometry(rect());
    m_outlineOverlay->setVisible(!m_brushOutline.isEmpty() || m_selectedPart >= 0 || !m_gizmos.empty() ||
                                 !m_directionStrokes.empty() || !m_mapInsetPicture.isNull());
    m_outlineOverlay->raise();
    m_outlineOverlay->update();
}

void Viewport::setShadowMapShown(bool on)
{
    m_shadowMapShown = on;
    if (!on) {
        m_shadowMapPicture = QImage();
        m_shadowMapLight = -1;
        m_outlineOverlay->update();
    }
    update(); // the next frame reads its map
}

void Viewport::updateShadowMapPicture()
{
    const bool had = !m_shadowMapPicture.isNull();
    m_shadowMapPicture = QImage();
    m_shadowMapLight = -1;
    if (m_shadowMapShown && m_renderer)
        for (int i = 0; i < int(std::min<std::size_t>(m_stage.lights.size(), fur::kMaxStageLights)); ++i) {
            const fur::Image map = fur::diagnostics(*m_renderer).shadowMap(i, kMapInsetSize);
            if (map.empty())
                continue;
            // Near the light white, far black: the casters stand out of the empty map.
            QImage picture(map.width, map.height, QImage::Format_Grayscale8);
            for (int y = 0; y < map.height; ++y) {
                uchar* row = picture.scanLine(y);
                for (int x = 0; x < map.width; ++x)
                    row[x] = uchar(std::lround(255.0 * std::clamp(1.0 - double(map.at(x, y, 0)), 0.0, 1.0)));
            }
            m_shadowMapPicture = picture;
            m_shadowMapLight = i;
            break;
        }
    if (had || !m_shadowMapPicture.isNull())
        m_outlineOverlay->update();
}

void Viewport::setLightGizmosShown(bool on)
{
    m_lightGizmosShown = on;
    update(); // the next frame makes or drops them
}

bool Viewport::lightGizmosVisible() const
{
    return m_lightGizmosShown && !m_paintMode && m_preset.shading.lit() && !m_stage.lights.empty();
}

void Viewport::setSelectedLight(int light)
{
    if (light == m_selectedLight)
        return;
    m_selectedLight = light;
    m_outlineOverlay->update();
}

void Viewport::updateGizmos(const fur::FrameParams& params)
{
    const bool had = !m_gizmos.empty();
    m_gizmos.clear();
    if (lightGizmosVisible()) {
        // Round the fur shown (not a bare base or hidden parts), else the whole.
        const fur::Bounds& furred = shownFurredBounds(params.pose);
        const fur::Bounds b =
            !furred.empty() && m_renderer && !m_meshDirty
                ? m_renderer->furBoundsAround(furred, m_furScaleValue).transformed(params.model)
                : worldFurBounds(params.model, params.pose);
        if (!b.empty()) {
            m_gizmoFrame =
                GizmoFrame::around(params.camera, QSizeF(size()), b.min, b.max, glm::dvec3(m_mesh.up));
            m_gizmos = furstudio::lightGizmos(m_stage, m_gizmoFrame);
        }
    }
    if (had || !m_gizmos.empty())
        updateOverlay();
}

void Viewport::setSelectedPart(int part)
{
    m_selectedPart = part >= 0 && std::size_t(part) < m_mesh.parts.size() ? part : -1;
    updateOverlay();
    if (m_isolating) {
        m_followAnchor.reset();
        update(); // another part shown alone
    }
}

void Viewport::setIsolating(bool on)
{
    m_isolating = on;
    m_followAnchor.reset();
    update();
}

std::vector<std::uint32_t> Viewport::partsBut(int part) const
{
    std::vector<std::uint32_t> others;
    for (std::uint32_t p = 0; p < m_mesh.parts.size(); ++p)
        if (int(p) != part)
            others.push_back(p);
    return others;
}

std::vector<std::uint32_t> Viewport::hiddenParts() const
{
    return m_isolating && m_selectedPart >= 0 ? partsBut(m_selectedPart) : std::vector<std::uint32_t>{};
}

QRectF Viewport::selectionRect() const
{
    if (m_selectedPart < 0 || std::size_t(m_selectedPart) >= m_mesh.parts.size())
        return {};
    const fur::Bounds b = fur::furredBounds(m_mesh, partsBut(m_selectedPart), frameParams().pose);
    if (b.empty())
        return {};
    // Every corner in front of the eye (QRectF::united ignores empty rectangles: by hand).
    const ScreenProjection projection = meshProjection();
    double left = 1e300, top = 1e300, right = -1e300, bottom = -1e300;
    for (int i = 0; i < 8; ++i)
        if (const std::optional<QPointF> p = projection.project(b.corner(i))) {
            left = std::min(left, p->x());
            right = std::max(right, p->x());
            top = std::min(top, p->y());
            bottom = std::max(bottom, p->y());
        }
    if (left > right)
        return {};
    return QRectF(QPointF(left, top), QPointF(right, bottom)).adjusted(-2.0, -2.0, 2.0, 2.0);
}

int Viewport::partAt(const QPointF& point) const
{
    if (m_mesh.parts.empty())
        return -1;
    const fur::FrameParams params = frameParams();
    std::vector<glm::dvec3> positions;
    if (params.pose.empty())
        positions.assign(m_mesh.positions.begin(), m_mesh.positions.end());
    else
        positions = fur::poseSurface(m_mesh, params.pose).positions;
    // The parts drawn (hidden ones are not there to click).
    const ShownTriangles shown = shownTriangles(m_mesh, params.hiddenParts);
    const fur::MeshPicker picker(std::move(positions), shown.indices);
    const Ray ray = meshRay(point);
    const std::optional<fur::PickHit> hit = picker.pick(ray.origin, ray.direction);
    return hit ? shown.partOf[hit->triangle] : -1;
}

void Viewport::frameSelected()
{
    m_followAnchor.reset();
    const fur::FrameParams params = frameParams();
    const std::vector<std::uint32_t> bare = m_selectedPart >= 0 ? partsBut(m_selectedPart) : m_bareParts;
    const fur::Bounds surface = fur::furredBounds(m_mesh, bare, params.pose);
    const fur::Bounds around =
        m_renderer && !m_meshDirty ? m_renderer->furBoundsAround(surface, m_furScaleValue) : surface;
    useOrbitCamera();
    const fur::RenderTarget target = renderTarget();
    m_orbit.frame(around.transformed(params.model),
                  target.height > 0 ? double(target.width) / target.height : 16.0 / 9.0);
    m_frameOnNextPaint = false;
    update();
}

void Viewport::updatePaintedRegion(fur::Renderer::PaintableMap which, const fur::Image& map,
                                   const QRect& region)
{
    fur::Image& shown =
        which == fur::Renderer::PaintableMap::Length ? m_textures.length : m_textures.direction;
    const QRect inside = region.intersected(QRect(0, 0, map.width, map.height));
    if (shown.width != map.width || shown.height != map.height || shown.channels != map.channels) {
        shown = map; // not what the renderer has: the whole map goes up
        m_texturesDirty = true;
    } else if (!inside.isEmpty()) {
        fur::restore(shown, fur::snapshot(map, inside.x(), inside.y(), inside.width(), inside.height()));
        shown.highDynamicRange = map.highDynamicRange;
        m_paintedRegions.push_back({which, inside});
    }
    ++m_texturesRevision;
    updateMapInset();
    update();
}

fur::RenderTarget Viewport::renderTarget() const
{
    const qreal ratio = devicePixelRatioF();
    return {defaultFramebufferObject(), 0, 0, int(std::lround(width() * ratio)),
            int(std::lround(height() * ratio))};
}

fur::RenderTarget Viewport::drawTarget() const
{
    if (m_msaa)
        return {m_msaa->framebuffer(), 0, 0, m_msaa->width(), m_msaa->height()};
    return renderTarget();
}

void Viewport::prepareMultisampling(const fur::RenderTarget& target)
{
    if (!multisampling() || target.width <= 0 || target.height <= 0) {
        m_msaa.reset();
        return;
    }
    if (!m_msaa || m_msaa->width() != target.width || m_msaa->height() != target.height)
        m_msaa.emplace(target.width, target.height, kSamples);
}

double Viewport::measureMultisampleCost(const fur::RenderTarget& target)
{
    // Three frames each way at the viewport's size, median, GL finished.
    const fur::FrameParams params = frameParams();
    const auto median = [&](fur::OffscreenFramebuffer& fb) {
        std::vector<double> ms;
        for (int i = 0; i < 4; ++i) {
            QElapsedTimer t;
            t.start();
            m_renderer->render(params, {fb.framebuffer(), 0, 0, fb.width(), fb.height()});
            fur::Renderer::finish();
            if (i > 0) // the first compiles and warms caches
                ms.push_back(double(t.nsecsElapsed()));
        }
        std::sort(ms.begin(), ms.end());
        return ms[ms.size() / 2];
    };
    fur::OffscreenFramebuffer plain(target.width, target.height),
        multi(target.width, target.height, kSamples);
    const double ratio = median(multi) / std::max(median(plain), 1.0);
    return ratio;
}

void Viewport::initializeGL()
{
    // Qt destroys the context when the widget moves to another window; the
    // renderer's GL objects go with it and are made again.
    connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &Viewport::releaseGl, Qt::UniqueConnection);
    try {
        m_renderer.emplace();
        m_description = QString::fromStdString(fur::Renderer::contextDescription());
        m_maxTextureSize = fur::Renderer::maxTextureSize();
        emit glReady();
    } catch (const std::exception& e) {
        m_renderer.reset();
        reportError(tr("OpenGL: %1").arg(QString::fromUtf8(e.what())));
    }
}

void Viewport::paintGL()
{
    if (!m_renderer)
        return;
    try {
        QElapsedTimer timer;
        timer.start();
        if (m_meshDirty) {
            m_renderer->setMesh(m_mesh);
            m_meshDirty = false;
        }
        if (m_presetDirty) {
            m_renderer->setPreset(m_preset);
            m_presetDirty = false;
        }
        refreshBaseColours();
        if (!m_texturesDirty)
            for (const PaintedRegion& p : m_paintedRegions) {
                const fur::Image& map =
                    p.which == fur::Renderer::PaintableMap::Length ? m_textures.length : m_textures.direction;
                if (!m_renderer->updatePaintedMap(p.which, map, p.region.x(), p.region.y(), p.region.width(),
                                                  p.region.height()))
                    m_texturesDirty = true; // the GPU holds another image: hand the whole over
            }
        m_paintedRegions.clear();
        if (m_texturesDirty) {
            m_textures.baseColours = m_baseColours;
            m_renderer->setTextures(m_textures);
            m_texturesDirty = false;
        }
        const fur::RenderTarget target = renderTarget();
        if (m_frameOnNextPaint && target.height > 0) {
            // The furred parts framed (a character, not the base it stands on).
            const fur::FrameParams framed = frameParams();
            const fur::Bounds furred =
                m_meshDirty ? worldFurBounds(framed.model, framed.pose)
                            : m_renderer
                                  ->furBoundsAround(fur::furredBounds(m_mesh, m_bareParts, framed.pose),
                                                    m_furScaleValue)
                                  .transformed(framed.model);
            m_orbit.frame(furred, double(target.width) / target.height);
            m_frameOnNextPaint = false;
        }
        if (!m_multisampling && target.width > 0 && target.height > 0) {
            // Measured once per GL (the renderer string names it), then remembered.
            const QString key = "viewport/multisampleCost/" + QString(m_description).replace('/', '_');
            QSettings settings;
            const double cost =
                settings.contains(key) ? settings.value(key).toDouble() : measureMultisampleCost(target);
            settings.setValue(key, cost);
            m_multisampling = cost < kMultisampleCostLimit;
            emit multisamplingDecided(*m_multisampling, cost);
            timer.restart();
        }
        const bool preview =
            m_interacting && m_fullFrameMs > m_interactiveFrameMs && target.width > 1 && target.height > 1;
        followClip();
        const fur::FrameParams params = frameParams();
        if (preview) {
            // Half the resolution while the user moves: drawn smaller, scaled up.
            const int w = std::max(target.width / 2, 1), h = std::max(target.height / 2, 1);
            if (!m_preview || m_preview->width() != w || m_preview->height() != h)
                m_preview.emplace(w, h);
            // A close-up's added shells too (the last full frame's): the authored count.
            fur::FrameParams lighter = params;
            if (m_fullFrameAddedShells)
                lighter.shellCount = std::clamp(m_preset.shells.layers, 1, fur::limits::kMaxLayers);
            m_stats = m_renderer->render(lighter, {m_preview->framebuffer(), 0, 0, w, h});
            m_preview->scaleInto(target);
        } else {
            prepareMultisampling(target);
            m_stats = m_renderer->render(params, drawTarget());
            if (m_msaa)
                m_msaa->resolveInto(target);
        }
        m_previewShown = preview;
        // Waiting for the GPU makes the frame time honest (and costs little:
        // the compositor needs the finished image anyway).
        fur::Renderer::finish();
        m_frameMs = double(timer.nsecsElapsed()) * 1e-6;
        if (!preview) {
            m_fullFrameMs = m_frameMs;
            m_fullFrameAddedShells = m_stats.addedShells;
        }
        ++m_frames;
        updateShadowMapPicture();
        updateGizmos(params);
        if (m_selectedPart >= 0 || !m_gizmos.empty())
            m_outlineOverlay->update(); // the box and the gizmos follow the camera and the pose
        emit frameRendered();
    } catch (const std::exception& e) {
        m_gizmos.clear(); // nothing drawn for them to stand on
        updateOverlay();
        reportError(QString::fromUtf8(e.what()));
    }
}

void Viewport::tick()
{
    if (!isVisible())
        return;
    if (m_clipPlaying) {
        // The timeline follows the clock whether or not the pose changes
        // (a held step key draws nothing new).
        const double t = clipTime();
        emit clipTimeChanged(t);
        if (!m_clipLoop && t >= m_rig.clips[std::size_t(m_clip)].duration) {
            setClipPlaying(false);
            emit clipPlayingChanged(false);
        }
    }
    if (!m_renderer || m_presetDirty || m_texturesDirty || m_meshDirty || m_frameOnNextPaint ||
        m_renderer->frameWouldChange(frameParams(), drawTarget()) || bool(m_msaa) != multisampling())
        update();
}

void Viewport::refreshBaseColours()
{
    const std::vector<char> inUse = fur::baseColoursInUse(m_mesh, m_preset, m_bareParts);
    if (m_baseColoursInUse && *m_baseColoursInUse == inUse)
        return;
    m_baseColoursInUse = inUse;
    m_texturesDirty = true;
    try {
        std::vector<std::string> warnings;
        m_baseColours = m_baseColourCache.loadBaseColours(m_mesh, inUse, m_maxTextureSize, &warnings);
        for (const std::string& w : warnings) {
            const QString text = QString::fromStdString(w);
            QMetaObject::invokeMethod(
                this, [this, text] { emit notice(text); }, Qt::QueuedConnection);
        }
    } catch (const fur::Error& e) {
        // A broken image: the factors alone, and the reason shown.
        m_baseColours = m_baseColourCache.loadBaseColours(m_mesh, {}, m_maxTextureSize);
        reportError(QString::fromUtf8(e.what()));
    }
}

void Viewport::reportError(const QString& message)
{
    // Queued: the receiver may open a dialog, which must not happen inside paintGL.
    QMetaObject::invokeMethod(
        this, [this, message] { emit renderError(message); }, Qt::QueuedConnection);
}

QImage Viewport::renderThumbnail(const fur::Preset& preset, const fur::MaterialTextures& textures, int size)
{
    if (!m_renderer || size <= 0)
        return {};
    makeCurrent();
    QImage image;
    try {
        if (!m_thumbnailRenderer) {
            m_thumbnailRenderer.emplace();
            m_thumbnailRenderer->setMesh(fur::makeRoundedBox());
        }
        m_thumbnailRenderer->setPreset(preset);
        m_thumbnailRenderer->setTextures(textures);
        fur::OffscreenFramebuffer framebuffer(size, size, 4);
        fur::FrameParams params;
        params.model = fur::turntable(0.6);
        params.background = {m_background.redF(), m_background.greenF(), m_background.blueF(), 1.0};
        fur::OrbitCamera orbit;
        orbit.yaw = 0.0;
        orbit.pitch = 0.7;
        const fur::Bounds bounds = m_thumbnailRenderer->furBounds().transformed(params.model);
        orbit.frame(bounds, 1.0);
        params.camera = orbit.toCamera(bounds);
        m_thumbnailRenderer->render(params, {framebuffer.framebuffer(), 0, 0, size, size});
        image = toQImage(framebuffer.read());
    } catch (const std::exception& e) {
        reportError(QString::fromUtf8(e.what()));
    }
    doneCurrent();
    return image;
}

void Viewport::setStage(const fur::Stage& stage)
{
    if (stage == m_stage)
        return;
    m_stage = stage;
    if (m_preset.shading.lit()) // the stage does not reach an unlit preset's image
        update();
}

void Viewport::mousePressEvent(QMouseEvent* event)
{
    // Paint mode: a plain left press paints; with Alt it orbits as usual.
    if (m_paintMode && event->button() == Qt::LeftButton &&
        !(event->modifiers() & (Qt::AltModifier | Qt::ShiftModifier | Qt::ControlModifier))) {
        m_painting = true;
        emit paintPressed(event->position());
        event->accept();
        return;
    }
    // A plain left press on a light's handle drags that light.
    if (event->button() == Qt::LeftButton && event->modifiers() == Qt::NoModifier && lightGizmosVisible()) {
        if (const int g = gizmoAt(m_gizmos, event->position()); g >= 0) {
            m_draggedLight = m_gizmos[std::size_t(g)].light;
            m_dragFront = !m_gizmos[std::size_t(g)].behind;
            setSelectedLight(m_draggedLight);
            emit lightPicked(m_draggedLight);
            event->accept();
            return;
        }
    }
    m_dragButton = event->button();
    m_pressPoint = event->position();
    if (m_dragButton == Qt::LeftButton && (event->modifiers() & Qt::ShiftModifier))
        m_dragButton = Qt::MiddleButton;
    else if (m_dragButton == Qt::LeftButton && (event->modifiers() & Qt::ControlModifier))
        m_dragButton = Qt::RightButton; // turns the key light
    // As Substance's Shift + right drag: the environment turns under the fur.
    m_turningEnvironment = m_dragButton == Qt::RightButton && (event->modifiers() & Qt::ShiftModifier) &&
                           m_stage.ambient.kind == fur::AmbientKind::Environment;
    m_lastMouse = event->position().toPoint();
    event->accept();
}

void Viewport::mouseMoveEvent(QMouseEvent* event)
{
    if (m_painting) {
        emit paintDragged(event->position());
        return;
    }
    if (m_paintMode && m_dragButton == Qt::NoButton) {
        emit pointerMoved(event->position());
        return;
    }
    if (m_draggedLight >= 0) {
        if (std::size_t(m_draggedLight) >= m_stage.lights.size())
            return;
        // The handle follows the pointer over the sphere, for the camera the gizmos were drawn for.
        fur::DirectionalLight& light = m_stage.lights[std::size_t(m_draggedLight)];
        light = draggedLight(light, m_gizmoFrame, event->position(), m_dragFront);
        emit stageDragged(m_stage);
        noteInteraction();
        update();
        return;
    }
    const QPoint pos = event->position().toPoint();
    const QPoint delta = pos - m_lastMouse;
    m_lastMouse = pos;
    if (m_dragButton == Qt::NoButton || delta.isNull())
        return;
    if (m_turningEnvironment) {
        // Right adds to its rotation, half a degree a pixel, kept to a
        // tenth of a degree as the dock shows it.
        double& r = m_stage.ambient.rotationDegrees;
        r = std::round(std::remainder(r + delta.x() * 0.5, 360.0) * 10.0) / 10.0;
        emit stageDragged(m_stage);
        noteInteraction();
        update();
        return;
    }
    if (m_dragButton == Qt::RightButton) {
        // The first light follows the drag: right turns it right (camera
        // lights) or about +Z (world), up raises it; half a degree a pixel.
        if (m_stage.lights.empty())
            return;
        fur::DirectionalLight& key = m_stage.lights.front();
        key.azimuthDegrees = std::remainder(key.azimuthDegrees + delta.x() * 0.5, 360.0);
        key.elevationDegrees = std::clamp(key.elevationDegrees - delta.y() * 0.5, -90.0, 90.0);
        emit stageDragged(m_stage);
        noteInteraction();
        update();
        return;
    }
    useOrbitCamera();
    const double h = std::max(height(), 1);
    if (m_dragButton == Qt::LeftButton)
        m_orbit.orbit(-delta.x() * 0.01, delta.y() * 0.01);
    else if (m_dragButton == Qt::MiddleButton)
        m_orbit.pan(-delta.x() / h, delta.y() / h);
    m_frameOnNextPaint = false;
    noteInteraction();
    update();
}

void Viewport::mouseReleaseEvent(QMouseEvent* event)
{
    if (m_painting && event->button() == Qt::LeftButton) {
        m_painting = false;
        emit paintReleased();
        event->accept();
        return;
    }
    if (m_draggedLight >= 0 && event->button() == Qt::LeftButton) {
        m_draggedLight = -1;
        event->accept();
        return;
    }
    // A left click that did not drag (outside paint mode, no modifier):
    // the part under it.
    const QPointF moved = event->position() - m_pressPoint;
    if (event->button() == Qt::LeftButton && m_dragButton == Qt::LeftButton &&
        event->modifiers() == Qt::NoModifier && moved.manhattanLength() < 4.0)
        emit partClicked(partAt(event->position()));
    m_dragButton = Qt::NoButton;
    m_turningEnvironment = false;
    event->accept();
}

void Viewport::leaveEvent(QEvent* event)
{
    if (m_paintMode)
        emit pointerLeft();
    QOpenGLWidget::leaveEvent(event);
}

void Viewport::wheelEvent(QWheelEvent* event)
{
    useOrbitCamera();
    m_orbit.zoom(std::pow(0.85, event->angleDelta().y() / 120.0));
    m_frameOnNextPaint = false;
    noteInteraction();
    update();
    event->accept();
}

} // namespace furstudio
