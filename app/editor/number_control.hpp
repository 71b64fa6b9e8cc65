#pragma once
// A slider paired with a spin box. The spin box takes the whole range the
// preset validator allows; the slider covers the useful part of it
// (logarithmic where the range spans decades). A slider drag reports its
// steps as "continuing" so the undo history merges them into one; with
// Shift held the handle follows the mouse ten times slower (fine control,
// as in Blender), from wherever it is when Shift goes down or up.
#include <QWidget>

class QSlider;
class QDoubleSpinBox;

namespace furstudio {

struct NumberSpec {
    double min = 0.0; // the validator's range: the spin box
    double max = 1.0;
    double sliderMin = 0.0; // the slider's range
    double sliderMax = 1.0;
    int decimals = 3;
    bool logarithmic = false; // slider only; needs sliderMin > 0
    QString suffix;
};

class NumberControl : public QWidget {
    Q_OBJECT
public:
    explicit NumberControl(const NumberSpec& spec, QWidget* parent = nullptr);

    double value() const;
    // Shows `value` without reporting an edit.
    void setValue(double value);
    QSlider* slider() const { return m_slider; }
    QDoubleSpinBox* spinBox() const { return m_spin; }

    // How much slower the handle follows the mouse with Shift held.
    static constexpr double kFineRate = 0.1;

signals:
    void edited(double value, bool continuing);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    int toSlider(double value) const;
    double fromSlider(int position) const;
    void sliderMoved(int position);

    NumberSpec m_spec;
    QSlider* m_slider;
    QDoubleSpinBox* m_spin;
    bool m_dragStepSent = false;
    // The drag as this control follows it once Shift is involved: the mouse
    // x and the handle's position where the current rate began.
    bool m_fineDrag = false;
    bool m_fineHeld = false;
    int m_anchorX = 0;
    double m_anchorPosition = 0.0;
};

} // namespace furstudio
