#pragma once
// One brush stroke as one undo step: the texels it changed with their
// values before and after (written back exactly), and, for the first stroke
// on a slot, the preset change that made the slot name the painted map and
// the map itself, which undo takes out of the document and redo puts back.
// Only changed texels are kept: a stroke costs memory by what it painted,
// not by the rectangle around it.
#include "history_step.hpp"
#include "painted_map.hpp"

#include <fur/preset/preset.hpp>

#include <QRect>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace furstudio {

class Document;

class PaintStrokeCommand : public HistoryStep {
public:
    struct PresetChange {
        fur::Preset before, after;
    };
    // The stroke as painted (the map holds its result; `before` is the map
    // as the stroke found it, `region` every texel it may have written).
    // Null when no value changed. The first redo (QUndoStack::push) changes
    // nothing.
    static std::unique_ptr<PaintStrokeCommand> fromStroke(Document& document, std::shared_ptr<PaintedMap> map,
                                                          const fur::Image& before, const QRect& region,
                                                          std::optional<PresetChange> presetChange,
                                                          const QString& text);

    void undo() override;
    void redo() override;
    int texelCount() const { return int(m_texels.size()); }
    std::size_t bytes() const override;
    std::unique_ptr<HistoryStep> takeApplied() override;
    void rewritePresets(const PresetRewrite& rewrite) override
    {
        if (m_presetChange) {
            m_presetChange->before = rewrite(m_presetChange->before);
            m_presetChange->after = rewrite(m_presetChange->after);
        }
    }

private:
    PaintStrokeCommand(Document& document, std::shared_ptr<PaintedMap> map,
                       std::optional<PresetChange> presetChange, const QString& text);
    void write(const std::vector<float>& values);

    Document& m_document;
    std::shared_ptr<PaintedMap> m_map;
    std::optional<PresetChange> m_presetChange;
    std::vector<std::uint32_t> m_texels;  // y * width + x
    std::vector<float> m_before, m_after; // channels per texel
    QRect m_region;                       // around m_texels
    bool m_applied = true;
};

} // namespace furstudio
