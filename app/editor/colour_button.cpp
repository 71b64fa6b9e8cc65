#include "colour_button.hpp"

#include "prompter.hpp"

#include <algorithm>

namespace furstudio {

namespace {

QColor toQColor(const glm::dvec3& c)
{
    return QColor::fromRgbF(float(std::clamp(c.r, 0.0, 1.0)), float(std::clamp(c.g, 0.0, 1.0)),
                            float(std::clamp(c.b, 0.0, 1.0)));
}

} // namespace

ColourButton::ColourButton(Prompter& prompter, QWidget* parent) : QPushButton(parent), m_prompter(prompter)
{
    setToolTip(tr("Choose a colour"));
    setColour(m_colour);
    connect(this, &QPushButton::clicked, this, [this] {
        const std::optional<QColor> chosen = m_prompter.chooseColour(this, toQColor(m_colour));
        if (!chosen)
            return;
        const glm::dvec3 c(chosen->redF(), chosen->greenF(), chosen->blueF());
        setColour(c);
        emit colourChosen(c);
    });
}

void ColourButton::setColour(const glm::dvec3& colour)
{
    m_colour = colour;
    const QColor q = toQColor(colour);
    setText(q.name());
    setStyleSheet(
        QStringLiteral("background-color: %1; color: %2;")
            .arg(q.name(), q.lightnessF() > 0.5 ? QStringLiteral("black") : QStringLiteral("white")));
}

} // namespace furstudio
