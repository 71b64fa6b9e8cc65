#pragma once
// What every undo step of a document is: a QUndoCommand that knows how much
// memory it keeps and can hand what it keeps to a new step that stands for
// it, already applied. Document uses both to drop its oldest steps when the
// history outgrows its budget (QUndoStack can only bound a count, and only
// while it is empty).
#include <fur/preset/preset.hpp>

#include <QUndoCommand>
#include <cstddef>
#include <functional>
#include <memory>

namespace furstudio {

class HistoryStep : public QUndoCommand {
public:
    using QUndoCommand::QUndoCommand;

    // The bytes this step keeps for undo and redo (texels, presets).
    virtual std::size_t bytes() const = 0;
    // A step that stands for this one, with its data moved over, applied:
    // its first redo() changes nothing. This one is left empty.
    virtual std::unique_ptr<HistoryStep> takeApplied() = 0;
    // Every preset this step keeps put through `rewrite` (Save As: the
    // paths as the new folder names the same files); undo and redo then
    // give the rewritten ones.
    using PresetRewrite = std::function<fur::Preset(const fur::Preset&)>;
    virtual void rewritePresets(const PresetRewrite& rewrite) = 0;
};

} // namespace furstudio
