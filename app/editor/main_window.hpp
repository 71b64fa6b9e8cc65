#pragma once
// The editor's main window: the viewport in the middle, the parameter,
// preset library and history docks, the File/Edit/View menus, the status
// bar and drag-and-drop. What the file actions do is the
// DocumentController's; the window lays out, forwards and shows.
#include "document_controller.hpp"

#include <QMainWindow>
#include <map>
#include <memory>

class QLabel;
class QMenu;
class QTimer;

namespace furstudio {

class BrushBar;
class BrushTool;
class LightingPanel;
class SceneBar;
class OutlinePanel;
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

    bool saveScreenshot(const QString& path = {});
    // Scene files (docs/scene-format.md; scene_files.cpp): everything around
    // the preset kept in one .furscene. Each returns false after showing an
    // error (or when the user cancels), the window as it was.
    bool openScene(const QString& path, bool askUnsaved = true);
    bool saveSceneAs(const QString& path = {});
    bool newScene();
    // glTF (docs/gltf-extension.md; gltf_files.cpp): the preset on the mesh
    // as shown, its fur parts and scale, as a .glb with FURSTUDIO_shell_fur;
    // and a mesh imported with the fur it carries (its preset opened
    // untitled, its parts and scale applied) unless `takeFur` is false.
    bool exportGltf(const QString& path = {});
    bool importMesh(const QString& shapeOrPath, bool takeFur = true);

    DocumentController& controller() { return *m_controller; }
    Viewport* viewport() const { return m_viewport; }
    ParameterPanel* panel() const { return m_panel; }
    LightingPanel* lighting() const { return m_lighting; }
    BrushBar* brushBar() const { return m_brushBar; }
    BrushTool* brush() const { return m_brush; }
    SceneBar* sceneBar() const { return m_sceneBar; }
    OutlinePanel* outline() const { return m_outline; }
    PresetLibrary* library() const { return m_library; }
    QAction* action(const QString& name) const; // "open", "save", "undo", "mesh.sphere", ...

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    // The stage and the parts without fur as the user set them: shown,
    // drawn and remembered in the settings.
    void applyStage(const fur::Stage& stage);
    void applyBareParts(const std::vector<std::uint32_t>& bare);
    void createActions();
    void createMenus();
    void createDocks();
    void connectController();
    QAction* addAction(const QString& name, const QString& text, const QKeySequence& shortcut = {});
    void documentChanged();
    void updateTitle();
    void updateStatus();
    void updateRecentMenu();
    void showError(const QString& title, const QString& message);

    Prompter& m_prompter;
    Options m_options;
    // Not a child QObject: it must go before the child widgets do, so that
    // nothing they send on their way out reaches a window half destroyed.
    std::unique_ptr<DocumentController> m_controller;
    Viewport* m_viewport = nullptr;
    ParameterPanel* m_panel = nullptr;
    LightingPanel* m_lighting = nullptr;
    BrushBar* m_brushBar = nullptr;
    BrushTool* m_brush = nullptr;
    QTimer* m_thumbnailRefresh = nullptr; // painted maps' thumbnails, once painting pauses
    SceneBar* m_sceneBar = nullptr;
    OutlinePanel* m_outline = nullptr;
    PresetLibrary* m_library = nullptr;
    std::map<QString, QAction*> m_actions;
    QMenu* m_recentMenu = nullptr;
    QLabel* m_frameLabel = nullptr;
    QLabel* m_shellLabel = nullptr;
    QLabel* m_triangleLabel = nullptr;
    QLabel* m_rendererLabel = nullptr;
    QString m_lastRenderError;
};

} // namespace furstudio
