#include "preset_edit_command.hpp"

#include "document.hpp"

#include <QHash>

namespace furstudio {

PresetEditCommand::PresetEditCommand(Document& document, fur::Preset before, fur::Preset after,
                                     const QString& description, const QString& key, bool continuing)
    : QUndoCommand(description), m_document(document), m_before(std::move(before)), m_after(std::move(after)),
      m_key(key), m_continuing(continuing),
      // Commands without a key never merge (QUndoStack skips id -1).
      m_id(key.isEmpty() ? -1 : int(qHash(key) & 0x7fffffff))
{
}

void PresetEditCommand::undo()
{
    m_document.setFromHistory(m_before);
}

void PresetEditCommand::redo()
{
    m_document.setFromHistory(m_after);
}

bool PresetEditCommand::mergeWith(const QUndoCommand* other)
{
    const auto* next = dynamic_cast<const PresetEditCommand*>(other);
    if (!next || !next->m_continuing || next->m_key != m_key)
        return false;
    m_after = next->m_after;
    // A drag that ends where it began leaves no step behind.
    setObsolete(m_after == m_before);
    return true;
}

} // namespace furstudio
