#pragma once
// The preset library dock: the built-in presets and the user's presets from
// a folder, each with a thumbnail rendered by the viewport's renderer.
// Double-click (or Enter) asks the window to open one.
#include <fur/preset/preset.hpp>

#include <QFileSystemWatcher>
#include <QTimer>
#include <QWidget>
#include <functional>

class QLabel;
class QLineEdit;
class QListWidget;
class QListWidgetItem;

namespace furstudio {

class PresetLibrary : public QWidget {
    Q_OBJECT
public:
    // Renders a thumbnail of a preset (whose relative files resolve against
    // `presetPath`); an empty image means "not now".
    using ThumbnailRenderer = std::function<QImage(const fur::Preset& preset, const QString& presetPath)>;

    explicit PresetLibrary(QWidget* parent = nullptr);

    void setThumbnailRenderer(ThumbnailRenderer renderer);
    void setUserFolder(const QString& folder);
    const QString& userFolder() const { return m_folder; }
    QListWidget* list() const { return m_list; }
    // Shows only the presets whose name holds `text` (any case); empty: all.
    QLineEdit* filter() const { return m_filter; }
    // An item's preset is lit (the hair model; the thumbnail carries a
    // "lit" or "unlit" badge); unknown until its thumbnail is made.
    static constexpr int kLitRole = Qt::UserRole + 2;
    void refresh();
    // True once every listed preset has its thumbnail.
    bool thumbnailsDone() const { return m_pending.isEmpty(); }

signals:
    void builtinRequested(const QString& id);
    void fileRequested(const QString& path);
    void chooseFolderRequested();

private:
    void renderNextThumbnail();

    void applyFilter();

    QListWidget* m_list;
    QLineEdit* m_filter;
    QLabel* m_folderLabel;
    QString m_folder;
    QFileSystemWatcher m_watcher;
    ThumbnailRenderer m_render;
    QList<QListWidgetItem*> m_pending;
    QTimer m_thumbnailTimer;
};

} // namespace furstudio
