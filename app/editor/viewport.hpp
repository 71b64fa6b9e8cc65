#pragma once
// The live viewport: a QOpenGLWidget that hands its framebuffer to
// fur::Renderer (the one render path) and owns nothing GL beyond that.
// It redraws only when something changed or the scene animates.
#include "light_gizmos.hpp"
#include "map_inset.hpp"

#include <fur/material/material_textures.hpp>
#include <fur/material/texture_cache.hpp>
#include <fur/mesh/gltf_import.hpp>
#include <fur/mesh/mesh.hpp>
#include <fur/mesh/rig.hpp>
#include <fur/preset/preset.hpp>
#include <fur/render/camera.hpp>
#include <fur/render/fur_scale.hpp>
#include <fur/render/offscreen.hpp>
#include <fur/render/render_types.hpp>
#include <fur/render/renderer.hpp>
#include <fur/render/renderer_diagnostics.hpp>

#include <QColor>
#include <QElapsedTimer>
#include <QLineF>
#include <QOpenGLWidget>
#include <QPoint>
#include <QPolygonF>
#include <QRect>
#include <QTimer>
#include <optional>
#include <vector>

namespace furstudio {

// OpenGL 3.3 core with depth: call before QApplication exists.
void setDefaultSurfaceFormat();

class Viewport : public QOpenGLWidget {
    Q_OBJECT
public:
    enum class CameraMode {
        Demo,  // the original demo's camera (eye 190,0,270; 15 degrees)
        Orbit, // mouse-driven orbit, pan and zoom
    };

    static constexpr int kSamples = 4; // multisampling, when on
    // Multisampling is off by default where it costs more than this: the
    // ratio of a multisampled frame's time to a plain one, measured once on
    // the running GL at the first frame (multisamplingDecided).
    static constexpr double kMultisampleCostLimit = 1.3;

    explicit Viewport(QWidget* parent = nullptr);
    ~Viewport() override;

    void setPreset(const fur::Preset& preset);
    void setTextures(const fur::MaterialTextures& textures);
    // `demoBox`: the built-in rounded box, seen by the demo camera with the
    // demo's own clip planes; any other mesh is framed by the orbit camera,
    // upright about its up axis, in its rest pose. The clip goes back to none.
    void setMesh(const fur::ImportedMesh& mesh, bool demoBox);
    const fur::Rig& rig() const { return m_rig; }
    const fur::Mesh& mesh() const { return m_mesh; }

    // The timeline: the rig's clip that poses the mesh (-1: the rest pose),
    // its clock (seconds into the clip, run at `speed` while playing, looped
    // or held at the end) apart from the wind's.
    void setClip(int clip);
    int clip() const { return m_clip; }
    void setClipPlaying(bool on);
    bool clipPlaying() const { return m_clipPlaying; }
    void setClipTime(double seconds);
    double clipTime() const; // in [0, duration]
    void setClipSpeed(double speed);
    double clipSpeed() const { return m_clipSpeed; }
    void setClipLoop(bool loop);
    bool clipLoop() const { return m_clipLoop; }

    // Camera follow: while on and a clip poses the mesh, the orbit camera's
    // target moves as the furred parts' posed bounds' centre moves, frame to
    // frame (a clip that walks the character away keeps it in view); the
    // user's orbit, pan and zoom stay, relative to it.
    void setCameraFollow(bool on);
    bool cameraFollow() const { return m_cameraFollow; }

    // The current mesh's parts without fur (FrameParams::bareParts), sorted.
    void setBareParts(const std::vector<std::uint32_t>& bare);
    const std::vector<std::uint32_t>& bareParts() const { return m_bareParts; }

    // Mesh units per preset unit for the current mesh (fur/render/fur_scale.hpp).
    void setFurScale(const fur::FurScale& scale);
    const fur::FurScale& furScaleSetting() const { return m_furScale; }
    double furScale() const { return m_furScaleValue; }

    // Animation drives the wind and the turntable; paused, the clock stops.
    void setAnimating(bool on);
    bool animating() const { return m_animating; }
    void setTurntable(bool on);
    bool turntable() const { return m_turntable; }
    // On: frames draw into a kSamples-times multisampled framebuffer of the
    // core's and are resolved into the widget's (the original demo's canvas
    // is multisampled: WebGL's default antialias). Calling this settles the
    // choice; until then the first frame measures the cost and decides.
    void setMultisampling(bool on);
    bool multisampling() const { return m_multisampling.value_or(false); }
    // Shells blend in half float and resolve with dithering (fur::BlendPrecision::Float).
    void setFloatBlending(bool on);
    bool floatBlending() const { return m_floatBlending; }
    void setBackground(const QColor& colour);
    QColor background() const { return m_background; }
    // The light stage lit presets are drawn under (unlit ones ignore it).
    void setStage(const fur::Stage& stage);
    const fur::Stage& stage() const { return m_stage; }
    // The animation clock in seconds (tests pause it at a known time).
    double timeSeconds() const;
    void setTimeSeconds(double seconds);

