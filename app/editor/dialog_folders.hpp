#pragma once
// Where the file dialogs start: in the folder of the last file or folder the
// user chose in any of them (remembered in the settings across runs), else
// the home folder. DialogPrompter asks and tells these.

#include <QString>

namespace furstudio {

// A dialog's start for `suggestion`: a relative file name (a suggested
// "Leopard.json") in the last folder, an absolute path as it is, nothing
// the last folder itself.
QString dialogStart(const QString& suggestion = {});
// After a dialog: the folder of the file (or the folder) chosen becomes
// the last folder; an empty choice (cancelled) changes nothing.
void rememberDialogChoice(const QString& chosen, bool isFolder);

} // namespace furstudio
