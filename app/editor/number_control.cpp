#include "number_control.hpp"

#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QMouseEvent>
#include <QSignalBlocker>
#include <QSlider>
#include <algorithm>
#include <cmath>

namespace furstudio {

namespace {
constexpr int kSliderSteps = 1000;
}

NumberControl::NumberControl(const NumberSpec& spec, QWidget* parent)
    : QWidget(parent), m_spec(spec), m_slider(new QSlider(Qt::Horizontal, this)),
      m_spin(new QDoubleSpinBox(this))
{
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_slider, 1);
    layout->addWidget(m_spin);
    m_slider->setRange(0, kSliderSteps);
    m_spin->setRange(spec.min, spec.max);
    m_spin->setDecimals(spec.decimals);
    m_spin->setSingleStep(spec.decimals == 0 ? 1.0 : std::pow(10.0, -std::min(spec.decimals, 2)));
    m_spin->setSuffix(spec.suffix);
    m_spin->setKeyboardTracking(false); // typing commits on Enter or focus change, not per key
    m_spin->setMinimumWidth(90);
    if (m_spec.logarithmic && !(m_spec.sliderMin > 0.0))
        m_spec.logarithmic = false;

    connect(m_slider, &QSlider::sliderPressed, this, [this] {
        m_dragStepSent = false;
        m_fineDrag = false;
    });
    m_slider->installEventFilter(this);
    connect(m_slider, &QSlider::valueChanged, this, &NumberControl::sliderMoved);
    connect(m_spin, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        const QSignalBlocker block(m_slider);
        m_slider->setValue(toSlider(v));
        emit edited(v, false);
    });
}

bool NumberControl::eventFilter(QObject* watched, QEvent* event)
{
    if (watched != m_slider || event->type() != QEvent::MouseMove || !m_slider->isSliderDown())
        return QWidget::eventFilter(watched, event);
    auto* move = static_cast<QMouseEvent*>(event);
    const bool fine = move->modifiers().testFlag(Qt::ShiftModifier);
    if (!fine && !m_fineDrag)
        return false; // QSlider's own drag
    const int x = int(move->position().x());
    if (!m_fineDrag || fine != m_fineHeld) {
        // The rate changes here: the handle goes on from where it is, no jump.
        m_fineDrag = true;
        m_fineHeld = fine;
        m_anchorX = x;
        m_anchorPosition = m_slider->sliderPosition();
    }
    const double rate = (fine ? kFineRate : 1.0) * kSliderSteps / std::max(1, m_slider->width());
    const double position = std::clamp(m_anchorPosition + (x - m_anchorX) * rate, 0.0, double(kSliderSteps));
    m_slider->setSliderPosition(int(std::lround(position)));
    return true;
}

double NumberControl::value() const
{
    return m_spin->value();
}

void NumberControl::setValue(double value)
{
    const QSignalBlocker blockSpin(m_spin);
    const QSignalBlocker blockSlider(m_slider);
    m_spin->setValue(value);
    m_slider->setValue(toSlider(value));
}

int NumberControl::toSlider(double value) const
{
    double t;
    if (m_spec.logarithmic)
        t = std::log(std::max(value, m_spec.sliderMin) / m_spec.sliderMin) /
            std::log(m_spec.sliderMax / m_spec.sliderMin);
    else
        t = (value - m_spec.sliderMin) / (m_spec.sliderMax - m_spec.sliderMin);
    return int(std::lround(std::clamp(t, 0.0, 1.0) * kSliderSteps));
}

double NumberControl::fromSlider(int position) const
{
    const double t = double(position) / kSliderSteps;
    double v = m_spec.logarithmic ? m_spec.sliderMin * std::pow(m_spec.sliderMax / m_spec.sliderMin, t)
                                  : m_spec.sliderMin + t * (m_spec.sliderMax - m_spec.sliderMin);
    // What the spin box can show, so the preset holds what the user sees.
    const double scale = std::pow(10.0, m_spec.decimals);
    v = std::round(v * scale) / scale;
    return std::clamp(v, m_spec.min, m_spec.max);
}

void NumberControl::sliderMoved(int position)
{
    const double v = fromSlider(position);
    {
        const QSignalBlocker block(m_spin);
        m_spin->setValue(v);
    }
    // Steps of one drag after the first continue the same undo step.
    const bool continuing = m_slider->isSliderDown() && m_dragStepSent;
    m_dragStepSent = m_slider->isSliderDown();
    emit edited(v, continuing);
}

} // namespace furstudio
