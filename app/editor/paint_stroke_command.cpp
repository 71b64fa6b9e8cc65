#include "paint_stroke_command.hpp"

#include "document.hpp"

namespace furstudio {

PaintStrokeCommand::PaintStrokeCommand(Document& document, std::shared_ptr<PaintedMap> map,
                                       fur::MapPatch before, fur::MapPatch after,
                                       std::optional<PresetChange> presetChange, const QString& text)
    : QUndoCommand(text), m_document(document), m_map(std::move(map)), m_before(std::move(before)),
      m_after(std::move(after)), m_presetChange(std::move(presetChange))
{
}

void PaintStrokeCommand::write(const fur::MapPatch& patch)
{
    fur::restore(m_map->image, patch);
    m_document.notifyPainted(*m_map, QRect(patch.x, patch.y, patch.width, patch.height));
}

void PaintStrokeCommand::undo()
{
    // The texels first: the preset going back reloads the textures from them.
    write(m_before);
    if (m_presetChange)
        m_document.setFromHistory(m_presetChange->before);
    m_applied = false;
}

void PaintStrokeCommand::redo()
{
    if (m_applied)
        return;
    write(m_after);
    if (m_presetChange)
        m_document.setFromHistory(m_presetChange->after);
    m_applied = true;
}

} // namespace furstudio
