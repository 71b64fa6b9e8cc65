#pragma once
// Autosave for crash recovery: the open document's preset, written
// atomically beside a note of the file it belongs to. Removed on a clean
// exit; found on the next start, it means the last session ended abruptly.
#include <fur/preset/preset.hpp>

#include <QString>
#include <optional>

namespace furstudio {

struct RecoveredDocument {
    fur::Preset preset;
    QString originalPath; // the document's file, empty if it was never saved
};

class RecoveryFile {
public:
    // In `folder` (by default the application's data folder).
    explicit RecoveryFile(QString folder = {});

    void save(const fur::Preset& preset, const QString& originalPath);
    // Nothing when there is no recovery file; throws fur::Error when it is unreadable.
    std::optional<RecoveredDocument> load() const;
    bool exists() const;
    void remove();
    QString presetPath() const;

private:
    QString m_folder;
};

} // namespace furstudio
