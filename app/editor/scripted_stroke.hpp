#pragma once
// A brush stroke written out, for unattended runs (furstudio --paint-stroke,
// which makes the README's picture of the brush): a mode, a radius and the
// points the pointer passes, as fractions of the viewport,
// "comb:12:0.3,0.5;0.5,0.4;0.7,0.5" (radius in per cent of the mesh's size).
#include "brush_tool.hpp"

#include <QPointF>
#include <QString>
#include <optional>
#include <vector>

namespace furstudio {

class Viewport;

struct ScriptedStroke {
    BrushTool::Mode mode = BrushTool::Mode::Comb;
    double radius = 0.1;         // a fraction of the mesh's size
    std::vector<QPointF> points; // fractions of the viewport's width and height
};

// Mode names as BrushTool::keyOf spells them ("comb", "smooth-length").
// Nothing, with `error` set, for text that is not a stroke.
std::optional<ScriptedStroke> parseScriptedStroke(const QString& text, QString* error);

// Paints it with `brush` over `viewport` (its other settings as they are),
// the pointer moving in steps of about 4 pixels; the outline stays at the end.
void playScriptedStroke(const ScriptedStroke& stroke, BrushTool& brush, const Viewport& viewport);

} // namespace furstudio
