#pragma once
// The colour ramp as a gradient over a checkerboard (so alpha shows), with a
// handle per stop: click the bar to add a stop, drag a handle to move it,
// double-click a handle for its colour, Delete removes the selected stop.
#include <fur/preset/colour_ramp.hpp>

#include <QWidget>

namespace furstudio {

class RampBar : public QWidget {
    Q_OBJECT
public:
    explicit RampBar(QWidget* parent = nullptr);

    void setRamp(const fur::ColourRamp& ramp);
    const fur::ColourRamp& ramp() const { return m_ramp; }
    int selectedStop() const { return m_selected; } // index into ramp().stops, -1 for none
    void selectStop(int index);
    // The ramp as the editor hands it on: its stops sorted by position
    // (ties in their order) and every number rounded to six decimals, so a
    // file holds what a user reads; `selected` follows its stop.
    static fur::ColourRamp tidied(const fur::ColourRamp& ramp, int& selected);
    QSize sizeHint() const override { return {260, 46}; }

    // Where stop positions and bar x coordinates meet (for tests and painting).
    double positionAt(int x) const;
    int xAt(double position) const;

signals:
    void rampEdited(const fur::ColourRamp& ramp, bool continuing);
    void selectionChanged(int index);
    void colourRequested(int index); // double-click on a handle

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;

private:
    QRect barRect() const;
    int stopAt(const QPoint& point) const;

    fur::ColourRamp m_ramp;
    int m_selected = -1;
    bool m_dragging = false;
    bool m_dragStepSent = false;

    // Tidies the ramp (the selection following its stop) and reports it.
    void emitEdited(bool continuing);
};

} // namespace furstudio
