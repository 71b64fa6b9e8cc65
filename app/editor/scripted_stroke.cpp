#include "scripted_stroke.hpp"

#include "viewport.hpp"

#include <QStringList>
#include <algorithm>
#include <cmath>

namespace furstudio {

std::optional<ScriptedStroke> parseScriptedStroke(const QString& text, QString* error)
{
    const auto fail = [&](const QString& why) {
        if (error)
            *error = QStringLiteral("--paint-stroke \"%1\": %2").arg(text, why);
        return std::nullopt;
    };
    const QStringList parts = text.split(':');
    if (parts.size() != 3)
        return fail("expected MODE:RADIUS:X,Y;X,Y;...");
    ScriptedStroke stroke;
    bool known = false;
    for (const BrushTool::Mode mode : BrushTool::kModes)
        if (BrushTool::keyOf(mode) == parts[0].trimmed()) {
            stroke.mode = mode;
            known = true;
        }
    if (!known)
        return fail("unknown mode \"" + parts[0] +
                    "\" (comb, smooth-direction, lengthen, shorten, cut, smooth-length)");
    bool ok = false;
    const double radius = parts[1].toDouble(&ok);
    if (!ok || !(radius > 0.0 && radius <= 100.0))
        return fail("the radius is a per cent of the mesh's size in (0, 100]");
    stroke.radius = radius / 100.0;
    for (const QString& point : parts[2].split(';', Qt::SkipEmptyParts)) {
        const QStringList xy = point.split(',');
        bool okX = false, okY = false;
        const double x = xy.value(0).toDouble(&okX), y = xy.value(1).toDouble(&okY);
        if (xy.size() != 2 || !okX || !okY || x < 0.0 || x > 1.0 || y < 0.0 || y > 1.0)
            return fail("\"" + point + "\" is not X,Y with both in [0, 1]");
        stroke.points.emplace_back(x, y);
    }
    if (stroke.points.empty())
        return fail("no points");
    return stroke;
}

void playScriptedStroke(const ScriptedStroke& stroke, BrushTool& brush, const Viewport& viewport)
{
    BrushTool::Settings settings = brush.settings();
    settings.mode = stroke.mode;
    settings.unit = BrushTool::RadiusUnit::Mesh; // a written stroke's radius is a share of the mesh
    settings.radius = stroke.radius;
    brush.setSettings(settings);
    const QSizeF size(viewport.width(), viewport.height());
    const auto at = [&](const QPointF& p) { return QPointF(p.x() * size.width(), p.y() * size.height()); };
    brush.press(at(stroke.points.front()));
    for (std::size_t i = 1; i < stroke.points.size(); ++i) {
        const QPointF a = at(stroke.points[i - 1]), b = at(stroke.points[i]);
        const int steps = std::max(1, int(std::ceil(std::hypot(b.x() - a.x(), b.y() - a.y()) / 4.0)));
        for (int k = 1; k <= steps; ++k)
            brush.drag(a + (b - a) * (double(k) / steps));
    }
    brush.release();
    brush.hover(at(stroke.points.back()));
}

} // namespace furstudio
