#include "dialog_folders.hpp"

#include <QDir>
#include <QFileInfo>
#include <QSettings>

namespace furstudio {

namespace {
const char* const kLastFolderKey = "dialogs/lastFolder";
}

QString dialogStart(const QString& suggestion)
{
    const QString last = QSettings().value(kLastFolderKey, QDir::homePath()).toString();
    if (suggestion.isEmpty())
        return last;
    return QFileInfo(suggestion).isAbsolute() ? suggestion : QDir(last).filePath(suggestion);
}

void rememberDialogChoice(const QString& chosen, bool isFolder)
{
    if (chosen.isEmpty())
        return;
    QSettings().setValue(kLastFolderKey,
                         isFolder ? QFileInfo(chosen).absoluteFilePath() : QFileInfo(chosen).absolutePath());
}

} // namespace furstudio
