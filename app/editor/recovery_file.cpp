#include "recovery_file.hpp"

#include <fur/base/atomic_file.hpp>
#include <fur/preset/preset_io.hpp>

#include <QDir>
#include <QFile>
#include <QStandardPaths>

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

void RecoveryFile::save(const fur::Preset& preset, const QString& originalPath)
{
    QDir().mkpath(m_folder);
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
}

} // namespace furstudio
