// The window's file actions: presets, meshes, export, screenshots, recent
// files, drag-and-drop, texture file watching and crash recovery.
#include "main_window.hpp"

#include "parameter_panel.hpp"
#include "preset_library.hpp"
#include "prompter.hpp"
#include "texture_slot_editor.hpp"
#include "viewport.hpp"

#include <fur/mesh/shapes.hpp>
#include <fur/preset/builtin_presets.hpp>
#include <fur/preset/preset_export.hpp>
#include <fur/preset/preset_io.hpp>
#include <fur/preset/sources.hpp>

#include <QAction>
#include <QCloseEvent>
#include <QDir>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileInfo>
#include <QMenu>
#include <QMimeData>
#include <QSettings>
#include <QStatusBar>

namespace furstudio {

namespace {
constexpr int kMaxRecentFiles = 8;

bool isMeshFile(const QString& path)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    return suffix == "gltf" || suffix == "glb";
}
} // namespace

bool MainWindow::maybeSave()
{
    if (!m_document.isModified())
        return true;
    switch (m_prompter.askToSave(this, m_document.displayName())) {
    case SaveChoice::Save:
        return save();
    case SaveChoice::Discard:
        return true;
    case SaveChoice::Cancel:
        break;
    }
    return false;
}

bool MainWindow::openPreset(const QString& builtinOrPath)
{
    fur::PresetSource source;
    try {
        // Everything is read and checked before the current document is touched.
        source = fur::loadPresetByNameOrFile(builtinOrPath.toStdString());
        loadTextures(source.preset, QString::fromStdString(source.path));
    } catch (const std::exception& e) {
        showError(tr("Cannot open preset"), QString::fromUtf8(e.what()));
        return false;
    }
    if (!maybeSave())
        return false;
    const QString path =
        source.path.empty() ? QString() : QFileInfo(QString::fromStdString(source.path)).absoluteFilePath();
    m_document.reset(source.preset, path);
    if (!path.isEmpty())
        addRecentFile(path);
    statusBar()->showMessage(tr("Opened %1").arg(m_document.displayName()), 5000);
    return true;
}

bool MainWindow::newFromBuiltin(const QString& id)
{
    const auto preset = fur::findBuiltinPreset(id.toStdString());
    if (!preset) {
        showError(tr("New preset"), tr("There is no built-in preset \"%1\"").arg(id));
        return false;
    }
    if (!maybeSave())
        return false;
    m_document.reset(*preset, QString());
    return true;
}

bool MainWindow::importMesh(const QString& shapeOrPath)
{
    fur::ImportedMesh imported;
    try {
        imported = fur::loadMeshByNameOrFile(shapeOrPath.toStdString());
    } catch (const std::exception& e) {
        showError(tr("Cannot import mesh"), QString::fromUtf8(e.what()));
        return false;
    }
    const bool builtin = fur::isBuiltinShapeName(shapeOrPath.toStdString());
    m_meshSource = builtin ? shapeOrPath : QFileInfo(shapeOrPath).absoluteFilePath();
    m_viewport->setMesh(imported.mesh, shapeOrPath == "box");
    for (const std::string& shape : fur::builtinShapeNames())
        m_actions["mesh." + QString::fromStdString(shape)]->setChecked(QString::fromStdString(shape) ==
                                                                       shapeOrPath);
    QString message = tr("Mesh %1: %2 triangles")
                          .arg(QFileInfo(shapeOrPath).fileName())
                          .arg(imported.mesh.indices.size() / 3);
    for (const std::string& w : imported.warnings)
        message += " · " + QString::fromStdString(w);
    statusBar()->showMessage(message, 10000);
    return true;
}

bool MainWindow::writePreset(const fur::Preset& preset, const QString& path)
{
    try {
        fur::savePresetFile(preset, path.toStdString());
    } catch (const std::exception& e) {
        showError(tr("Cannot save preset"), QString::fromUtf8(e.what()));
        return false;
    }
    m_recovery.remove();
    addRecentFile(path);
    statusBar()->showMessage(tr("Saved %1").arg(path), 5000);
    return true;
}

bool MainWindow::save()
{
    if (m_document.path().isEmpty())
        return saveAs();
    if (!writePreset(m_document.preset(), m_document.path()))
        return false;
    m_document.markSaved(m_document.path());
    return true;
}

bool MainWindow::saveAs(const QString& requested)
{
    QString path = requested;
    if (path.isEmpty()) {
        const QString suggestion =
            QDir(m_library->userFolder())
                .filePath(QString::fromStdString(fur::fileSafeName(m_document.preset().name)) + ".json");
        path = m_prompter.saveFile(this, tr("Save Preset As"), suggestion, tr("Fur presets (*.json)"));
        if (path.isEmpty())
            return false;
    }
    if (QFileInfo(path).suffix().isEmpty())
        path += ".json";
    path = QFileInfo(path).absoluteFilePath();
    QDir().mkpath(QFileInfo(path).absolutePath());
    // Relative texture paths must still name the same files from the new folder.
    const fur::Preset rebased =
        fur::rebasePresetFiles(m_document.preset(), m_document.path().toStdString(), path.toStdString());
    if (!writePreset(rebased, path))
        return false;
    if (rebased == m_document.preset())
        m_document.markSaved(path);
    else
        m_document.reset(rebased, path); // the history holds paths relative to the old folder
    return true;
}

