#pragma once
// Autosave for crash recovery: the open document's preset, written
// atomically beside a note of the file it belongs to and the maps painted
// in it (16-bit PNGs). Removed on a clean exit; found on the next start, it
// means the last session ended abruptly.
#include "painted_map.hpp"

#include <fur/preset/preset.hpp>

#include <QString>
#include <memory>
#include <optional>
#include <vector>

namespace furstudio {

struct RecoveredDocument {
    fur::Preset preset;
    QString originalPath;                             // the document's file, empty if it was never saved
    std::vector<std::shared_ptr<PaintedMap>> painted; // as the preset's slots name them
};

class RecoveryFile {
public:
    // In `folder` (by default the application's data folder).
    explicit RecoveryFile(QString folder = {});

    void save(const fur::Preset& preset, const QString& originalPath,
              const std::vector<std::shared_ptr<PaintedMap>>& painted = {});
    // Nothing when there is no recovery file; throws fur::Error when it is unreadable.
    std::optional<RecoveredDocument> load() const;
    bool exists() const;
    void remove();
    QString presetPath() const;

private:
    QString m_folder;
};

} // namespace furstudio
