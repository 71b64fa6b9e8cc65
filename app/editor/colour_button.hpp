#pragma once
// A swatch button for an RGB value: a click asks the Prompter for a colour
// (a dialog, or the tests' script) and reports it.
#include <glm/vec3.hpp>

#include <QPushButton>

namespace furstudio {

class Prompter;

class ColourButton : public QPushButton {
    Q_OBJECT
public:
    ColourButton(Prompter& prompter, QWidget* parent = nullptr);

    glm::dvec3 colour() const { return m_colour; }
    // Shows `colour` without reporting it.
    void setColour(const glm::dvec3& colour);

signals:
    void colourChosen(const glm::dvec3& colour);

private:
    Prompter& m_prompter;
    glm::dvec3 m_colour{1.0};
};

} // namespace furstudio
