#pragma once
// What every undo step of a document is: a QUndoCommand that knows how much
// memory it keeps and can hand what it keeps to a new step that stands for
// it, already applied. Document uses both to drop its oldest steps when the
// history outgrows its budget (QUndoStack can only bound a count, and only
// while it is empty).
#include <QUndoCommand>
#include <cstddef>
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
};

} // namespace furstudio
