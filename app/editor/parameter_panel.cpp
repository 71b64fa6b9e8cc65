#include "parameter_panel.hpp"

#include "colour_button.hpp"
#include "number_control.hpp"
#include "qimage_conversion.hpp"
#include "ramp_editor.hpp"
#include "texture_slot_editor.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLineEdit>
#include <QSettings>
#include <QSignalBlocker>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <fur/image/image.hpp>
#include <fur/mesh/shapes.hpp>
#include <fur/mesh/uv_islands.hpp>
#include <fur/preset/preset_fields.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace furstudio {

namespace {

// The folded groups' titles (ParameterPanel::setGroupCollapsed).
const QString kCollapsedKey = QStringLiteral("parameters/collapsed");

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

    // The groups in the order the panel shows them; every preset field's row
    // goes to its own group in the table's order (fur/preset/preset_fields.hpp).
    static constexpr std::string_view kGroups[] = {"Preset", "Shells",  "Colour",   "Textures",
                                                   "Wind",   "Motion",  "Grooming", "Strand shape",
                                                   "Length", "Shading", "Quality"};
    m_filter = new QLineEdit(content);
    m_filter->setObjectName("parameterFilter");
    m_filter->setPlaceholderText(tr("Filter parameters"));
    m_filter->setClearButtonEnabled(true);
    m_layout->addWidget(m_filter);
    connect(m_filter, &QLineEdit::textChanged, this, [this] { applyFolding(); });
    std::map<std::string_view, QFormLayout*> forms;
    for (std::string_view group : kGroups)
        forms[group] = addGroup(text(group));

    // Not the preset's: the clock for the wind and the turntable.
    m_animate = new QCheckBox(tr("Animate"), this);
    m_animate->setChecked(true);
    m_animate->setToolTip(tr("Runs the clock for the wind and the turntable (not saved in the preset)"));
    forms.at("Wind")->addRow(m_animate);
    connect(m_animate, &QCheckBox::toggled, this, &ParameterPanel::animationToggled);

    for (const fur::PresetField& field : fur::presetFields()) {
        const auto form = forms.find(field.editor.group);
        Q_ASSERT_X(form != forms.end(), "ParameterPanel", "a preset field's group the panel does not show");
        switch (field.editor.row) {
        case fur::EditorRow::None:
            break;
        case fur::EditorRow::Custom:
            addCustomRow(form->second, field);
            break;
        case fur::EditorRow::Generated:
            addFieldRow(form->second, field);
            break;
        }
    }
    addShadingEnabling();
    m_layout->addStretch();
    const QStringList collapsed = QSettings().value(kCollapsedKey).toStringList();
    for (Group& g : m_groups)
        g.header->setChecked(!collapsed.contains(g.name));
    applyFolding();
}

QString ParameterPanel::text(std::string_view s)
{
    return QString::fromUtf8(s.data(), qsizetype(s.size()));
}

// A field's meaning as a tooltip: the docs' Markdown without its backticks.
static QString toolTipOf(const fur::PresetField& field)
{
    return ParameterPanel::text(field.meaning).remove(QLatin1Char('`'));
}

