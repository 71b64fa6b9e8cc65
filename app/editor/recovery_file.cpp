#include "recovery_file.hpp"

#include <fur/base/atomic_file.hpp>
#include <fur/image/image_io.hpp>
#include <fur/preset/preset_io.hpp>

#include <QDir>
#include <QFile>
#include <QStandardPaths>
#include <algorithm>

namespace furstudio {

RecoveryFile::RecoveryFile(QString folder) : m_folder(std::move(folder))
{
    if (m_folder.isEmpty())
        m_folder = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
}

QString RecoveryFile::presetPath() const
{
    return QDir(m_folder).filePath(QStringLiteral("recovery.json"));
}

static QString sourceNotePath(const QString& folder)
{
    return QDir(folder).filePath(QStringLiteral("recovery-source.txt"));
}

static QString paintedMapPath(const QString& folder, PaintableMap which)
{
    return QDir(folder).filePath(QStringLiteral("recovery-%1.png").arg(paintedSlotName(which)));
}

// The name the map had in its preset's slot: a map is adopted only by a
// slot of that name (a crash between the map and the preset leaves an
// older preset, whose slot may name another file).
static QString paintedNamePath(const QString& folder, PaintableMap which)
{
    return QDir(folder).filePath(QStringLiteral("recovery-%1.txt").arg(paintedSlotName(which)));
}

void RecoveryFile::save(const fur::Preset& preset, const QString& originalPath,
                        const std::vector<std::shared_ptr<PaintedMap>>& painted)
{
    QDir().mkpath(m_folder);
    // The maps before the preset that names them.
    for (const PaintableMap which : {PaintableMap::Length, PaintableMap::Direction}) {
        const auto map = std::find_if(painted.begin(), painted.end(),
                                      [which](const auto& m) { return m->which == which; });
        if (map == painted.end()) {
            QFile::remove(paintedNamePath(m_folder, which));
            QFile::remove(paintedMapPath(m_folder, which));
        } else {
            fur::writeFileAtomically(paintedNamePath(m_folder, which).toStdString(), (*map)->file);
            fur::writePng16((*map)->image, paintedMapPath(m_folder, which).toStdString());
        }
    }
    // The note first: a crash between the two writes leaves a preset with
    // the older note, never a note without a preset.
    fur::writeFileAtomically(sourceNotePath(m_folder).toStdString(), originalPath.toStdString());
    fur::savePresetFile(preset, presetPath().toStdString());
}

std::optional<RecoveredDocument> RecoveryFile::load() const
{
    if (!exists())
        return std::nullopt;
    RecoveredDocument doc;
    doc.preset = fur::loadPresetFile(presetPath().toStdString());
    QFile note(sourceNotePath(m_folder));
    if (note.open(QIODevice::ReadOnly))
        doc.originalPath = QString::fromUtf8(note.readAll());
    for (const PaintableMap which : {PaintableMap::Length, PaintableMap::Direction}) {
        const QString file = paintedMapPath(m_folder, which);
        const fur::TextureSlot& slot = paintedSlot(doc.preset, which);
        QFile name(paintedNamePath(m_folder, which));
        if (!QFile::exists(file) || slot.kind != fur::TextureSlot::Kind::File ||
            !name.open(QIODevice::ReadOnly) || name.readAll().toStdString() != slot.file)
            continue;
        auto map = std::make_shared<PaintedMap>();
        map->which = which;
        map->file = slot.file;
        map->image = fur::keepChannels(fur::loadImage(file.toStdString()).image,
                                       which == PaintableMap::Length ? 1 : 2);
        map->image.highDynamicRange = true;
        doc.painted.push_back(std::move(map));
    }
    return doc;
}

bool RecoveryFile::exists() const
{
    return QFile::exists(presetPath());
}

void RecoveryFile::remove()
{
    QFile::remove(presetPath());
    QFile::remove(sourceNotePath(m_folder));
    for (const PaintableMap which : {PaintableMap::Length, PaintableMap::Direction}) {
        QFile::remove(paintedMapPath(m_folder, which));
        QFile::remove(paintedNamePath(m_folder, which));
    }
}

} // namespace furstudio
