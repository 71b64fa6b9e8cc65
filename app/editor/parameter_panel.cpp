#include "parameter_panel.hpp"

#include "number_control.hpp"
#include "qimage_conversion.hpp"
#include "ramp_editor.hpp"
#include "texture_slot_editor.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLineEdit>
#include <QSignalBlocker>
#include <QVBoxLayout>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace furstudio {

namespace {

NumberSpec spec(fur::Range range, double sliderMin, double sliderMax, int decimals, bool logarithmic = false,
                QString suffix = {})
{
    return {range.min, range.max, sliderMin, sliderMax, decimals, logarithmic, std::move(suffix)};
}

constexpr fur::Range kLayerRange{double(fur::limits::kMinLayers), double(fur::limits::kMaxLayers)};

// Wind direction as the user thinks of it: an azimuth about +Z and an
// elevation above the XY plane, in degrees.
double azimuthDegrees(const glm::dvec3& d)
{
    return glm::degrees(std::atan2(d.y, d.x));
}
double elevationDegrees(const glm::dvec3& d)
{
    const double len = glm::length(d);
    return len > 0.0 ? glm::degrees(std::asin(std::clamp(d.z / len, -1.0, 1.0))) : 0.0;
}
glm::dvec3 directionFrom(double azimuth, double elevation)
{
    const double a = glm::radians(azimuth), e = glm::radians(elevation);
    glm::dvec3 d(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
    // Exact zeros where the angles say so, so files stay readable (1, 0, 0).
    for (int i = 0; i < 3; ++i)
        if (std::abs(d[i]) < 1e-12)
            d[i] = 0.0;
    return d;
}

} // namespace

ParameterPanel::ParameterPanel(Prompter& prompter, QWidget* parent)
    : QScrollArea(parent), m_prompter(prompter), m_layout(nullptr)
{
    auto* content = new QWidget(this);
    m_layout = new QVBoxLayout(content);
    setWidget(content);
    setWidgetResizable(true);
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setMinimumWidth(340);

    // Preset
    QFormLayout* presetForm = addGroup(tr("Preset"));
    m_name = new QLineEdit(this);
    presetForm->addRow(tr("Name"), m_name);
    connect(m_name, &QLineEdit::editingFinished, this, [this] {
        fur::Preset p = m_preset;
        p.name = m_name->text().toStdString();
        if (p.name != m_preset.name)
            emit presetEdited(p, tr("Name"), QStringLiteral("name"), false);
    });
    m_refreshers.push_back([this](const fur::Preset& p) {
        const QSignalBlocker block(m_name);
        m_name->setText(QString::fromStdString(p.name));
    });

    // Shells
    QFormLayout* shells = addGroup(tr("Shells"));
    addNumber(
        shells, "shells.layers", tr("Layers"), spec(kLayerRange, 1, 128, 0),
        [](const fur::Preset& p) { return p.shells.layers; },
        [](fur::Preset& p, double v) { p.shells.layers = int(std::lround(v)); });
    addNumber(
        shells, "shells.thickness", tr("Thickness"), spec(fur::limits::kThickness, 0.01, 2.0, 6, true),
        [](const fur::Preset& p) { return p.shells.thickness; },
        [](fur::Preset& p, double v) { p.shells.thickness = v; });
    addCheck(
        shells, "shells.opacityCorrection", tr("Opacity correction"),
        [](const fur::Preset& p) { return p.shells.opacityCorrection; },
        [](fur::Preset& p, bool v) { p.shells.opacityCorrection = v; });

    // Colour
    QFormLayout* colour = addGroup(tr("Colour"));
    m_ramp = new RampEditor(m_prompter, this);
    colour->addRow(m_ramp);
    connect(m_ramp, &RampEditor::rampEdited, this, [this](const fur::ColourRamp& ramp, bool continuing) {
        fur::Preset p = m_preset;
        p.ramp = ramp;
        emit presetEdited(p, tr("Colour ramp"), QStringLiteral("ramp"), continuing);
    });
    m_refreshers.push_back([this](const fur::Preset& p) { m_ramp->setRamp(p.ramp); });

    // Textures
    QFormLayout* textures = addGroup(tr("Textures"));
    addSlot(textures, "textures.diffuse", tr("Diffuse"), fur::TextureUse::Diffuse,
            &fur::TextureSettings::diffuse);
    addSlot(textures, "textures.alpha", tr("Alpha"), fur::TextureUse::Mask, &fur::TextureSettings::alpha);
    addSlot(textures, "textures.length", tr("Length"), fur::TextureUse::Mask, &fur::TextureSettings::length);
    addNumber(
        textures, "textures.uvScale.u", tr("UV tiling U"), spec(fur::limits::kUvScale, 0.1, 16.0, 3, true),
        [](const fur::Preset& p) { return p.textures.uvScale.x; },
        [](fur::Preset& p, double v) { p.textures.uvScale.x = v; });
    addNumber(
        textures, "textures.uvScale.v", tr("UV tiling V"), spec(fur::limits::kUvScale, 0.1, 16.0, 3, true),
        [](const fur::Preset& p) { return p.textures.uvScale.y; },
        [](fur::Preset& p, double v) { p.textures.uvScale.y = v; });
    addNumber(
        textures, "textures.uvOffset.u", tr("UV offset U"), spec(fur::limits::kUvOffset, -1.0, 1.0, 3),
        [](const fur::Preset& p) { return p.textures.uvOffset.x; },
        [](fur::Preset& p, double v) { p.textures.uvOffset.x = v; });
    addNumber(
        textures, "textures.uvOffset.v", tr("UV offset V"), spec(fur::limits::kUvOffset, -1.0, 1.0, 3),
        [](const fur::Preset& p) { return p.textures.uvOffset.y; },
        [](fur::Preset& p, double v) { p.textures.uvOffset.y = v; });
    addCheck(
        textures, "textures.mipmaps", tr("Mipmaps"), [](const fur::Preset& p) { return p.textures.mipmaps; },
        [](fur::Preset& p, bool v) { p.textures.mipmaps = v; });

    // Wind
    QFormLayout* wind = addGroup(tr("Wind"));
    m_animate = new QCheckBox(tr("Animate"), this);
    m_animate->setChecked(true);
    m_animate->setToolTip(tr("Runs the clock for the wind and the turntable (not saved in the preset)"));
    wind->addRow(m_animate);
    connect(m_animate, &QCheckBox::toggled, this, &ParameterPanel::animationToggled);
    addNumber(
        wind, "wind.waveScale", tr("Wave scale"), spec(fur::limits::kWaveScale, 0.0, 3.0, 3),
        [](const fur::Preset& p) { return p.wind.waveScale; },
        [](fur::Preset& p, double v) { p.wind.waveScale = v; });
    addNumber(
        wind, "wind.stiffness", tr("Stiffness"), spec(fur::limits::kStiffness, 0.0, 8.0, 3),
        [](const fur::Preset& p) { return p.wind.stiffness; },
        [](fur::Preset& p, double v) { p.wind.stiffness = v; });
    addNumber(
        wind, "wind.wavePeriod", tr("Wave period"), spec(fur::limits::kPeriod, 0.1, 30.0, 3, true, " s"),
        [](const fur::Preset& p) { return p.wind.wavePeriod; },
        [](fur::Preset& p, double v) { p.wind.wavePeriod = v; });
    addNumber(
        wind, "wind.gustPeriod", tr("Gust period"), spec(fur::limits::kPeriod, 0.1, 60.0, 3, true, " s"),
        [](const fur::Preset& p) { return p.wind.gustPeriod; },
        [](fur::Preset& p, double v) { p.wind.gustPeriod = v; });
    addNumber(
        wind, "wind.gustDepth", tr("Gust depth"), spec(fur::limits::kGustDepth, 0.0, 1.0, 3),
        [](const fur::Preset& p) { return p.wind.gustDepth; },
        [](fur::Preset& p, double v) { p.wind.gustDepth = v; });
    addNumber(
        wind, "wind.azimuth", tr("Direction"), spec({-180.0, 180.0}, -180.0, 180.0, 1, false, "°"),
        [](const fur::Preset& p) { return azimuthDegrees(p.wind.direction); },
        [](fur::Preset& p, double v) {
            p.wind.direction = directionFrom(v, elevationDegrees(p.wind.direction));
        });
    addNumber(
        wind, "wind.elevation", tr("Elevation"), spec({-90.0, 90.0}, -90.0, 90.0, 1, false, "°"),
        [](const fur::Preset& p) { return elevationDegrees(p.wind.direction); },
        [](fur::Preset& p, double v) {
            p.wind.direction = directionFrom(azimuthDegrees(p.wind.direction), v);
        });
    addNumber(
        wind, "wind.strength", tr("Strength"), spec(fur::limits::kWindStrength, 0.0, 20.0, 3),
        [](const fur::Preset& p) { return p.wind.strength; },
        [](fur::Preset& p, double v) { p.wind.strength = v; });
    addNumber(
        wind, "wind.speed", tr("Animation speed"), spec(fur::limits::kSpeed, 0.0, 4.0, 3, false, "×"),
        [](const fur::Preset& p) { return p.wind.speed; },
        [](fur::Preset& p, double v) { p.wind.speed = v; });

    // Length
    QFormLayout* length = addGroup(tr("Length"));
    auto* source = new QComboBox(this);
    source->addItem(tr("Uniform"), int(fur::LengthSource::None));
    source->addItem(tr("Mesh vertices"), int(fur::LengthSource::Vertex));
    source->addItem(tr("Length texture"), int(fur::LengthSource::Texture));
    source->setToolTip(tr("Where the per-area fur length comes from"));
    length->addRow(tr("Source"), source);
    m_combos["length.source"] = source;
    connect(source, &QComboBox::activated, this, [this, source] {
        fur::Preset p = m_preset;
        p.length.source = fur::LengthSource(source->currentData().toInt());
        emit presetEdited(p, tr("Length source"), QStringLiteral("length.source"), false);
    });
    m_refreshers.push_back([source](const fur::Preset& p) {
        const QSignalBlocker block(source);
        source->setCurrentIndex(source->findData(int(p.length.source)));
    });
    addNumber(
        length, "length.scale", tr("Length scale"), spec(fur::limits::kLengthScale, 0.0, 3.0, 3),
        [](const fur::Preset& p) { return p.length.scale; },
        [](fur::Preset& p, double v) { p.length.scale = v; });

    // Quality
    QFormLayout* quality = addGroup(tr("Quality"));
    addCheck(
        quality, "lod.enabled", tr("Adaptive shell count"),
        [](const fur::Preset& p) { return p.lod.enabled; },
        [](fur::Preset& p, bool v) { p.lod.enabled = v; });
    addNumber(
        quality, "lod.minShells", tr("Minimum shells"), spec(kLayerRange, 1, 64, 0),
        [](const fur::Preset& p) { return p.lod.minShells; },
        [](fur::Preset& p, double v) { p.lod.minShells = int(std::lround(v)); });
    addNumber(
        quality, "lod.shellsPerPixel", tr("Shells per pixel"),
        spec(fur::limits::kShellsPerPixel, 0.1, 16.0, 3, true),
        [](const fur::Preset& p) { return p.lod.shellsPerPixel; },
        [](fur::Preset& p, double v) { p.lod.shellsPerPixel = v; });
    m_layout->addStretch();
}

QFormLayout* ParameterPanel::addGroup(const QString& title)
{
    auto* box = new QGroupBox(title, widget());
    auto* form = new QFormLayout(box);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    m_layout->addWidget(box);
    return form;
}

void ParameterPanel::addNumber(QFormLayout* form, const QString& key, const QString& label,
                               const NumberSpec& s, Getter get, Setter set)
{
    auto* control = new NumberControl(s, this);
    form->addRow(label, control);
    m_numbers[key] = control;
    connect(control, &NumberControl::edited, this, [this, key, label, set](double v, bool continuing) {
        fur::Preset p = m_preset;
        set(p, v);
        emit presetEdited(p, label, key, continuing);
    });
    m_refreshers.push_back([control, get](const fur::Preset& p) { control->setValue(get(p)); });
}

void ParameterPanel::addCheck(QFormLayout* form, const QString& key, const QString& label,
                              std::function<bool(const fur::Preset&)> get,
                              std::function<void(fur::Preset&, bool)> set)
{
    auto* box = new QCheckBox(label, this);
    form->addRow(box);
    m_checks[key] = box;
    connect(box, &QCheckBox::toggled, this, [this, key, label, set](bool on) {
        fur::Preset p = m_preset;
        set(p, on);
        emit presetEdited(p, label, key, false);
    });
    m_refreshers.push_back([box, get](const fur::Preset& p) {
        const QSignalBlocker block(box);
        box->setChecked(get(p));
    });
}

void ParameterPanel::addSlot(QFormLayout* form, const QString& key, const QString& label, fur::TextureUse use,
                             fur::TextureSlot fur::TextureSettings::*member)
{
    auto* editor = new TextureSlotEditor(label, use, m_prompter, this);
    auto* box = new QGroupBox(label, this);
    auto* layout = new QVBoxLayout(box);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(editor);
    form->addRow(box);
    m_slots[key] = editor;
    m_slotMembers[key] = member;
    connect(editor, &TextureSlotEditor::slotEdited, this,
            [this, key, label, member](const fur::TextureSlot& slot, bool continuing) {
                fur::Preset p = m_preset;
                p.textures.*member = slot;
                emit presetEdited(p, tr("%1 texture").arg(label), key, continuing);
            });
    m_refreshers.push_back([this, editor, key, member](const fur::Preset& p) {
        editor->setSlot(p.textures.*member, m_thumbnails[key], m_presetPath);
    });
}

void ParameterPanel::showPreset(const fur::Preset& preset, const QString& presetPath)
{
    m_preset = preset;
    m_presetPath = presetPath;
    for (const auto& refresh : m_refreshers)
        refresh(preset);
}

void ParameterPanel::showTextures(const fur::MaterialTextures& textures)
{
    // Scaled once here, not at every edit that refreshes the slot editors.
    const auto thumbnail = [](const fur::Image& image) {
        const QImage full = toQImage(image);
        return full.isNull()
                   ? full
                   : full.scaled(TextureSlotEditor::kThumbnailSize, TextureSlotEditor::kThumbnailSize,
                                 Qt::KeepAspectRatio, Qt::SmoothTransformation);
    };
    m_thumbnails["textures.diffuse"] = thumbnail(textures.diffuse);
    m_thumbnails["textures.alpha"] = thumbnail(textures.alpha);
    m_thumbnails["textures.length"] = thumbnail(textures.length);
    for (const auto& [key, editor] : m_slots)
        editor->setSlot(m_preset.textures.*m_slotMembers[key], m_thumbnails[key], m_presetPath);
}

void ParameterPanel::setAnimating(bool on)
{
    const QSignalBlocker block(m_animate);
    m_animate->setChecked(on);
}

NumberControl* ParameterPanel::number(const QString& key) const
{
    const auto it = m_numbers.find(key);
    return it == m_numbers.end() ? nullptr : it->second;
}

QCheckBox* ParameterPanel::checkBox(const QString& key) const
{
    const auto it = m_checks.find(key);
    return it == m_checks.end() ? nullptr : it->second;
}

QComboBox* ParameterPanel::comboBox(const QString& key) const
{
    const auto it = m_combos.find(key);
    return it == m_combos.end() ? nullptr : it->second;
}

TextureSlotEditor* ParameterPanel::slotEditor(const QString& key) const
{
    const auto it = m_slots.find(key);
    return it == m_slots.end() ? nullptr : it->second;
}

QStringList ParameterPanel::numberKeys() const
{
    QStringList keys;
    for (const auto& [key, control] : m_numbers)
        keys << key;
    return keys;
}

} // namespace furstudio
