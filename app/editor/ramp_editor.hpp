#pragma once
// The colour ramp editor: the gradient bar, the interpolation, and numeric
// fields for the selected stop (values above 1 brighten, so they are allowed
// here even though a colour dialog cannot show them).
#include <fur/preset/colour_ramp.hpp>

#include <QWidget>
#include <array>
#include <functional>

class QComboBox;
class QDoubleSpinBox;
class QPushButton;

namespace furstudio {

class Prompter;
class RampBar;

class RampEditor : public QWidget {
    Q_OBJECT
public:
    RampEditor(Prompter& prompter, QWidget* parent = nullptr);

    void setRamp(const fur::ColourRamp& ramp);
    RampBar* bar() const { return m_bar; }
    QComboBox* interpolationBox() const { return m_interpolation; }
    QDoubleSpinBox* positionBox() const { return m_position; }
    QDoubleSpinBox* channelBox(int channel) const { return m_channels[std::size_t(channel)]; }
    // What an edit did to the ramp, in words, for its undo step ("Ramp stop
    // 2 colour"; stops counted from 1 as listed).
    static QString describeEdit(const fur::ColourRamp& before, const fur::ColourRamp& after);

signals:
    void rampEdited(const fur::ColourRamp& ramp, bool continuing);

private:
    void showSelectedStop();
    void editSelectedStop(const std::function<void(fur::ColourStop&)>& change);
    void chooseColour(int index);

    Prompter& m_prompter;
    RampBar* m_bar;
    QComboBox* m_interpolation;
    QDoubleSpinBox* m_position;
    std::array<QDoubleSpinBox*, 4> m_channels{};
    QPushButton* m_colourButton;
    QPushButton* m_removeButton;
};

} // namespace furstudio
