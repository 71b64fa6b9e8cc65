#pragma once
// What the editor does with files, apart from how it shows them: open and
// save presets (atomically), export bundles, import meshes, recent files,
// the textures a preset names (loaded through a bounded cache, files watched
// and reloaded when they change), crash recovery and autosave. Every load is
// checked completely before anything changes, so a bad file leaves the
// document, the mesh and the textures as they were. The window lays out the
// widgets and forwards its actions here; questions and errors go through
// the Prompter.
#include "document.hpp"
#include "paint_stroke_command.hpp"
#include "recovery_file.hpp"

#include <fur/material/texture_cache.hpp>
#include <fur/mesh/gltf_import.hpp>

#include <QFileSystemWatcher>
#include <QObject>
#include <QTimer>
#include <functional>
#include <optional>

class QWidget;

namespace furstudio {

class Prompter;

class DocumentController : public QObject {
    Q_OBJECT
public:
    struct Options {
        QString recoveryFolder; // empty: the application data folder
        int autosaveSeconds = 30;
    };

    // `dialogParent` parents the prompts; `saveFolder` suggests where Save As
    // puts a new preset (the library's folder).
    DocumentController(Prompter& prompter, QWidget* dialogParent, Options options,
                       std::function<QString()> saveFolder);

    // Each returns false after showing an error (or when the user cancels),
    // with nothing changed.
    // Whether unsaved changes were already asked about (File > Open asks
    // before its file dialog).
    enum class Unsaved { Ask, AlreadyAsked };
    // A built-in's id or name, or a preset file.
    bool openPreset(const QString& builtinOrPath, Unsaved unsaved = Unsaved::Ask);
    bool newFromBuiltin(const QString& id);
    // An untitled document holding `preset` (a scene file's embedded one;
    // its texture files absolute), named by `source` in messages.
    bool openUntitled(const fur::Preset& preset, const QString& source, Unsaved unsaved = Unsaved::Ask);
    bool importMesh(const QString& shapeOrPath); // "box", "sphere", ... or a .gltf/.glb
    bool save();
    bool saveAs(const QString& path = {});
    // The portable bundle (fur export's) in a folder named after the
    // document inside `parent` (asked for when empty), its JSON named like
    // the document.
    bool exportBundle(const QString& parent = {});
    // The one way a parameter changes: validated like a preset file, its
    // textures loaded, then one undo step.
    bool applyEdit(const fur::Preset& preset, const QString& description, const QString& key,
                   bool continuing);
    // Unsaved changes: asks to save them; false when the user cancels.
    bool maybeSave();
    // On a clean close: no recovery file is left.
    void closed();
    // Asks whether to restore the autosave a crashed session left.
    void offerRecovery();
    void autosaveNow();

    Document& document() { return m_document; }
    const QString& meshSource() const { return m_meshSource; }
    const fur::MaterialTextures& textures() const { return m_textures; }
    QStringList recentFiles() const;
    void addRecentFile(const QString& path); // a preset or a scene file
    // A preset's textures through the cache, downscaled to what the GL takes.
    fur::MaterialTextures loadTextures(const fur::Preset& preset, const QString& presetPath);
    // ... a version of the document's preset (`preset`, e.g. an edit of it):
    // the slots that name one of its painted maps take that map.
    fur::MaterialTextures loadDocumentTextures(const fur::Preset& preset);

    // The map a stroke paints into: the one the preset's slot names, or a
    // new one holding what the slot shows now, which the slot is then made
    // to name (painted_map.hpp) — that preset change is returned in
    // `change`, to be part of the stroke's undo step.
    std::shared_ptr<PaintedMap> beginPainting(PaintableMap which,
                                              std::optional<PaintStrokeCommand::PresetChange>& change);
    // A stroke that changed nothing: the slot goes back as it was, and a map
    // made for it goes.
    void abandonPainting(const std::shared_ptr<PaintedMap>& map,
                         const std::optional<PaintStrokeCommand::PresetChange>& change);
    void setMaxTextureSize(int size) { m_maxTextureSize = size; }

signals:
    void texturesChanged(const fur::MaterialTextures& textures);
    void meshImported(const fur::ImportedMesh& mesh, const QString& shapeOrPath);
    // An edit was refused: the controls show the document's preset again.
    void editRefused();
    void recentFilesChanged();
    void message(const QString& text, int milliseconds);

private:
    // Writes the painted maps `preset` names beside `path`, then `preset` to
    // `path`, each atomically; on success the recovery file goes and the path
    // becomes a recent file. The caller updates the document.
    bool writePreset(const fur::Preset& preset, const QString& path,
                     const std::vector<std::shared_ptr<PaintedMap>>& painted);
    void presetChanged();
    void reloadTextures();
    void textureFileChanged(const QString& path);
    void watchTextureFiles();
    void showError(const QString& title, const QString& message);

    Prompter& m_prompter;
    QWidget* m_dialogParent;
    Options m_options;
    std::function<QString()> m_saveFolder;
    Document m_document;
    RecoveryFile m_recovery;
    fur::TextureCache m_textureCache;
    fur::MaterialTextures m_textures;
    std::optional<fur::TextureSettings> m_texturesFor; // what m_textures was made from
    QString m_texturesPath;
    int m_texturesPaintedRevision = -1;
    QFileSystemWatcher m_textureWatcher;
    QString m_meshSource = QStringLiteral("box");
    QTimer m_autosaveTimer;
    int m_maxTextureSize = 16384;
};

} // namespace furstudio