void ParameterPanel::addFieldRow(QFormLayout* form, const fur::PresetField& field)
{
    const QString key = text(field.editor.key);
    const QString label = text(field.editor.label);
    const QString toolTip = toolTipOf(field);
    const fur::EditorControl& e = field.editor;
    const auto get = field.get;
    const auto set = field.set;
    switch (field.type) {
    case fur::FieldType::Text:
        m_name = new QLineEdit(this);
        m_name->setToolTip(toolTip);
        form->addRow(label, m_name);
        connect(m_name, &QLineEdit::editingFinished, this, [this, label, key] {
            fur::Preset p = m_preset;
            p.name = m_name->text().toStdString();
            if (p.name != m_preset.name)
                emit presetEdited(p, label, key, false);
        });
        m_refreshers.push_back([this](const fur::Preset& p) {
            const QSignalBlocker block(m_name);
            m_name->setText(QString::fromStdString(p.name));
        });
        return;
    case fur::FieldType::Bool:
        addCheck(
            form, key, label, [get](const fur::Preset& p) { return get(p, 0) != 0.0; },
            [set](fur::Preset& p, bool v) { set(p, 0, v ? 1.0 : 0.0); });
        m_checks.at(key)->setToolTip(toolTip);
        return;
    case fur::FieldType::Integer:
    case fur::FieldType::Number:
        addNumber(
            form, key, label,
            {field.range.min, field.range.max, e.sliderMin, e.sliderMax, e.decimals, e.logarithmic,
             text(e.suffix)},
            [get](const fur::Preset& p) { return get(p, 0); },
            [set](fur::Preset& p, double v) { set(p, 0, v); });
        m_numbers.at(key)->setToolTip(toolTip);
        return;
    case fur::FieldType::Choice: {
        std::vector<std::pair<QString, int>> items;
        for (std::size_t i = 0; i < e.choiceLabels.size(); ++i)
            items.emplace_back(text(e.choiceLabels[i]), int(i));
        addChoice(
            form, key, label, toolTip, items, [get](const fur::Preset& p) { return int(get(p, 0)); },
            [set](fur::Preset& p, int v) { set(p, 0, double(v)); });
        return;
    }
    case fur::FieldType::Vector: {
        static constexpr const char* kNames[2][3] = {{"u", "v", ""}, {"x", "y", "z"}};
        for (int c = 0; c < field.components; ++c) {
            const QString component = QString::fromLatin1(kNames[field.components == 2 ? 0 : 1][c]);
            const QString componentKey = key + QLatin1Char('.') + component;
            addNumber(
                form, componentKey, label.arg(component.toUpper()),
                {field.range.min, field.range.max, e.sliderMin, e.sliderMax, e.decimals, e.logarithmic,
                 text(e.suffix)},
                [get, c](const fur::Preset& p) { return get(p, c); },
                [set, c](fur::Preset& p, double v) { set(p, c, v); });
            m_numbers.at(componentKey)->setToolTip(toolTip);
        }
        return;
    }
    case fur::FieldType::Colour:
        addColour(
            form, key, label,
            [get](const fur::Preset& p) { return glm::dvec3(get(p, 0), get(p, 1), get(p, 2)); },
            [set](fur::Preset& p, const glm::dvec3& c) {
                for (int i = 0; i < 3; ++i)
                    set(p, i, c[i]);
            });
        m_colours.at(key)->setToolTip(toolTip);
        return;
    case fur::FieldType::Slot:
        addSlot(form, key, label, e.slotUse, field.slot);
        if (field.strandChannelAllowed)
            addStrandMaskView(form);
        return;
    case fur::FieldType::Stops:
        break;
    }
    Q_ASSERT_X(false, "ParameterPanel", "a field type with no generated row");
}

// Which of the strand mask's channels the alpha thumbnail shows (a view,
// not the preset's: no undo step; docs/strand-shape.md).
void ParameterPanel::addStrandMaskView(QFormLayout* form)
{
    m_slots.at(QStringLiteral("textures.alpha"))->offerStrandChannel();
    auto* maskView = new QComboBox(this);
    maskView->setObjectName("textures.alpha.view");
    maskView->addItem(tr("Profile (red)"), 0);
    maskView->addItem(tr("Strand random (green)"), 1);
    maskView->addItem(tr("Strand id (blue)"), 2);
    maskView->setToolTip(tr("The strand mask's channel the thumbnail shows"));
    form->addRow(tr("Alpha shows"), maskView);
    m_combos["textures.alpha.view"] = maskView;
    connect(maskView, &QComboBox::currentIndexChanged, this, [this] { showTextures(m_textures); });
}

