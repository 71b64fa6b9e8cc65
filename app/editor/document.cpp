#include "document.hpp"

#include "preset_edit_command.hpp"

#include <QFileInfo>
#include <algorithm>
#include <memory>
#include <vector>

namespace furstudio {

Document::Document(QObject* parent) : QObject(parent)
{
    connect(&m_undo, &QUndoStack::cleanChanged, this, [this] { emit modifiedChanged(isModified()); });
}

QString Document::displayName() const
{
    if (!m_path.isEmpty())
        return QFileInfo(m_path).fileName();
    return tr("Untitled (%1)").arg(QString::fromStdString(m_preset.name));
}

void Document::edit(const fur::Preset& next, const QString& description, const QString& key, bool continuing)
{
    if (next == m_preset && !continuing)
        return;
    push(std::make_unique<PresetEditCommand>(*this, m_preset, next, description, key, continuing));
}

void Document::push(std::unique_ptr<HistoryStep> step)
{
    m_undo.push(step.release());
    keepHistoryWithinBudget();
}

namespace {

HistoryStep& stepAt(const QUndoStack& undo, int i)
{
    // Every step a Document pushes is a HistoryStep (edit, push).
    return *dynamic_cast<HistoryStep*>(const_cast<QUndoCommand*>(undo.command(i)));
}

} // namespace

std::size_t Document::historyBytes() const
{
    std::size_t total = 0;
    for (int i = 0; i < m_undo.count(); ++i)
        total += stepAt(m_undo, i).bytes();
    return total;
}

// QUndoStack cannot drop its oldest command, so the steps kept are moved to
// new steps that stand for them, already applied, and pushed onto the
// emptied stack in order; the saved state's place moves with them, or, when
// it was dropped, the document can no longer be undone back to clean.
void Document::keepHistoryWithinBudget()
{
    const int count = m_undo.count();
    std::size_t total = historyBytes();
    if (total <= m_historyBudget || count < 2)
        return;
    // A push leaves the index at the top: every step below is applied.
    Q_ASSERT(m_undo.index() == count);
    int first = 0;
    while (first < count - 1 && total > m_historyBudget)
        total -= stepAt(m_undo, first++).bytes();
    const int clean = m_undo.cleanIndex();
    std::vector<std::unique_ptr<HistoryStep>> kept;
    for (int i = first; i < count; ++i)
        kept.push_back(stepAt(m_undo, i).takeApplied());
    m_undo.clear();
    for (std::size_t j = 0; j < kept.size(); ++j) {
        if (clean - first == int(j))
            m_undo.setClean();
        m_undo.push(kept[j].release());
    }
    if (clean - first == int(kept.size()))
        m_undo.setClean();
    else if (clean < first)
        m_undo.resetClean();
    m_droppedSteps += first;
}

void Document::reset(const fur::Preset& preset, const QString& path, bool recovered,
                     std::vector<std::shared_ptr<PaintedMap>> keep)
{
    emit aboutToReset();
    m_undo.clear();
    m_droppedSteps = 0;
    m_painted = std::move(keep);
    ++m_paintedRevision;
    m_preset = preset;
    const bool pathDiffers = path != m_path;
    m_path = path;
    setRecovered(recovered);
    if (pathDiffers)
        emit pathChanged();
    emit presetChanged();
}

void Document::markSaved(const QString& path)
{
    const bool pathDiffers = path != m_path;
    m_path = path;
    m_undo.setClean();
    setRecovered(false);
    if (pathDiffers)
        emit pathChanged();
}

void Document::markSavedAs(const QString& path, const HistoryStep::PresetRewrite& rewrite,
                           const std::vector<MapRename>& renames)
{
    for (int i = 0; i < m_undo.count(); ++i)
        stepAt(m_undo, i).rewritePresets(rewrite);
    const fur::Preset rewritten = rewrite(m_preset);
    for (const MapRename& rename : renames)
        rename.map->file = rename.file;
    if (!renames.empty())
        ++m_paintedRevision;
    markSaved(path);
    if (rewritten != m_preset) {
        m_preset = rewritten;
        emit presetChanged();
    }
}

void Document::setFromHistory(const fur::Preset& preset)
{
    m_preset = preset;
    emit presetChanged();
}

std::shared_ptr<PaintedMap> Document::paintedMap(PaintableMap which) const
{
    return findPaintedMap(m_painted, m_preset, which);
}

std::vector<std::shared_ptr<PaintedMap>> Document::paintedMapsInUse() const
{
    std::vector<std::shared_ptr<PaintedMap>> maps;
    for (const PaintableMap which : {PaintableMap::Length, PaintableMap::Direction})
        if (std::shared_ptr<PaintedMap> map = paintedMap(which))
            maps.push_back(std::move(map));
    return maps;
}

void Document::addPaintedMap(std::shared_ptr<PaintedMap> map)
{
    m_painted.push_back(std::move(map));
    ++m_paintedRevision;
}

void Document::removePaintedMap(const std::shared_ptr<PaintedMap>& map)
{
    const auto it = std::find(m_painted.begin(), m_painted.end(), map);
    if (it == m_painted.end())
        return;
    m_painted.erase(it);
    ++m_paintedRevision;
}

void Document::setRecovered(bool recovered)
{
    const bool before = isModified();
    m_recovered = recovered;
    if (before != isModified())
        emit modifiedChanged(isModified());
}

} // namespace furstudio
