#include "preset_edit_command.hpp"

#include "document.hpp"

#include <QHash>

namespace furstudio {

PresetEditCommand::PresetEditCommand(Document& document, fur::Preset before, fur::Preset after,
                                     const QString& description, const QString& key, bool continuing)
    : HistoryStep(description), m_document(document), m_before(std::move(before)), m_after(std::move(after)),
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
    if (m_applied) {
        m_applied = false;
        return;
    }
    m_document.setFromHistory(m_after);
}

namespace {

std::size_t presetBytes(const fur::Preset& p)
{
    return sizeof(fur::Preset) + p.name.capacity() + p.ramp.stops.capacity() * sizeof(fur::ColourStop);
}

} // namespace

std::size_t PresetEditCommand::bytes() const
{
    return sizeof(*this) + presetBytes(m_before) + presetBytes(m_after);
}

std::unique_ptr<HistoryStep> PresetEditCommand::takeApplied()
{
    auto step = std::make_unique<PresetEditCommand>(m_document, std::move(m_before), std::move(m_after),
                                                    text(), m_key, m_continuing);
    step->m_applied = true;
    step->setObsolete(isObsolete());
    return step;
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