// The rows that are not one field's value as stored: the fur length (layers
// x thickness) and the shell counts keep each other's meaning, the wind's
// direction is an azimuth and an elevation, gravity may follow the mesh.
void ParameterPanel::addCustomRow(QFormLayout* form, const fur::PresetField& field)
{
    const std::string_view path = field.path;
    const fur::EditorControl& e = field.editor;
    const QString key = text(e.key);
    const QString label = text(e.label);
    const NumberSpec spec{field.range.min, field.range.max, e.sliderMin,   e.sliderMax,
                          e.decimals,      e.logarithmic,   text(e.suffix)};
    if (path == "/shells/thickness") {
        // The file keeps the demo's two numbers; the user sets the length,
        // and the authored layers keep it.
        addNumber(
            form, key, label, spec, [](const fur::Preset& p) { return p.shells.length(); },
            [](fur::Preset& p, double v) {
                p.shells.thickness =
                    std::clamp(v / p.shells.layers, fur::limits::kThickness.min, fur::limits::kThickness.max);
            });
    } else if (path == "/shells/count") {
        addNumber(
            form, key, label, {1.0, spec.max, spec.sliderMin, spec.sliderMax, 0, false, {}},
            [](const fur::Preset& p) { return p.shells.count > 0 ? p.shells.count : p.shells.layers; },
            [](fur::Preset& p, double v) {
                const int count = int(std::lround(v));
                p.shells.count = count == p.shells.layers ? 0 : count;
            });
        m_drawnShells = new QLabel(this);
        m_drawnShells->setObjectName(QStringLiteral("shells.drawnNow"));
        m_drawnShells->setToolTip(
            tr("The shells the last frame drew: at the value above, or automatic where it "
               "is the authored count (the LOD rule, a close-up's added shells)"));
        form->addRow(tr("Drawn now"), m_drawnShells);
    } else if (path == "/shells/layers") {
        addNumber(
            form, key, label, spec, [](const fur::Preset& p) { return p.shells.layers; },
            [](fur::Preset& p, double v) {
                const double length = p.shells.length();
                p.shells.layers = int(std::lround(v));
                p.shells.thickness = std::clamp(length / p.shells.layers, fur::limits::kThickness.min,
                                                fur::limits::kThickness.max);
                if (p.shells.count == p.shells.layers)
                    p.shells.count = 0;
            });
    } else if (path == "/colour/stops") {
        m_ramp = new RampEditor(m_prompter, this);
        form->addRow(m_ramp);
        connect(m_ramp, &RampEditor::rampEdited, this,
                [this, key](const fur::ColourRamp& ramp, bool continuing) {
                    fur::Preset p = m_preset;
                    p.ramp = ramp;
                    emit presetEdited(p, RampEditor::describeEdit(m_preset.ramp, ramp), key, continuing);
                });
        m_refreshers.push_back([this](const fur::Preset& p) { m_ramp->setRamp(p.ramp); });
        return;
    } else if (path == "/wind/direction") {
        addNumber(
            form, "wind.azimuth", tr("Direction"), {-180.0, 180.0, -180.0, 180.0, 1, false, "°"},
            [](const fur::Preset& p) { return azimuthDegrees(p.wind.direction); },
            [](fur::Preset& p, double v) {
                p.wind.direction = directionFrom(v, elevationDegrees(p.wind.direction));
            });
        addNumber(
            form, "wind.elevation", tr("Elevation"), {-90.0, 90.0, -90.0, 90.0, 1, false, "°"},
            [](const fur::Preset& p) { return elevationDegrees(p.wind.direction); },
            [](fur::Preset& p, double v) {
                p.wind.direction = directionFrom(azimuthDegrees(p.wind.direction), v);
            });
        m_numbers.at("wind.azimuth")->setToolTip(tr("The wind's direction about +Z, degrees"));
        m_numbers.at("wind.elevation")->setToolTip(tr("The wind's direction above the XY plane, degrees"));
        return;
    } else if (path == "/groom/gravityDirection") {
        addCheck(
            form, "groom.meshDown", tr("Gravity along the mesh's down"),
            [](const fur::Preset& p) { return p.groom.gravityDirection == glm::dvec3(0.0); },
            // Off: glTF's down (-Y) to start from, editable below.
            [](fur::Preset& p, bool v) {
                p.groom.gravityDirection = v ? glm::dvec3(0.0) : glm::dvec3(0.0, -1.0, 0.0);
            });
        for (int axis = 0; axis < 3; ++axis)
            addNumber(
                form, key + QLatin1Char('.') + QChar('x' + axis), label.arg(QChar('X' + axis)),
                {-1.0, 1.0, -1.0, 1.0, 3, false, {}},
                [axis](const fur::Preset& p) { return p.groom.gravityDirection[axis]; },
                // All three at 0 is the mesh's down again.
                [axis](fur::Preset& p, double v) { p.groom.gravityDirection[axis] = v; });
        return;
    } else if (path == "/textures/tileSize") {
        // The tiling's three modes: per UV (uvScale, the demo's), by real
        // size at the UVs (docs/meshes.md, "Tiling by real size") or by real
        // size on the axis planes ("Triplanar projection"). Switched to a
        // real size, the tile is what uvScale's U gives on the demo box (its
        // faces' preset units per UV unit), so the look there is kept.
        static const double kDemoBoxFace = fur::findUvIslands(fur::makeRoundedBox()).islands[0].unitsPerUv();
        addChoice(
            form, QStringLiteral("textures.tiling"), tr("Tiling"),
            tr("Per UV: the tiled slots repeat uvScale times per UV unit. By real size: once per tile size "
               "on the surface, each UV island by its own size. Triplanar: once per tile size on the rest "
               "pose's three axis planes, blended by the normal: no UVs, no seams"),
            {{tr("per UV"), 0}, {tr("by real size (cm)"), 1}, {tr("triplanar (cm)"), 2}},
            [](const fur::Preset& p) {
                return p.textures.triplanar() ? 2 : p.textures.tilesBySize() ? 1 : 0;
            },
            [](fur::Preset& p, int mode) {
                p.textures.projection =
                    mode == 2 ? fur::TextureProjection::Triplanar : fur::TextureProjection::Uv;
                if (mode == 0)
                    p.textures.tileSize = 0.0;
                else if (!p.textures.tilesBySize())
                    p.textures.tileSize =
                        std::clamp(kDemoBoxFace / p.textures.uvScale.x, 0.01, fur::limits::kTileSize.max);
            });
        addNumber(
            form, key, label, {0.01, spec.max, spec.sliderMin, spec.sliderMax, 2, true, spec.suffix},
            [](const fur::Preset& p) { return p.textures.tileSize; },
            [](fur::Preset& p, double v) { p.textures.tileSize = std::max(v, 0.01); });
        // One mode's controls at a time: the others' are shown, disabled.
        m_refreshers.push_back([this](const fur::Preset& p) {
            const bool bySize = p.textures.tilesBySize();
            m_numbers.at(QStringLiteral("textures.tileSize"))->setEnabled(bySize);
            m_numbers.at(QStringLiteral("textures.triplanarSharpness"))->setEnabled(p.textures.triplanar());
            for (const char* component : {"textures.uvScale.u", "textures.uvScale.v"})
                m_numbers.at(QLatin1String(component))->setEnabled(!bySize);
        });
    } else {
        Q_ASSERT_X(false, "ParameterPanel", "a custom row the panel does not build");
        return;
    }
    m_numbers.at(key)->setToolTip(toolTipOf(field));
}

