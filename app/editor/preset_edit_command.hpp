#pragma once
// One undoable preset change: the value before and after. Consecutive steps
// of one slider drag merge into a single command.
#include "history_step.hpp"

#include <fur/preset/preset.hpp>

#include <QString>

namespace furstudio {

class Document;

class PresetEditCommand : public HistoryStep {
public:
    PresetEditCommand(Document& document, fur::Preset before, fur::Preset after, const QString& description,
                      const QString& key, bool continuing);

    void undo() override;
    void redo() override;
    int id() const override { return m_id; }
    bool mergeWith(const QUndoCommand* other) override;
    std::size_t bytes() const override;
    std::unique_ptr<HistoryStep> takeApplied() override;
    void rewritePresets(const PresetRewrite& rewrite) override
    {
        m_before = rewrite(m_before);
        m_after = rewrite(m_after);
    }

private:
    Document& m_document;
    fur::Preset m_before;
    fur::Preset m_after;
    QString m_key;
    bool m_continuing;
    int m_id;
    bool m_applied = false; // a step taken over from another: its first redo changes nothing
};

} // namespace furstudio
