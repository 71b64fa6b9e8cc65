#pragma once
// The brush's tool bar: paint mode on or off, what the brush does, its
// radius (a share of the mesh's size), strength and falloff, and the X
// mirror, and the direction overlay. Tool settings, not the document's: remembered between runs,
// never saved into a preset, so they have no undo.
#include "brush_tool.hpp"

#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;

namespace furstudio {

class BrushBar : public QWidget {
    Q_OBJECT
public:
    explicit BrushBar(QWidget* parent = nullptr);

    BrushTool::Settings settings() const;
    // Shows `settings` without reporting a change.
    void showSettings(const BrushTool::Settings& settings);

    QComboBox* modeBox() const { return m_mode; }
    QDoubleSpinBox* radiusBox() const { return m_radius; }
    QDoubleSpinBox* strengthBox() const { return m_strength; }
    QDoubleSpinBox* falloffBox() const { return m_falloff; }
    QCheckBox* mirrorBox() const { return m_mirror; }
    QCheckBox* directionBox() const { return m_direction; }

    // The settings as remembered (QSettings "brush/..."), and remembering them.
    static BrushTool::Settings savedSettings();
    static void saveSettings(const BrushTool::Settings& settings);

signals:
    void settingsChanged(const BrushTool::Settings& settings);

private:
    void changed();

    QComboBox* m_mode = nullptr;
    QDoubleSpinBox* m_radius = nullptr;
    QDoubleSpinBox* m_strength = nullptr;
    QDoubleSpinBox* m_falloff = nullptr;
    QCheckBox* m_mirror = nullptr;
    QCheckBox* m_direction = nullptr;
};

} // namespace furstudio