    void frameMesh();   // orbit camera around the fur's bounds
    void resetCamera(); // back to the demo camera
    // This orbit camera, kept (a scene file's view: not framed again).
    void setOrbitCamera(const fur::OrbitCamera& camera);
    CameraMode cameraMode() const { return m_mode; }
    const fur::OrbitCamera& orbitCamera() const { return m_orbit; }
    // What the next frame draws: camera, model, time, pose, fur scale.
    fur::FrameParams frameParams() const;

    // Paint mode (the brush, brush_tool.hpp): the left button paints instead
    // of orbiting (Alt+left still orbits, Shift+left pans, Ctrl+left turns
    // the light); the viewport reports where, the brush does the rest.
    void setPaintMode(bool on);
    bool paintMode() const { return m_paintMode; }
    using Ray = ScreenProjection::Ray;
    // The next frame's projection of the mesh's own space (the model's turn
    // folded in: where the posed vertices are) onto the widget.
    ScreenProjection meshProjection() const;
    // ... for those frame parameters (frameParams()'s, made once by a caller that needs both).
    ScreenProjection meshProjection(const fur::FrameParams& params) const;
    // The ray from the eye through a point of the widget, in the mesh's own space.
    Ray meshRay(const QPointF& point) const { return meshProjection().ray(point); }
    // Where a point of the mesh's space shows in the widget; none behind the eye.
    std::optional<QPointF> widgetPoint(const glm::dvec3& meshPoint) const
    {
        return meshProjection().project(meshPoint);
    }
    // The part the Outline selected (-1: none), shown by a box round it in
    // this pose, drawn over the frame; the part under a widget point (-1:
    // none); View > Frame Selected: the orbit camera round the selected
    // part, or round the furred parts with none.
    void setSelectedPart(int part);
    int selectedPart() const { return m_selectedPart; }
    QRectF selectionRect() const; // widget coordinates; empty when nothing is selected
    // Isolate (the Outline's): while on, only the selected part is drawn
    // (FrameParams::hiddenParts holds the others; with none selected, all
    // are drawn) and a click picks among the parts drawn.
    void setIsolating(bool on);
    bool isolating() const { return m_isolating; }
    std::vector<std::uint32_t> hiddenParts() const;
    int partAt(const QPointF& point) const;
    void frameSelected();
    // Light gizmos (light_gizmos.hpp): over a lit preset's frame, outside
    // paint mode, while shown (View > Light Gizmos). A plain left drag on a
    // handle turns its light (stageDragged) and picks it (lightPicked); the
    // selected light's handle is ringed.
    void setLightGizmosShown(bool on);
    bool lightGizmosShown() const { return m_lightGizmosShown; }
    bool lightGizmosVisible() const;
    void setSelectedLight(int light);
    int selectedLight() const { return m_selectedLight; }
    // As the last frame drew them (empty while hidden) and what for.
    const std::vector<LightGizmo>& lightGizmos() const { return m_gizmos; }
    const GizmoFrame& gizmoFrame() const { return m_gizmoFrame; }
    // Paint mode's direction overlay (direction_overlay.hpp): strokes in
    // widget coordinates drawn over the frame (empty: none).
    void setDirectionStrokes(std::vector<QLineF> strokes);
    const std::vector<QLineF>& directionStrokes() const { return m_directionStrokes; }
    // Paint mode's map view (map_inset.hpp): the direction or length map
    // as the frame shows it, drawn in the corner while painting; the
    // picture as drawn (null while none shows).
    void setMapInset(MapInset which);
    MapInset mapInset() const { return m_mapInset; }
    const QImage& mapInsetPicture() const { return m_mapInsetPicture; }
    // View > Shadow Map (docs/editor.md): the first casting light's shadow
    // map as the last frame drew it, in the bottom right corner, near the
    // light white, the far end and nothing black; the picture as drawn and
    // the light it is of (null and -1 while off or no light casts).
    void setShadowMapShown(bool on);
    bool shadowMapShown() const { return m_shadowMapShown; }
    const QImage& shadowMapPicture() const { return m_shadowMapPicture; }
    int shadowMapLight() const { return m_shadowMapLight; }
    // The direction map the frame shows (as painted so far), and a count
    // bumped whenever the textures the renderer takes change.
    const fur::Image& directionMap() const { return m_textures.direction; }
    long long texturesRevision() const { return m_texturesRevision; }
    // The brush's outline in widget coordinates, drawn over the frame (empty: none).
    // `falloff`: where the falloff begins inside it (empty: none drawn).
    void setBrushOutline(const QPolygonF& outline, const QPolygonF& falloff = {});
    void updateOverlay();
    const QPolygonF& brushOutline() const { return m_brushOutline; }
    const QPolygonF& brushFalloffOutline() const { return m_brushFalloff; }
    // `region` of a painted map changed: the renderer writes it in place
    // (Renderer::updatePaintedMap) at the next frame, not the whole map.
    void updatePaintedRegion(fur::Renderer::PaintableMap which, const fur::Image& map, const QRect& region);
    // Bumped by every setMesh: what a brush's surface was built from.
    int meshRevision() const { return m_meshRevision; }

