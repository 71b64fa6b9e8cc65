#include "document.hpp"

#include "preset_edit_command.hpp"

#include <QFileInfo>
#include <algorithm>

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
    m_undo.push(new PresetEditCommand(*this, m_preset, next, description, key, continuing));
}

void Document::reset(const fur::Preset& preset, const QString& path, bool recovered,
                     std::vector<std::shared_ptr<PaintedMap>> keep)
{
    emit aboutToReset();
    m_undo.clear();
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
