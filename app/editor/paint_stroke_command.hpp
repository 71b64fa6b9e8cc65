#pragma once
// One brush stroke as one undo step: the painted map's rectangle before and
// after the stroke (written back exactly), and, for the first stroke on a
// slot, the preset change that made the slot name the painted map.
#include "painted_map.hpp"

#include <fur/groom/comb_brush.hpp>
#include <fur/preset/preset.hpp>

#include <QUndoCommand>
#include <memory>
#include <optional>

namespace furstudio {

class Document;

class PaintStrokeCommand : public QUndoCommand {
public:
    struct PresetChange {
        fur::Preset before, after;
    };
    // The stroke has been painted already: the first redo (QUndoStack::push)
    // changes nothing.
    PaintStrokeCommand(Document& document, std::shared_ptr<PaintedMap> map, fur::MapPatch before,
                       fur::MapPatch after, std::optional<PresetChange> presetChange, const QString& text);

    void undo() override;
    void redo() override;

private:
    void write(const fur::MapPatch& patch);

    Document& m_document;
    std::shared_ptr<PaintedMap> m_map;
    fur::MapPatch m_before, m_after;
    std::optional<PresetChange> m_presetChange;
    bool m_applied = true;
};

} // namespace furstudio
