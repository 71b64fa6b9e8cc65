#include "ramp_bar.hpp"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <vector>

namespace furstudio {

namespace {
constexpr int kMargin = 7;        // room for the handles at the ends
constexpr int kHandleHeight = 12; // below the bar

QColor displayColour(const glm::dvec4& c)
{
    auto unit = [](double v) { return std::clamp(std::isfinite(v) ? v : 0.0, 0.0, 1.0); };
    return QColor::fromRgbF(float(unit(c.r)), float(unit(c.g)), float(unit(c.b)), float(unit(c.a)));
}

// A ramp number as the editor keeps it: six decimals (RampBar::tidied).
double kept(double v)
{
    return std::round(v * 1e6) / 1e6;
}
} // namespace

RampBar::RampBar(QWidget* parent) : QWidget(parent)
{
    setFocusPolicy(Qt::StrongFocus);
    setMinimumHeight(40);
    setToolTip(tr("Click to add a stop, drag to move, double-click for its colour, Delete to remove"));
}

void RampBar::setRamp(const fur::ColourRamp& ramp)
{
    m_ramp = ramp;
    if (m_selected >= int(m_ramp.stops.size()))
        selectStop(int(m_ramp.stops.size()) - 1);
    update();
}

fur::ColourRamp RampBar::tidied(const fur::ColourRamp& ramp, int& selected)
{
    std::vector<std::size_t> order(ramp.stops.size());
    for (std::size_t i = 0; i < order.size(); ++i)
        order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return kept(ramp.stops[a].position) < kept(ramp.stops[b].position);
    });
    fur::ColourRamp out = ramp;
    int newSelected = selected;
    for (std::size_t i = 0; i < order.size(); ++i) {
        const fur::ColourStop& s = ramp.stops[order[i]];
        out.stops[i].position = kept(s.position);
        for (int c = 0; c < 4; ++c)
            out.stops[i].rgba[c] = kept(s.rgba[c]);
        if (int(order[i]) == selected)
            newSelected = int(i);
    }
    selected = newSelected;
    return out;
}

void RampBar::emitEdited(bool continuing)
{
    int selected = m_selected;
    m_ramp = tidied(m_ramp, selected);
    if (selected != m_selected) {
        m_selected = selected;
        emit selectionChanged(selected);
    }
    update();
    emit rampEdited(m_ramp, continuing);
}

void RampBar::selectStop(int index)
{
    if (index == m_selected)
        return;
    m_selected = index;
    update();
    emit selectionChanged(index);
}

QRect RampBar::barRect() const
{
    return QRect(kMargin, 2, std::max(width() - 2 * kMargin, 1), std::max(height() - kHandleHeight - 4, 8));
}

double RampBar::positionAt(int x) const
{
    const QRect bar = barRect();
    return std::clamp(double(x - bar.left()) / std::max(bar.width() - 1, 1), 0.0, 1.0);
}

int RampBar::xAt(double position) const
{
    const QRect bar = barRect();
    return bar.left() + int(std::lround(position * (bar.width() - 1)));
}

int RampBar::stopAt(const QPoint& point) const
{
    if (point.y() < barRect().bottom() - 4)
        return -1;
    int best = -1;
    int bestDistance = kMargin + 1;
    for (int i = 0; i < int(m_ramp.stops.size()); ++i) {
        const int d = std::abs(point.x() - xAt(m_ramp.stops[std::size_t(i)].position));
        if (d < bestDistance || (d == bestDistance && i == m_selected)) {
            best = i;
            bestDistance = d;
        }
    }
    return best;
}

void RampBar::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    const QRect bar = barRect();
    // Checkerboard, then the ramp sampled per column as the renderer samples it.
    const int cell = 6;
    for (int y = bar.top(); y <= bar.bottom(); y += cell)
        for (int x = bar.left(); x <= bar.right(); x += cell)
            p.fillRect(QRect(x, y, cell, cell).intersected(bar),
                       ((x - bar.left()) / cell + (y - bar.top()) / cell) % 2 ? QColor(200, 200, 200)
                                                                              : Qt::white);
    for (int x = bar.left(); x <= bar.right(); ++x)
        p.fillRect(QRect(x, bar.top(), 1, bar.height()), displayColour(m_ramp.sample(positionAt(x))));
    p.setPen(palette().color(QPalette::Mid));
    p.drawRect(bar.adjusted(0, 0, -1, -1));

    p.setRenderHint(QPainter::Antialiasing);
    for (int i = 0; i < int(m_ramp.stops.size()); ++i) {
        const fur::ColourStop& stop = m_ramp.stops[std::size_t(i)];
        const int x = xAt(stop.position);
        const int top = bar.bottom() + 1;
        QPainterPath handle;
        handle.moveTo(x, top);
        handle.lineTo(x + 6, top + kHandleHeight);
        handle.lineTo(x - 6, top + kHandleHeight);
        handle.closeSubpath();
        QColor fill = displayColour(stop.rgba);
        fill.setAlpha(255);
        p.setPen(QPen(i == m_selected ? palette().color(QPalette::Highlight) : Qt::black,
                      i == m_selected ? 2.5 : 1));
        p.setBrush(fill);
        p.drawPath(handle);
    }
}

void RampBar::mousePressEvent(QMouseEvent* event)
{
    if (event->button() != Qt::LeftButton)
        return;
    const QPoint pos = event->position().toPoint();
    int index = stopAt(pos);
    if (index < 0 && barRect().contains(pos) && int(m_ramp.stops.size()) < fur::kMaxRampStops) {
        // A new stop takes the colour the ramp has there, so the look does not jump.
        const double t = positionAt(pos.x());
        m_ramp.stops.push_back({t, m_ramp.sample(t)});
        index = int(m_ramp.stops.size()) - 1;
        m_selected = index;
        emitEdited(false);
        index = m_selected;
        emit selectionChanged(index);
        update();
    }
    if (index >= 0) {
        selectStop(index);
        m_dragging = true;
        m_dragStepSent = false;
    }
}

void RampBar::mouseMoveEvent(QMouseEvent* event)
{
    if (!m_dragging || m_selected < 0)
        return;
    // As it will be kept: a move that rounds to the same place is no edit
    // (an edit that changes nothing would open no undo step of its own).
    const double t = kept(positionAt(int(event->position().x())));
    fur::ColourStop& stop = m_ramp.stops[std::size_t(m_selected)];
    if (stop.position == t)
        return;
    stop.position = t;
    update();
    emitEdited(m_dragStepSent);
    m_dragStepSent = true;
}

void RampBar::mouseReleaseEvent(QMouseEvent*)
{
    m_dragging = false;
}

void RampBar::mouseDoubleClickEvent(QMouseEvent* event)
{
    const int index = stopAt(event->position().toPoint());
    if (index >= 0) {
        selectStop(index);
        emit colourRequested(index);
    }
}

void RampBar::keyPressEvent(QKeyEvent* event)
{
    if ((event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) && m_selected >= 0 &&
        m_ramp.stops.size() > 1) {
        m_ramp.stops.erase(m_ramp.stops.begin() + m_selected);
        const int next = std::min(m_selected, int(m_ramp.stops.size()) - 1);
        m_selected = -1;
        selectStop(next);
        emitEdited(false);
        return;
    }
    QWidget::keyPressEvent(event);
}

} // namespace furstudio