// The hair terms mean nothing to an unlit preset: shown, but disabled (the
// shadow density also while self-shadowing is off). The stage that lights
// it is the Lighting dock's (docs/shading.md).
void ParameterPanel::addShadingEnabling()
{
    m_refreshers.push_back([this](const fur::Preset& p) {
        for (const auto& [key, control] : m_numbers)
            if (key.startsWith(QLatin1String("shading.")))
                control->setEnabled(p.shading.lit());
        for (const auto& [key, button] : m_colours)
            if (key.startsWith(QLatin1String("shading.")))
                button->setEnabled(p.shading.lit());
        m_combos.at(QStringLiteral("shading.secondaryMask"))->setEnabled(p.shading.lit());
        // The density is the self-shadowing's: nothing to set while it is off.
        m_numbers.at(QStringLiteral("shading.selfShadowDensity"))->setEnabled(p.shading.selfShadowed());
    });
}

void ParameterPanel::addChoice(QFormLayout* form, const QString& key, const QString& label,
                               const QString& toolTip, const std::vector<std::pair<QString, int>>& items,
                               std::function<int(const fur::Preset&)> get,
                               std::function<void(fur::Preset&, int)> set)
{
    auto* box = new QComboBox(this);
    for (const auto& [text, value] : items)
        box->addItem(text, value);
    box->setToolTip(toolTip);
    form->addRow(label, box);
    m_combos[key] = box;
    connect(box, &QComboBox::activated, this, [this, box, key, label, set] {
        fur::Preset p = m_preset;
        set(p, box->currentData().toInt());
        emit presetEdited(p, label, key, false);
    });
    m_refreshers.push_back([box, get](const fur::Preset& p) {
        const QSignalBlocker block(box);
        box->setCurrentIndex(box->findData(get(p)));
    });
}

void ParameterPanel::addColour(QFormLayout* form, const QString& key, const QString& label,
                               std::function<glm::dvec3(const fur::Preset&)> get,
                               std::function<void(fur::Preset&, const glm::dvec3&)> set)
{
    auto* button = new ColourButton(m_prompter, this);
    form->addRow(label, button);
    m_colours[key] = button;
    connect(button, &ColourButton::colourChosen, this, [this, key, label, set](const glm::dvec3& c) {
        fur::Preset p = m_preset;
        set(p, c);
        emit presetEdited(p, label, key, false);
    });
    m_refreshers.push_back([button, get](const fur::Preset& p) { button->setColour(get(p)); });
}

ColourButton* ParameterPanel::colourButton(const QString& key) const
{
    const auto it = m_colours.find(key);
    return it == m_colours.end() ? nullptr : it->second;
}

QFormLayout* ParameterPanel::addGroup(const QString& title)
{
    // A title that folds the group (checked: open), over a frame with its rows.
    auto* header = new QToolButton(widget());
    header->setObjectName("group." + title);
    header->setText(title);
    header->setCheckable(true);
    header->setChecked(true);
    header->setAutoRaise(true);
    header->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    header->setArrowType(Qt::DownArrow);
    header->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    QFont bold = header->font();
    bold.setBold(true);
    header->setFont(bold);
    auto* box = new QGroupBox(widget());
    auto* form = new QFormLayout(box);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    m_layout->addWidget(header);
    m_layout->addWidget(box);
    m_groups.push_back({title, header, box, form});
    connect(header, &QToolButton::toggled, this, [this] {
        applyFolding();
        QStringList collapsed;
        for (const Group& g : m_groups)
            if (!g.header->isChecked())
                collapsed << g.name;
        QSettings().setValue(kCollapsedKey, collapsed);
    });
    return form;
}