    // The preset on the built-in box, square, framed; empty before the GL
    // context exists or on failure.
    QImage renderThumbnail(const fur::Preset& preset, const fur::MaterialTextures& textures, int size);

    bool hasRenderer() const { return m_renderer.has_value(); }
    // What the viewport's renderer has uploaded so far (zeros before the GL exists).
    fur::UploadCounts uploadCounts() const
    {
        return m_renderer ? fur::uploadCounts(*m_renderer) : fur::UploadCounts{};
    }
    const fur::FrameStats& lastStats() const { return m_stats; }
    double lastFrameMilliseconds() const { return m_frameMs; }
    // Staying interactive (docs/editor.md): while the user orbits, pans,
    // zooms, turns the light, drags a slider or scrubs (noteInteraction),
    // and the last full frame took longer than the limit, frames draw at
    // half the resolution, scaled up, and without a close-up's added shells
    // (the authored count); kRefineMs after the last input the full frame
    // follows.
    static constexpr double kInteractiveFrameMs = 100.0;
    static constexpr int kRefineMs = 250;
    void noteInteraction();
    bool lastFrameWasPreview() const { return m_previewShown; }
    void setInteractiveFrameLimit(double ms) { m_interactiveFrameMs = ms; } // tests: 0 makes every frame slow
    long long framesRendered() const { return m_frames; }
    QString rendererDescription() const { return m_description; }
    int maxTextureSize() const { return m_maxTextureSize; }

signals:
    void frameRendered();
    // The GL context exists and the renderer was made (maxTextureSize is known).
    void glReady();
    // The first frame's measurement: multisampling costs `cost` times a frame.
    void multisamplingDecided(bool on, double cost);
    // The clip clock moved (while playing, once a frame) or was set.
    void clipTimeChanged(double seconds);
    // Playback stopped by itself at the end of a clip that does not loop.
    void clipPlayingChanged(bool playing);
    // Ctrl-drag turned the first light, or a gizmo drag its light (azimuth and elevation).
    void stageDragged(const fur::Stage& stage);
    // A press on a light's gizmo.
    void lightPicked(int light);
    // GL context or shader failure, mesh rejected by the renderer.
    void renderError(const QString& message);
    // Something the author should know that is not a failure (an image of
    // the mesh downscaled to fit).
    void notice(const QString& message);
    // Paint mode: the left button went down, moved and came up at these
    // widget points; the pointer moved with no button down; it left.
    void paintPressed(const QPointF& point);
    void paintDragged(const QPointF& point);
    void paintReleased();
    void pointerMoved(const QPointF& point);
    void pointerLeft();
    // A left click without a drag outside paint mode, on this part (-1: none).
    void partClicked(int part);

protected:
    void initializeGL() override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void leaveEvent(QEvent* event) override;

private:
    void releaseGl();
    void tick();
    void useOrbitCamera();
    void updateTicking();
    // The model's turn about the mesh's own centre (the demo's box sits at
    // the origin, so it turns exactly as in the demo).
    glm::dmat4 modelMatrix() const;
    // The mesh's material colours the frame shows (bare parts, a diffuse
    // slot of source "mesh"), decoded again only when the mesh or that
    // choice changes; handed to the renderer with the preset's textures.
    void refreshBaseColours();
    fur::RenderTarget renderTarget() const; // the widget's framebuffer
    fur::RenderTarget drawTarget() const;   // where the renderer draws: renderTarget() or m_msaa
    void prepareMultisampling(const fur::RenderTarget& target);
    double measureMultisampleCost(const fur::RenderTarget& target);
    // Every part of the mesh but `part`, sorted.
    std::vector<std::uint32_t> partsBut(int part) const;
    // The fur's bounds with the mesh in `pose`, carried by `model`.
    fur::Bounds worldFurBounds(const glm::dmat4& model, const fur::Pose& pose) const;
    void reportError(const QString& message);
    // Camera follow's step before a frame: the target moved with the fur.
    void followClip();
    // The bare parts and the hidden ones, sorted: what shows no fur.
    std::vector<std::uint32_t> partsWithoutShownFur() const;
    // The furred parts' bounds as shown, in `pose`, in the mesh's own
    // space; measured again only for another mesh, pose or choice of parts.
    const fur::Bounds& shownFurredBounds(const fur::Pose& pose);
    // The gizmos for the frame just drawn with `params` (none while hidden).
    void updateGizmos(const fur::FrameParams& params);

