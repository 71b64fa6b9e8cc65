#include "brush_bar.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSettings>
#include <QSignalBlocker>
#include <algorithm>

namespace furstudio {

namespace {

QDoubleSpinBox* spinBox(QWidget* parent, const QString& name, double min, double max, double step,
                        const QString& suffix, const QString& tip)
{
    auto* box = new QDoubleSpinBox(parent);
    box->setObjectName(name);
    box->setRange(min, max);
    box->setSingleStep(step);
    box->setDecimals(1);
    box->setSuffix(suffix);
    box->setToolTip(tip);
    box->setKeyboardTracking(false);
    return box;
}

} // namespace

BrushBar::BrushBar(QWidget* parent) : QWidget(parent)
{
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(4, 0, 4, 0);
    m_mode = new QComboBox(this);
    m_mode->setObjectName("brush.mode");
    for (const BrushTool::Mode mode : BrushTool::kModes)
        m_mode->addItem(BrushTool::nameOf(mode), int(mode));
    m_mode->setToolTip(tr("Comb along the drag (the direction map), smooth it, or lengthen, shorten, cut "
                          "and smooth the fur's length (the length map)"));
    // Pixels, or percentages on screen and fractions in the settings.
    m_radius = spinBox(this, "brush.radius", 0.1, 100.0, 1.0, tr(" %"),
                       tr("The brush's radius: pixels on screen, or a share of the mesh's size (F and drag "
                          "sets it in the viewport)"));
    m_unit = new QComboBox(this);
    m_unit->setObjectName("brush.radiusUnit");
    m_unit->addItem(tr("px"), int(BrushTool::RadiusUnit::Screen));
    m_unit->addItem(tr("% of mesh"), int(BrushTool::RadiusUnit::Mesh));
    m_unit->setToolTip(tr("Pixels: the brush stays one size on screen as the view zooms. Per cent: a share "
                          "of the mesh's size, one size on the mesh"));
    m_strength = spinBox(this, "brush.strength", 0.0, 100.0, 5.0, tr(" %"),
                         tr("How far each dab goes towards its target"));
    m_falloff = spinBox(this, "brush.falloff", 0.0, 100.0, 5.0, tr(" %"),
                        tr("0: a hard edge; 100: fading all the way from the centre"));
    m_mirror = new QCheckBox(tr("X mirror"), this);
    m_mirror->setObjectName("brush.mirrorX");
    m_mirror->setToolTip(tr("Paint the mirror image across the mesh's centre plane (x) too"));
    m_direction = new QCheckBox(tr("Show direction"), this);
    m_direction->setObjectName("brush.showDirection");
    m_direction->setToolTip(tr("Draw the combed direction over the surface: a short stroke every few "
                               "pixels along the direction map"));
    m_map = new QComboBox(this);
    m_map->setObjectName("brush.showMap");
    m_map->addItem(tr("No map"), int(MapInset::None));
    m_map->addItem(tr("Direction map"), int(MapInset::Direction));
    m_map->addItem(tr("Length map"), int(MapInset::Length));
    m_map->setToolTip(tr("Show a painted map in the viewport's corner, in the mesh's UV space"));
    layout->addWidget(new QLabel(tr("Brush"), this));
    layout->addWidget(m_mode);
    layout->addWidget(new QLabel(tr("Radius"), this));
    layout->addWidget(m_radius);
    layout->addWidget(m_unit);
    layout->addWidget(new QLabel(tr("Strength"), this));
    layout->addWidget(m_strength);
    layout->addWidget(new QLabel(tr("Falloff"), this));
    layout->addWidget(m_falloff);
    layout->addWidget(m_mirror);
    layout->addWidget(m_direction);
    layout->addWidget(m_map);
    showSettings(savedSettings());
    connect(m_mode, &QComboBox::currentIndexChanged, this, &BrushBar::changed);
    connect(m_unit, &QComboBox::currentIndexChanged, this, [this] {
        showSettings(settings()); // the box shows the other unit's radius, as it was left
        changed();
    });
    for (QDoubleSpinBox* box : {m_radius, m_strength, m_falloff})
        connect(box, &QDoubleSpinBox::valueChanged, this, &BrushBar::changed);
    connect(m_mirror, &QCheckBox::toggled, this, &BrushBar::changed);
    connect(m_direction, &QCheckBox::toggled, this, &BrushBar::changed);
    connect(m_map, &QComboBox::currentIndexChanged, this, &BrushBar::changed);
}

BrushTool::Settings BrushBar::settings() const
{
    BrushTool::Settings s = m_shown;
    s.mode = BrushTool::Mode(m_mode->currentData().toInt());
    if (m_shown.unit == BrushTool::RadiusUnit::Screen)
        s.radiusPixels = m_radius->value();
    else
        s.radius = m_radius->value() / 100.0;
    s.unit = BrushTool::RadiusUnit(m_unit->currentData().toInt());
    s.strength = m_strength->value() / 100.0;
    s.falloff = m_falloff->value() / 100.0;
    s.mirrorX = m_mirror->isChecked();
    s.showDirection = m_direction->isChecked();
    s.showMap = MapInset(m_map->currentData().toInt());
    return s;
}

void BrushBar::showSettings(const BrushTool::Settings& s)
{
    const QSignalBlocker blocks[] = {QSignalBlocker(m_mode),     QSignalBlocker(m_radius),
                                     QSignalBlocker(m_strength), QSignalBlocker(m_falloff),
                                     QSignalBlocker(m_mirror),   QSignalBlocker(m_direction),
                                     QSignalBlocker(m_unit),     QSignalBlocker(m_map)};
    m_mode->setCurrentIndex(std::max(m_mode->findData(int(s.mode)), 0));
    m_unit->setCurrentIndex(std::max(m_unit->findData(int(s.unit)), 0));
    const bool screen = s.unit == BrushTool::RadiusUnit::Screen;
    m_radius->setDecimals(screen ? 0 : 1);
    m_radius->setRange(screen ? 1.0 : 0.1, screen ? 2000.0 : 100.0);
    m_radius->setSuffix(screen ? tr(" px") : tr(" %"));
    m_radius->setValue(screen ? s.radiusPixels : s.radius * 100.0);
    m_shown = s;
    m_strength->setValue(s.strength * 100.0);
    m_falloff->setValue(s.falloff * 100.0);
    m_mirror->setChecked(s.mirrorX);
    m_direction->setChecked(s.showDirection);
    m_map->setCurrentIndex(std::max(m_map->findData(int(s.showMap)), 0));
}

void BrushBar::changed()
{
    const BrushTool::Settings s = settings();
    saveSettings(s);
    emit settingsChanged(s);
}

BrushTool::Settings BrushBar::savedSettings()
{
    const QSettings settings;
    BrushTool::Settings s;
    s.mode = BrushTool::Mode(settings.value("brush/mode", int(s.mode)).toInt());
    if (std::find(std::begin(BrushTool::kModes), std::end(BrushTool::kModes), s.mode) ==
        std::end(BrushTool::kModes))
        s.mode = BrushTool::Mode::Comb;
    // A radius saved before there were units was a share of the mesh.
    const int legacyUnit = int(settings.contains("brush/radius") ? BrushTool::RadiusUnit::Mesh : s.unit);
    s.unit = settings.value("brush/radiusUnit", legacyUnit).toInt() == int(BrushTool::RadiusUnit::Mesh)
                 ? BrushTool::RadiusUnit::Mesh
                 : BrushTool::RadiusUnit::Screen;
    s.radiusPixels = settings.value("brush/radiusPixels", s.radiusPixels).toDouble();
    s.radius = settings.value("brush/radius", s.radius).toDouble();
    s.strength = settings.value("brush/strength", s.strength).toDouble();
    s.falloff = settings.value("brush/falloff", s.falloff).toDouble();
    s.mirrorX = settings.value("brush/mirrorX", s.mirrorX).toBool();
    s.showDirection = settings.value("brush/showDirection", s.showDirection).toBool();
    const int map = settings.value("brush/showMap", int(s.showMap)).toInt();
    s.showMap = map == int(MapInset::Direction) ? MapInset::Direction
                : map == int(MapInset::Length)  ? MapInset::Length
                                                : MapInset::None;
    return s;
}

void BrushBar::saveSettings(const BrushTool::Settings& s)
{
    QSettings settings;
    settings.setValue("brush/mode", int(s.mode));
    settings.setValue("brush/radiusUnit", int(s.unit));
    settings.setValue("brush/radiusPixels", s.radiusPixels);
    settings.setValue("brush/radius", s.radius);
    settings.setValue("brush/strength", s.strength);
    settings.setValue("brush/falloff", s.falloff);
    settings.setValue("brush/mirrorX", s.mirrorX);
    settings.setValue("brush/showDirection", s.showDirection);
    settings.setValue("brush/showMap", int(s.showMap));
}

} // namespace furstudio