bool MainWindow::exportBundle(const QString& requested)
{
    QString folder = requested;
    if (folder.isEmpty()) {
        folder = m_prompter.chooseFolder(this, tr("Export preset bundle to"), QDir::homePath());
        if (folder.isEmpty())
            return false;
    }
    try {
        const fur::ExportResult result = fur::exportPresetBundle(
            m_document.preset(), m_document.path().toStdString(), folder.toStdString());
        statusBar()->showMessage(tr("Exported %1 (%2 files)")
                                     .arg(QString::fromStdString(result.presetFile))
                                     .arg(result.files.size()),
                                 10000);
    } catch (const std::exception& e) {
        showError(tr("Cannot export preset"), QString::fromUtf8(e.what()));
        return false;
    }
    return true;
}

bool MainWindow::saveScreenshot(const QString& requested)
{
    QString path = requested;
    if (path.isEmpty()) {
        path = m_prompter.saveFile(this, tr("Save Screenshot"), "fur.png", tr("PNG images (*.png)"));
        if (path.isEmpty())
            return false;
    }
    const QImage image = m_viewport->grabFramebuffer();
    if (image.isNull() || !image.save(path)) {
        showError(tr("Cannot save screenshot"), tr("%1: the image could not be written").arg(path));
        return false;
    }
    statusBar()->showMessage(tr("Saved %1").arg(path), 5000);
    return true;
}

QStringList MainWindow::recentFiles() const
{
    return QSettings().value("recentFiles").toStringList();
}

void MainWindow::addRecentFile(const QString& path)
{
    QStringList files = recentFiles();
    files.removeAll(path);
    files.prepend(path);
    while (files.size() > kMaxRecentFiles)
        files.removeLast();
    QSettings().setValue("recentFiles", files);
    updateRecentMenu();
}

void MainWindow::updateRecentMenu()
{
    m_recentMenu->clear();
    const QStringList files = recentFiles();
    for (const QString& file : files)
        connect(m_recentMenu->addAction(QFileInfo(file).fileName()), &QAction::triggered, this,
                [this, file] { openPreset(file); });
    m_recentMenu->setEnabled(!files.isEmpty());
}

void MainWindow::watchTextureFiles()
{
    QStringList wanted;
    const fur::TextureSettings& t = m_document.preset().textures;
    for (const fur::TextureSlot* slot : {&t.diffuse, &t.alpha, &t.length})
        if (slot->kind == fur::TextureSlot::Kind::File)
            wanted << QString::fromStdString(
                fur::resolvePresetRelativePath(slot->file, m_document.path().toStdString()));
    const QStringList watched = m_textureWatcher.files();
    for (const QString& file : watched)
        if (!wanted.contains(file))
            m_textureWatcher.removePath(file);
    for (const QString& file : wanted)
        if (!watched.contains(file) && QFileInfo::exists(file))
            m_textureWatcher.addPath(file);
}

void MainWindow::textureFileChanged(const QString& path)
{
    // Many programs save by writing a new file and renaming it over the old
    // one, which ends the watch: watch the path again once it is back.
    QTimer::singleShot(100, this, [this, path] {
        if (QFileInfo::exists(path) && !m_textureWatcher.files().contains(path))
            m_textureWatcher.addPath(path);
        reloadTextures();
    });
}

void MainWindow::autosaveNow()
{
    try {
        if (m_document.isModified())
            m_recovery.save(m_document.preset(), m_document.path());
        else
            m_recovery.remove();
    } catch (const std::exception& e) {
        statusBar()->showMessage(tr("Autosave failed: %1").arg(QString::fromUtf8(e.what())), 10000);
    }
}

void MainWindow::offerRecovery()
{
    std::optional<RecoveredDocument> recovered;
    try {
        recovered = m_recovery.load();
    } catch (const std::exception& e) {
        showError(tr("Cannot recover"), QString::fromUtf8(e.what()));
        m_recovery.remove();
        return;
    }
    if (!recovered)
        return;
    const QString what = recovered->originalPath.isEmpty() ? QString::fromStdString(recovered->preset.name)
                                                           : recovered->originalPath;
    if (m_prompter.askToRestore(
            this, tr("Fur Studio did not close normally. Restore the unsaved changes to %1?").arg(what))) {
        m_document.reset(recovered->preset, recovered->originalPath, true);
        statusBar()->showMessage(tr("Restored unsaved changes to %1").arg(what), 10000);
    } else {
        m_recovery.remove();
    }
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    m_recovery.remove();
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event)
{
    const QList<QUrl> urls = event->mimeData()->urls();
    if (urls.size() != 1 || !urls.front().isLocalFile())
        return;
    const QString path = urls.front().toLocalFile();
    if (isMeshFile(path) || QFileInfo(path).suffix().toLower() == "json")
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event)
{
    const QString path = event->mimeData()->urls().front().toLocalFile();
    event->acceptProposedAction();
    // Act after the drop returns: a dialog inside the drag loop misbehaves.
    QTimer::singleShot(0, this, [this, path] {
        if (isMeshFile(path))
            importMesh(path);
        else
            openPreset(path);
    });
}

} // namespace furstudio