    std::optional<fur::Renderer> m_renderer;
    std::optional<fur::Renderer> m_thumbnailRenderer;
    std::optional<fur::OffscreenFramebuffer> m_msaa; // while multisampling
    std::optional<bool> m_multisampling;             // empty: measure at the first frame
    bool m_floatBlending = false;
    QString m_description;
    int m_maxTextureSize = 16384;

    // What the renderer has to take on the next paint.
    fur::Preset m_preset;
    fur::MaterialTextures m_textures;
    fur::Mesh m_mesh;
    fur::Bounds m_meshBounds; // cached: computing it walks every vertex
    fur::Rig m_rig;
    std::vector<std::uint32_t> m_bareParts;
    fur::TextureCache m_baseColourCache;
    std::optional<std::vector<char>> m_baseColoursInUse; // empty: to be loaded
    std::vector<fur::Image> m_baseColours;
    fur::FurScale m_furScale = fur::defaultFurScale(m_mesh);
    double m_furScaleValue = 1.0;
    bool m_meshIsDemoBox = true;
    bool m_presetDirty = true;
    bool m_texturesDirty = true;
    bool m_meshDirty = true;
    bool m_frameOnNextPaint = false;

    CameraMode m_mode = CameraMode::Demo;
    fur::OrbitCamera m_orbit;
    QColor m_background{77, 77, 77};
    fur::Stage m_stage = fur::defaultStage();

    bool m_animating = true;
    bool m_turntable = true;
    double m_timeBase = 0.0; // seconds shown when the clock last (re)started
    QElapsedTimer m_clock;
    QTimer m_tickTimer;

    int m_clip = -1;
    bool m_clipPlaying = false;
    bool m_clipLoop = true;
    bool m_cameraFollow = false;
    std::optional<glm::dvec3> m_followAnchor; // the centre the target last moved with (mesh space)
    fur::Pose m_followPose;                   // ... measured in this pose
    double m_clipSpeed = 1.0;
    double m_clipBase = 0.0; // clip seconds when its clock last (re)started
    QElapsedTimer m_clipClock;

    Qt::MouseButton m_dragButton = Qt::NoButton;
    bool m_turningEnvironment = false; // a Shift + right drag turns the environment, not the key light
    QPoint m_lastMouse;
    bool m_paintMode = false;
    bool m_painting = false; // a stroke's button is down
    QPolygonF m_brushOutline;
    QPolygonF m_brushFalloff;
    MapInset m_mapInset = MapInset::None;
    QImage m_mapInsetPicture;
    bool m_shadowMapShown = false;
    QImage m_shadowMapPicture;
    int m_shadowMapLight = -1;
    void updateShadowMapPicture(); // after a frame: read its map back
    void updateMapInset();         // the picture made again from the maps as shown
    std::vector<QLineF> m_directionStrokes;
    long long m_texturesRevision = 0;
    QWidget* m_outlineOverlay = nullptr;
    int m_selectedPart = -1;
    bool m_isolating = false;
    bool m_lightGizmosShown = true;
    int m_selectedLight = 0;
    int m_draggedLight = -1; // a gizmo's drag: its light
    bool m_dragFront = true; // ... on the sphere's near side
    std::vector<LightGizmo> m_gizmos;
    GizmoFrame m_gizmoFrame;
    // shownFurredBounds' last measure, kept for the gizmos and camera follow.
    struct ShownFurBounds {
        int revision = -1;
        fur::Pose pose;
        std::vector<std::uint32_t> without;
        fur::Bounds furred; // the mesh's own space
    };
    std::optional<ShownFurBounds> m_shownFurBounds;
    QPointF m_pressPoint; // where a left press that may be a click went down
    int m_meshRevision = 0;
    struct PaintedRegion {
        fur::Renderer::PaintableMap which;
        QRect region;
    };
    std::vector<PaintedRegion> m_paintedRegions; // to write in place at the next paint

    fur::FrameStats m_stats;
    double m_frameMs = 0.0;
    double m_fullFrameMs = 0.0; // the last frame drawn at full resolution
    double m_interactiveFrameMs = kInteractiveFrameMs;
    bool m_interacting = false;
    bool m_previewShown = false;
    bool m_fullFrameAddedShells = false;
    QTimer m_refineTimer;
    std::optional<fur::OffscreenFramebuffer> m_preview;
    long long m_frames = 0;
};

} // namespace furstudio
