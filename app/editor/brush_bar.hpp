#pragma once
// The brush's tool bar: paint mode on or off, what the brush does, its
// radius (screen pixels or a share of the mesh's size), strength and falloff, and the X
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
    QComboBox* radiusUnitBox() const { return m_unit; }
    QDoubleSpinBox* strengthBox() const { return m_strength; }
    QDoubleSpinBox* falloffBox() const { return m_falloff; }
    QCheckBox* mirrorBox() const { return m_mirror; }
    QCheckBox* directionBox() const { return m_direction; }
    QComboBox* mapBox() const { return m_map; }

    // The settings as remembered (QSettings "brush/..."), and remembering them.
    static BrushTool::Settings savedSettings();
    static void saveSettings(const BrushTool::Settings& settings);

signals:
    void settingsChanged(const BrushTool::Settings& settings);

private:
    void changed();

    QComboBox* m_mode = nullptr;
    QDoubleSpinBox* m_radius = nullptr;
    QComboBox* m_unit = nullptr;
    // The settings last shown: the radius of the unit not shown is kept,
    // and the box's value belongs to this one's unit.
    BrushTool::Settings m_shown;
    QDoubleSpinBox* m_strength = nullptr;
    QDoubleSpinBox* m_falloff = nullptr;
    QCheckBox* m_mirror = nullptr;
    QCheckBox* m_direction = nullptr;
    QComboBox* m_map = nullptr;
};

} // namespace furstudio
