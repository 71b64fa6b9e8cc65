#pragma once
// The editor's main window: the viewport in the middle, the parameter,
// preset library and history docks, the File/Edit/View menus, the status
// bar, drag-and-drop, recent files and crash recovery. Every load is
// checked completely before anything changes, so a bad file leaves the
// document, the mesh and the viewport as they were.
#include "document.hpp"
#include "recovery_file.hpp"

#include <fur/texture/texture_cache.hpp>

#include <QFileSystemWatcher>
#include <QMainWindow>
#include <QTimer>
#include <map>
#include <optional>

class QLabel;
class QMenu;

namespace furstudio {

class ParameterPanel;
class PresetLibrary;
class Prompter;
class Viewport;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    struct Options {
        QString recoveryFolder;   // empty: the application data folder
        QString userPresetFolder; // empty: from the settings, else <app data>/presets
        int autosaveSeconds = 30;
    };

    MainWindow(Prompter& prompter, Options options, QWidget* parent = nullptr);
    ~MainWindow() override;

    // Each returns false after showing an error (or when the user cancels),
    // with nothing changed.
    bool openPreset(const QString& builtinOrPath); // a built-in's id or name, or a preset file
    bool newFromBuiltin(const QString& id);
    bool importMesh(const QString& shapeOrPath); // "box", "sphere", ... or a .gltf/.glb
    bool save();
    bool saveAs(const QString& path = {});
    bool exportBundle(const QString& folder = {});
    bool saveScreenshot(const QString& path = {});
    // The one way a parameter changes: validated like a preset file, its
    // textures loaded, then one undo step.
    bool applyEdit(const fur::Preset& preset, const QString& description, const QString& key,
                   bool continuing);
    // Asks whether to restore the autosave a crashed session left.
    void offerRecovery();
    void autosaveNow();

    Document& document() { return m_document; }
    Viewport* viewport() const { return m_viewport; }
    ParameterPanel* panel() const { return m_panel; }
    PresetLibrary* library() const { return m_library; }
    QAction* action(const QString& name) const; // "open", "save", "undo", "mesh.sphere", ...
    const QString& meshSource() const { return m_meshSource; }
    const fur::MaterialTextures& textures() const { return m_textures; }
    QStringList recentFiles() const;

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void createActions();
    void createMenus();
    void createDocks();
    QAction* addAction(const QString& name, const QString& text, const QKeySequence& shortcut = {});
    bool maybeSave();
    // Writes `preset` to `path` atomically; on success the recovery file goes
    // and the path becomes a recent file. The caller updates the document.
    bool writePreset(const fur::Preset& preset, const QString& path);
    void documentChanged();
    void updateTitle();
    void updateStatus();
    void reloadTextures();
    void textureFileChanged(const QString& path);
    void watchTextureFiles();
    void addRecentFile(const QString& path);
    void updateRecentMenu();
    void showError(const QString& title, const QString& message);
    fur::MaterialTextures loadTextures(const fur::Preset& preset, const QString& presetPath);

    Prompter& m_prompter;
    Options m_options;
    Document m_document;
    RecoveryFile m_recovery;
    Viewport* m_viewport = nullptr;
    ParameterPanel* m_panel = nullptr;
    PresetLibrary* m_library = nullptr;
    std::map<QString, QAction*> m_actions;
    QMenu* m_recentMenu = nullptr;
    QLabel* m_frameLabel = nullptr;
    QLabel* m_shellLabel = nullptr;
    QLabel* m_triangleLabel = nullptr;
    QLabel* m_rendererLabel = nullptr;

    fur::TextureCache m_textureCache;
    fur::MaterialTextures m_textures;
    std::optional<fur::TextureSettings> m_texturesFor; // what m_textures was made from
    QString m_texturesPath;
    QFileSystemWatcher m_textureWatcher;
    QString m_meshSource = QStringLiteral("box");
    QString m_lastRenderError;
    QTimer m_autosaveTimer;
};

} // namespace furstudio