const ParameterPanel::Group* ParameterPanel::findGroup(const QString& name) const
{
    for (const Group& g : m_groups)
        if (g.name == name)
            return &g;
    return nullptr;
}

QStringList ParameterPanel::groupNames() const
{
    QStringList names;
    for (const Group& g : m_groups)
        names << g.name;
    return names;
}

bool ParameterPanel::isGroupCollapsed(const QString& name) const
{
    const Group* g = findGroup(name);
    return g && !g->header->isChecked();
}

void ParameterPanel::setGroupCollapsed(const QString& name, bool collapsed)
{
    if (const Group* g = findGroup(name))
        g->header->setChecked(!collapsed);
}

QToolButton* ParameterPanel::groupHeader(const QString& name) const
{
    const Group* g = findGroup(name);
    return g ? g->header : nullptr;
}

QString ParameterPanel::rowLabel(const QFormLayout* form, int row)
{
    if (const QLayoutItem* label = form->itemAt(row, QFormLayout::LabelRole))
        if (const auto* l = qobject_cast<const QLabel*>(label->widget()))
            return l->text();
    for (QFormLayout::ItemRole role : {QFormLayout::SpanningRole, QFormLayout::FieldRole})
        if (const QLayoutItem* item = form->itemAt(row, role))
            if (item->widget())
                return item->widget()->objectName();
    return {};
}

// Folding and the filter together: a filter shows the matching rows of
// every group and hides the groups without one; no filter, each group as
// its title says.
void ParameterPanel::applyFolding()
{
    const QString filter = m_filter->text().trimmed();
    for (const Group& g : m_groups) {
        g.header->setArrowType(g.header->isChecked() ? Qt::DownArrow : Qt::RightArrow);
        int shown = 0;
        for (int row = 0; row < g.form->rowCount(); ++row) {
            const bool match =
                filter.isEmpty() || rowLabel(g.form, row).contains(filter, Qt::CaseInsensitive);
            g.form->setRowVisible(row, match);
            shown += match ? 1 : 0;
        }
        const bool open = filter.isEmpty() ? g.header->isChecked() : shown > 0;
        g.body->setVisible(open);
        g.header->setVisible(filter.isEmpty() || shown > 0);
    }
}

bool ParameterPanel::isRowShown(const QString& group, const QString& label) const
{
    const Group* g = findGroup(group);
    if (!g || !g->body->isVisibleTo(const_cast<ParameterPanel*>(this)))
        return false;
    for (int row = 0; row < g->form->rowCount(); ++row)
        if (rowLabel(g->form, row) == label) {
            const QLayoutItem* item = g->form->itemAt(row, QFormLayout::FieldRole);
            if (!item)
                item = g->form->itemAt(row, QFormLayout::SpanningRole);
            return item && item->widget() && item->widget()->isVisibleTo(g->body);
        }
    return false;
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

void ParameterPanel::showDrawnShells(const fur::FrameStats& stats)
{
    QString text;
    if (stats.culled)
        text = tr("none (off screen)");
    else if (stats.addedShells)
        text = tr("auto: %1 (close-up: %2 added, blended in half float)")
                   .arg(stats.shellCount)
                   .arg(stats.shellCount - stats.shellsAuthored);
    else if (stats.adaptive)
        text = tr("auto: %1 (the adaptive shell count)").arg(stats.shellCount);
    else if (stats.shellCount == stats.shellsAuthored)
        text = tr("%1 (authored)").arg(stats.shellCount);
    else
        text = tr("%1").arg(stats.shellCount);
    m_drawnShells->setText(text);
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
    // One of the strand mask's channels, grey (a one-channel mask has its red alone).
    m_textures = textures;
    const int channel = std::min(m_combos["textures.alpha.view"]->currentData().toInt(),
                                 std::max(textures.alpha.channels - 1, 0));
    m_thumbnails["textures.alpha"] = thumbnail(fur::channelAsGrey(textures.alpha, channel));
    m_thumbnails["textures.length"] = thumbnail(textures.length);
    // A direction map as red and green (blue 0), 0.5 each where it does not bend.
    m_thumbnails["textures.direction"] = thumbnail(fur::redGreenAsRgb(textures.direction));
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
