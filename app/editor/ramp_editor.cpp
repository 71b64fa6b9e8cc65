#include "ramp_editor.hpp"

#include "prompter.hpp"
#include "ramp_bar.hpp"

#include <fur/preset/preset.hpp>

#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>
#include <algorithm>

namespace furstudio {

QString RampEditor::describeEdit(const fur::ColourRamp& before, const fur::ColourRamp& after)
{
    if (after.interpolation != before.interpolation)
        return tr("Ramp interpolation");
    if (after.stops.size() > before.stops.size())
        return tr("Add ramp stop");
    if (after.stops.size() < before.stops.size())
        return tr("Remove ramp stop");
    for (std::size_t i = 0; i < after.stops.size(); ++i) {
        if (after.stops[i].position != before.stops[i].position)
            return tr("Ramp stop %1 position").arg(i + 1);
        if (after.stops[i].rgba != before.stops[i].rgba)
            return tr("Ramp stop %1 colour").arg(i + 1);
    }
    return tr("Colour ramp");
}

RampEditor::RampEditor(Prompter& prompter, QWidget* parent)
    : QWidget(parent), m_prompter(prompter), m_bar(new RampBar(this)), m_interpolation(new QComboBox(this)),
      m_position(new QDoubleSpinBox(this)), m_colourButton(new QPushButton(tr("Colour…"), this)),
      m_removeButton(new QPushButton(tr("Remove"), this))
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_bar);
    // Which end is which: the ramp runs from the strands' roots to their tips.
    auto* ends = new QHBoxLayout;
    auto* root = new QLabel(tr("◂ root"), this);
    root->setObjectName("rampRoot");
    root->setToolTip(tr("The left end: the colour at the strands' roots (the innermost shell)"));
    auto* tip = new QLabel(tr("tip ▸"), this);
    tip->setObjectName("rampTip");
    tip->setToolTip(tr("The right end: the colour at the strands' tips (the outermost shell)"));
    ends->addWidget(root);
    ends->addStretch(1);
    ends->addWidget(tip);
    layout->addLayout(ends);

    auto* form = new QFormLayout;
    m_interpolation->addItem(tr("Linear"), int(fur::RampInterpolation::Linear));
    m_interpolation->addItem(tr("Constant"), int(fur::RampInterpolation::Constant));
    m_interpolation->addItem(tr("Smooth"), int(fur::RampInterpolation::Smooth));
    form->addRow(tr("Interpolation"), m_interpolation);

    m_position->setRange(0.0, 1.0);
    m_position->setDecimals(3);
    m_position->setSingleStep(0.01);
    m_position->setKeyboardTracking(false);
    form->addRow(tr("Stop position"), m_position);

    auto* channels = new QHBoxLayout;
    const char* names[] = {"R", "G", "B", "A"};
    for (int c = 0; c < 4; ++c) {
        auto* box = new QDoubleSpinBox(this);
        box->setRange(fur::limits::kColourValue.min, fur::limits::kColourValue.max);
        box->setDecimals(3);
        box->setSingleStep(0.01);
        box->setKeyboardTracking(false);
        box->setPrefix(QString::fromLatin1(names[c]) + QStringLiteral(" "));
        box->setToolTip(tr("Values above 1 brighten the fur"));
        m_channels[std::size_t(c)] = box;
        channels->addWidget(box);
        connect(box, &QDoubleSpinBox::valueChanged, this,
                [this, c](double v) { editSelectedStop([&](fur::ColourStop& s) { s.rgba[c] = v; }); });
    }
    form->addRow(tr("Stop colour"), channels);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(m_colourButton);
    buttons->addWidget(m_removeButton);
    buttons->addStretch();
    form->addRow(QString(), buttons);
    layout->addLayout(form);

    connect(m_bar, &RampBar::rampEdited, this, &RampEditor::rampEdited);
    connect(m_bar, &RampBar::selectionChanged, this, &RampEditor::showSelectedStop);
    connect(m_bar, &RampBar::colourRequested, this, &RampEditor::chooseColour);
    connect(m_colourButton, &QPushButton::clicked, this, [this] { chooseColour(m_bar->selectedStop()); });
    connect(m_removeButton, &QPushButton::clicked, this, [this] {
        QKeyEvent del(QEvent::KeyPress, Qt::Key_Delete, Qt::NoModifier);
        QCoreApplication::sendEvent(m_bar, &del);
    });
    connect(m_interpolation, &QComboBox::currentIndexChanged, this, [this] {
        fur::ColourRamp ramp = m_bar->ramp();
        ramp.interpolation = fur::RampInterpolation(m_interpolation->currentData().toInt());
        emit rampEdited(ramp, false);
    });
    connect(m_position, &QDoubleSpinBox::valueChanged, this,
            [this](double v) { editSelectedStop([&](fur::ColourStop& s) { s.position = v; }); });
}

void RampEditor::setRamp(const fur::ColourRamp& ramp)
{
    m_bar->setRamp(ramp);
    if (m_bar->selectedStop() < 0 && !ramp.stops.empty())
        m_bar->selectStop(0);
    const QSignalBlocker block(m_interpolation);
    m_interpolation->setCurrentIndex(m_interpolation->findData(int(ramp.interpolation)));
    showSelectedStop();
}

void RampEditor::showSelectedStop()
{
    const int index = m_bar->selectedStop();
    const bool has = index >= 0 && index < int(m_bar->ramp().stops.size());
    m_position->setEnabled(has);
    m_colourButton->setEnabled(has);
    m_removeButton->setEnabled(has && m_bar->ramp().stops.size() > 1);
    for (QDoubleSpinBox* box : m_channels)
        box->setEnabled(has);
    if (!has)
        return;
    const fur::ColourStop& stop = m_bar->ramp().stops[std::size_t(index)];
    const QSignalBlocker block(m_position);
    m_position->setValue(stop.position);
    for (int c = 0; c < 4; ++c) {
        const QSignalBlocker b(m_channels[std::size_t(c)]);
        m_channels[std::size_t(c)]->setValue(stop.rgba[c]);
    }
}

void RampEditor::editSelectedStop(const std::function<void(fur::ColourStop&)>& change)
{
    const int index = m_bar->selectedStop();
    fur::ColourRamp ramp = m_bar->ramp();
    if (index < 0 || index >= int(ramp.stops.size()))
        return;
    change(ramp.stops[std::size_t(index)]);
    int selected = index;
    ramp = RampBar::tidied(ramp, selected);
    m_bar->setRamp(ramp);
    m_bar->selectStop(selected);
    emit rampEdited(ramp, false);
}

void RampEditor::chooseColour(int index)
{
    if (index < 0 || index >= int(m_bar->ramp().stops.size()))
        return;
    const glm::dvec4 c = m_bar->ramp().stops[std::size_t(index)].rgba;
    auto unit = [](double v) { return float(std::clamp(v, 0.0, 1.0)); };
    const auto chosen =
        m_prompter.chooseColour(this, QColor::fromRgbF(unit(c.r), unit(c.g), unit(c.b), unit(c.a)));
    if (!chosen)
        return;
    editSelectedStop([&](fur::ColourStop& s) {
        s.rgba = {chosen->redF(), chosen->greenF(), chosen->blueF(), chosen->alphaF()};
    });
}

} // namespace furstudio
