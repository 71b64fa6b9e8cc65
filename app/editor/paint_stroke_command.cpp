#include "paint_stroke_command.hpp"

#include "document.hpp"

#include <algorithm>

namespace furstudio {

PaintStrokeCommand::PaintStrokeCommand(Document& document, std::shared_ptr<PaintedMap> map,
                                       std::optional<PresetChange> presetChange, const QString& text)
    : HistoryStep(text), m_document(document), m_map(std::move(map)), m_presetChange(std::move(presetChange))
{
}

std::unique_ptr<PaintStrokeCommand>
PaintStrokeCommand::fromStroke(Document& document, std::shared_ptr<PaintedMap> map, const fur::Image& before,
                               const QRect& region, std::optional<PresetChange> presetChange,
                               const QString& text)
{
    const fur::Image& now = map->image;
    std::unique_ptr<PaintStrokeCommand> command(
        new PaintStrokeCommand(document, std::move(map), std::move(presetChange), text));
    const QRect r = region.intersected(QRect(0, 0, now.width, now.height));
    const int c = now.channels;
    for (int y = r.top(); y <= r.bottom(); ++y)
        for (int x = r.left(); x <= r.right(); ++x) {
            const std::size_t i = now.index(x, y);
            if (!std::equal(now.pixels.begin() + std::ptrdiff_t(i),
                            now.pixels.begin() + std::ptrdiff_t(i + c),
                            before.pixels.begin() + std::ptrdiff_t(i))) {
                command->m_texels.push_back(std::uint32_t(y * now.width + x));
                command->m_before.insert(command->m_before.end(), before.pixels.begin() + std::ptrdiff_t(i),
                                         before.pixels.begin() + std::ptrdiff_t(i + c));
                command->m_after.insert(command->m_after.end(), now.pixels.begin() + std::ptrdiff_t(i),
                                        now.pixels.begin() + std::ptrdiff_t(i + c));
                command->m_region |= QRect(x, y, 1, 1);
            }
        }
    if (command->m_texels.empty())
        return nullptr;
    return command;
}

std::size_t PaintStrokeCommand::bytes() const
{
    return sizeof(*this) + m_texels.capacity() * sizeof(std::uint32_t) +
           (m_before.capacity() + m_after.capacity()) * sizeof(float) +
           (m_presetChange ? 2 * sizeof(fur::Preset) : 0);
}

std::unique_ptr<HistoryStep> PaintStrokeCommand::takeApplied()
{
    std::unique_ptr<PaintStrokeCommand> step(
        new PaintStrokeCommand(m_document, std::move(m_map), std::move(m_presetChange), text()));
    step->m_texels = std::move(m_texels);
    step->m_before = std::move(m_before);
    step->m_after = std::move(m_after);
    step->m_region = m_region;
    step->m_applied = true; // its first redo (the push) changes nothing
    return step;
}

void PaintStrokeCommand::write(const std::vector<float>& values)
{
    fur::Image& image = m_map->image;
    const std::size_t c = std::size_t(image.channels);
    for (std::size_t k = 0; k < m_texels.size(); ++k)
        std::copy_n(values.begin() + std::ptrdiff_t(k * c), c,
                    image.pixels.begin() + std::ptrdiff_t(std::size_t(m_texels[k]) * c));
    m_document.notifyPainted(*m_map, m_region);
}

void PaintStrokeCommand::undo()
{
    // The texels first: the preset going back reloads the textures from them.
    write(m_before);
    if (m_presetChange) {
        m_document.removePaintedMap(m_map); // made by this stroke
        m_document.setFromHistory(m_presetChange->before);
    }
    m_applied = false;
}

void PaintStrokeCommand::redo()
{
    if (m_applied)
        return;
    if (m_presetChange)
        m_document.addPaintedMap(m_map);
    write(m_after);
    if (m_presetChange)
        m_document.setFromHistory(m_presetChange->after);
    m_applied = true;
}

} // namespace furstudio
