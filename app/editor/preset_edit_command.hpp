#pragma once
// One undoable preset change: the value before and after. Consecutive steps
// of one slider drag merge into a single command.
#include <fur/preset/preset.hpp>

#include <QString>
#include <QUndoCommand>

namespace furstudio {

class Document;

class PresetEditCommand : public QUndoCommand {
public:
    PresetEditCommand(Document& document, fur::Preset before, fur::Preset after, const QString& description,
                      const QString& key, bool continuing);

    void undo() override;
    void redo() override;
    int id() const override { return m_id; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    Document& m_document;
    fur::Preset m_before;
    fur::Preset m_after;
    QString m_key;
    bool m_continuing;
    int m_id;
};

} // namespace furstudio
