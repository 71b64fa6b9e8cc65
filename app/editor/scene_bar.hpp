#pragma once
// The preview scene's tool bar under the viewport: the animation timeline
// (clip, play/pause, scrub, speed, loop, camera follow) for an animated glTF mesh, and the
// fur scale (fit, real size or a value: mesh units per preset unit). Both
// belong to the preview, never to the preset: the fur scale is remembered
// per mesh in the settings.
#include "viewport.hpp"

#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSlider;
class QToolButton;

namespace furstudio {

class SceneBar : public QWidget {
    Q_OBJECT
public:
    explicit SceneBar(Viewport& viewport, QWidget* parent = nullptr);

    // A new mesh in the viewport: its clips listed (none for a static one),
    // the fur scale remembered for `source` (or the mesh's default) applied.
    void showMesh(const QString& source);

    // Chooses clip `clip` (-1: the rest pose), paused at `seconds`.
    void showClip(int clip, double seconds);
    // The preview's fur scale set (a scene file's), shown and remembered for the mesh.
    void setFurScale(const fur::FurScale& scale);

    QComboBox* clipChooser() const { return m_clip; }
    QToolButton* playButton() const { return m_play; }
    QSlider* scrubber() const { return m_scrub; }
    QDoubleSpinBox* speedBox() const { return m_speed; }
    QCheckBox* loopBox() const { return m_loop; }
    QCheckBox* followBox() const { return m_follow; }
    QComboBox* furScaleMode() const { return m_scaleMode; }
    QDoubleSpinBox* furScaleValue() const { return m_scaleValue; }

    static constexpr int kScrubSteps = 1000;
    // The settings key of a per-mesh preview setting ("furScale",
    // "bareParts") for the mesh `meshSource` (a shape name or a file path).
    static QString settingsKey(const QString& setting, QString meshSource);

private:
    void clipChosen(int index);
    void showClipTime(double seconds);
    void scaleEdited();
    void showScale();
    double duration() const;

    Viewport& m_viewport;
    QString m_source;
    QComboBox* m_clip = nullptr;
    QToolButton* m_play = nullptr;
    QSlider* m_scrub = nullptr;
    QLabel* m_time = nullptr;
    QDoubleSpinBox* m_speed = nullptr;
    QCheckBox* m_loop = nullptr;
    QCheckBox* m_follow = nullptr;
    QComboBox* m_scaleMode = nullptr;
    QDoubleSpinBox* m_scaleValue = nullptr;
};

} // namespace furstudio
