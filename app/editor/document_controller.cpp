#include "document_controller.hpp"

#include "plain_words.hpp"
#include "prompter.hpp"

#include <fur/image/image_io.hpp>
#include <fur/material/preset_export.hpp>
#include <fur/preset/builtin_presets.hpp>
#include <fur/preset/preset_fields.hpp>
#include <fur/preset/preset_io.hpp>
#include <fur/sources/sources.hpp>

#include <QDir>
#include <QFileInfo>
#include <QSettings>
#include <algorithm>

namespace furstudio {

namespace {

constexpr int kMaxRecentFiles = 8;

// Whether two texture settings name the same images (UV tiling, offset and
// mipmaps are uniforms and sampler state: no load).
bool sameTextureSources(const fur::TextureSettings& a, const fur::TextureSettings& b)
{
    return a.diffuse == b.diffuse && a.alpha == b.alpha && a.length == b.length && a.direction == b.direction;
}

} // namespace

DocumentController::DocumentController(Prompter& prompter, QWidget* dialogParent, Options options,
                                       std::function<QString()> saveFolder)
    : m_prompter(prompter), m_dialogParent(dialogParent), m_options(std::move(options)),
      m_saveFolder(std::move(saveFolder)), m_recovery(m_options.recoveryFolder)
{
    connect(&m_document, &Document::presetChanged, this, &DocumentController::presetChanged);
    connect(&m_textureWatcher, &QFileSystemWatcher::fileChanged, this,
            &DocumentController::textureFileChanged);
    m_autosaveTimer.setInterval(std::max(m_options.autosaveSeconds, 1) * 1000);
    connect(&m_autosaveTimer, &QTimer::timeout, this, &DocumentController::autosaveNow);
    m_autosaveTimer.start();
}

void DocumentController::showError(const QString& title, const QString& message)
{
    emit this->message(message, 10000);
    m_prompter.showError(m_dialogParent, title, message);
}

fur::MaterialTextures DocumentController::loadTextures(const fur::Preset& preset, const QString& presetPath)
{
    return m_textureCache.loadMaterial(preset.textures, presetPath.toStdString(), m_maxTextureSize);
}

fur::MaterialTextures DocumentController::loadDocumentTextures(const fur::Preset& preset)
{
    const auto& maps = m_document.paintedMaps();
    const std::shared_ptr<PaintedMap> length = findPaintedMap(maps, preset, PaintableMap::Length);
    const std::shared_ptr<PaintedMap> direction = findPaintedMap(maps, preset, PaintableMap::Direction);
    fur::Preset unpainted = preset;
    if (length)
        unpainted.textures.length = {};
    if (direction)
        unpainted.textures.direction = {};
    fur::MaterialTextures textures = loadTextures(unpainted, m_document.path());
    if (length)
        textures.length = length->image;
    if (direction)
        textures.direction = direction->image;
    return textures;
}

std::shared_ptr<PaintedMap>
DocumentController::beginPainting(PaintableMap which, std::optional<PaintStrokeCommand::PresetChange>& change)
{
    change.reset();
    if (std::shared_ptr<PaintedMap> map = m_document.paintedMap(which))
        return map;
    const fur::Preset& preset = m_document.preset();
    const fur::Image& shown = which == PaintableMap::Length ? m_textures.length : m_textures.direction;
    auto map = std::make_shared<PaintedMap>();
    map->which = which;
    // A name no other map of this document has: undo can bring back a slot
    // that names an earlier map, and the name must find that one.
    const std::string base = paintedFileName(m_document.path(), preset, which);
    map->file = base;
    for (int n = 2; std::any_of(m_document.paintedMaps().begin(), m_document.paintedMaps().end(),
                                [&](const auto& m) { return m->file == map->file; });
         ++n)
        map->file = base.substr(0, base.size() - 4) + "-" + std::to_string(n) + ".png";
    map->image = startingMap(preset, which, shown, m_maxTextureSize);
    if (which == PaintableMap::Length && preset.length.source == fur::LengthSource::Texture &&
        preset.length.mapSpace == fur::LengthMapSpace::Tiled && preset.textures.tilesBySize())
        emit message(tr("The length map is tiled by real size: the painted map starts from full length"),
                     10000);
    if (which == PaintableMap::Length && preset.length.source == fur::LengthSource::Vertex)
        emit message(tr("The painted length map replaces the mesh's per-vertex lengths (Length ▸ Source)"),
                     10000);
    m_document.addPaintedMap(map);
    change = PaintStrokeCommand::PresetChange{preset, withPaintedMap(preset, which, map->file)};
    m_document.setFromHistory(change->after);
    return map;
}

void DocumentController::abandonPainting(const std::shared_ptr<PaintedMap>& map,
                                         const std::optional<PaintStrokeCommand::PresetChange>& change)
{
    if (!change)
        return; // the map was there before the stroke
    m_document.setFromHistory(change->before);
    m_document.removePaintedMap(map);
}

bool DocumentController::maybeSave()
{
    if (!m_document.isModified())
        return true;
    switch (m_prompter.askToSave(m_dialogParent, m_document.displayName())) {
    case SaveChoice::Save:
        return save();
    case SaveChoice::Discard:
        return true;
    case SaveChoice::Cancel:
        break;
    }
    return false;
}

void DocumentController::closed()
{
    m_recovery.remove();
}

bool DocumentController::openPreset(const QString& builtinOrPath, Unsaved unsaved)
{
    fur::PresetSource source;
    try {
        // Everything is read and checked before the current document is touched.
        source = fur::loadPresetByNameOrFile(builtinOrPath.toStdString());
        loadTextures(source.preset, QString::fromStdString(source.path));
    } catch (const std::exception& e) {
        const QString detail = QString::fromUtf8(e.what());
        showError(tr("Cannot open preset"), inPlainWords(plainPresetProblem(detail), detail));
        return false;
    }
    if (unsaved == Unsaved::Ask && !maybeSave())
        return false;
    const QString path =
        source.path.empty() ? QString() : QFileInfo(QString::fromStdString(source.path)).absoluteFilePath();
    m_document.reset(source.preset, path);
    if (!path.isEmpty())
        addRecentFile(path);
    emit message(tr("Opened %1").arg(m_document.displayName()), 5000);
    return true;
}

bool DocumentController::newFromBuiltin(const QString& id)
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

bool DocumentController::openUntitled(const fur::Preset& preset, const QString& source, Unsaved unsaved)
{
    try {
        fur::validatePreset(preset, source.toStdString());
        loadTextures(preset, QString());
    } catch (const std::exception& e) {
        const QString detail = QString::fromUtf8(e.what());
        showError(tr("Cannot open preset"), inPlainWords(plainPresetProblem(detail), detail));
        return false;
    }
    if (unsaved == Unsaved::Ask && !maybeSave())
        return false;
    m_document.reset(preset, QString());
    return true;
}

bool DocumentController::importMesh(const QString& shapeOrPath)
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
    emit meshImported(imported, shapeOrPath);
    QString text = tr("Mesh %1: %2 triangles")
                       .arg(QFileInfo(shapeOrPath).fileName())
                       .arg(imported.mesh.indices.size() / 3);
    for (const std::string& w : imported.warnings)
        text += " · " + QString::fromStdString(w);
    emit message(text, 10000);
    return true;
}

bool DocumentController::writePreset(const fur::Preset& preset, const QString& path,
                                     const std::vector<std::shared_ptr<PaintedMap>>& painted)
{
    try {
        // The maps first: a preset on disk never names a map that is not.
        for (const std::shared_ptr<PaintedMap>& map : painted)
            fur::writePng16(map->image, fur::resolvePresetRelativePath(map->file, path.toStdString()));
        fur::savePresetFile(preset, path.toStdString());
    } catch (const std::exception& e) {
        showError(tr("Cannot save preset"), QString::fromUtf8(e.what()));
        return false;
    }
    m_recovery.remove();
    addRecentFile(path);
    emit message(tr("Saved %1").arg(path), 5000);
    return true;
}

bool DocumentController::save()
{
    if (m_document.path().isEmpty())
        return saveAs();
    if (!writePreset(m_document.preset(), m_document.path(), m_document.paintedMapsInUse()))
        return false;
    m_document.markSaved(m_document.path());
    return true;
}

bool DocumentController::saveAs(const QString& requested)
{
    QString path = requested;
    if (path.isEmpty()) {
        const QString suggestion =
            QDir(m_saveFolder())
                .filePath(QString::fromStdString(fur::fileSafeName(m_document.preset().name)) + ".json");
        path =
            m_prompter.saveFile(m_dialogParent, tr("Save Preset As"), suggestion, tr("Fur presets (*.json)"));
        if (path.isEmpty())
            return false;
    }
    if (QFileInfo(path).suffix().isEmpty())
        path += ".json";
    path = QFileInfo(path).absoluteFilePath();
    QDir().mkpath(QFileInfo(path).absolutePath());
    // Relative texture paths must still name the same files from the new
    // folder; the painted maps in use go with the preset, named after it;
    // a slot naming a painted map not in use keeps its name (the map is in
    // memory, written when a save finds it in use). The same rewrite goes
    // through every preset the history keeps, so saving never costs undo.
    const std::string from = m_document.path().toStdString(), to = path.toStdString();
    const fur::Preset current = m_document.preset();
    const fur::Preset rebased = fur::rebasePresetFiles(current, from, to);
    std::vector<Document::MapRename> renames;
    for (const std::shared_ptr<PaintedMap>& map : m_document.paintedMapsInUse())
        renames.push_back({map, paintedFileName(path, rebased, map->which)});
    const std::vector<std::shared_ptr<PaintedMap>> maps = m_document.paintedMaps();
    const auto rewrite = [from, to, renames, maps](const fur::Preset& preset) {
        fur::Preset out = fur::rebasePresetFiles(preset, from, to);
        for (const std::shared_ptr<PaintedMap>& map : maps)
            if (paintedSlot(preset, map->which).file == map->file) {
                const auto renamed = std::find_if(renames.begin(), renames.end(),
                                                  [&](const Document::MapRename& r) { return r.map == map; });
                paintedSlot(out, map->which).file = renamed != renames.end() ? renamed->file : map->file;
            }
        return out;
    };
    std::vector<std::shared_ptr<PaintedMap>> painted; // as written: the new names
    for (const Document::MapRename& rename : renames) {
        auto copy = std::make_shared<PaintedMap>(*rename.map);
        copy->file = rename.file;
        painted.push_back(std::move(copy));
    }
    if (!writePreset(rewrite(current), path, painted))
        return false;
    m_document.markSavedAs(path, rewrite, renames);
    return true;
}

bool DocumentController::exportBundle(const QString& requested)
{
    // A folder named after the document in the one chosen, the JSON named
    // like the document: my-wolf.json exports my-wolf/my-wolf.json.
    const QString name = m_document.path().isEmpty()
                             ? QString::fromStdString(fur::fileSafeName(m_document.preset().name))
                             : QFileInfo(m_document.path()).completeBaseName();
    QString parent = requested;
    if (parent.isEmpty()) {
        parent =
            m_prompter.chooseFolder(m_dialogParent, tr("Export Bundle: the folder to put %1/ in").arg(name),
                                    QString()); // where the last dialog ended
        if (parent.isEmpty())
            return false;
    }
    const QString folder = QDir(parent).filePath(name);
    try {
        // Painted maps as they are now, saved or not.
        fur::UnsavedSlotImages unsaved;
        if (const auto length = m_document.paintedMap(PaintableMap::Length))
            unsaved.length = &length->image;
        if (const auto direction = m_document.paintedMap(PaintableMap::Direction))
            unsaved.direction = &direction->image;
        const fur::ExportResult result =
            fur::exportPresetBundle(m_document.preset(), m_document.path().toStdString(),
                                    folder.toStdString(), unsaved, name.toStdString());
        emit message(tr("Exported the bundle to %1: %2 and %3 texture files")
                         .arg(folder, QFileInfo(QString::fromStdString(result.presetFile)).fileName())
                         .arg(result.files.size() - 1),
                     10000);
    } catch (const std::exception& e) {
        showError(tr("Cannot export preset"), QString::fromUtf8(e.what()));
        return false;
    }
    return true;
}

bool DocumentController::applyEdit(const fur::Preset& preset, const QString& description, const QString& key,
                                   bool continuing)
{
    try {
        // The same rules as a preset file (ranges, choices, and the ones
        // across fields), so the editor can never save what it cannot load.
        fur::validatePreset(preset, m_document.displayName().toStdString());
        // The images must load too; a slider elsewhere in the preset keeps them.
        if (!sameTextureSources(preset.textures, m_document.preset().textures))
            loadDocumentTextures(preset);
    } catch (const std::exception& e) {
        showError(tr("Cannot apply %1").arg(description), QString::fromUtf8(e.what()));
        emit editRefused();
        return false;
    }
    m_document.edit(preset, description, key, continuing);
    return true;
}

void DocumentController::presetChanged()
{
    const fur::Preset& preset = m_document.preset();
    if (!m_texturesFor || m_texturesPath != m_document.path() ||
        m_texturesPaintedRevision != m_document.paintedRevision() ||
        !sameTextureSources(preset.textures, *m_texturesFor))
        reloadTextures();
    watchTextureFiles();
}

void DocumentController::reloadTextures()
{
    const fur::Preset& preset = m_document.preset();
    try {
        m_textures = loadDocumentTextures(preset);
        m_texturesFor = preset.textures;
        m_texturesPath = m_document.path();
        m_texturesPaintedRevision = m_document.paintedRevision();
    } catch (const std::exception& e) {
        // E.g. a texture file deleted since: keep drawing the last good images.
        emit message(QString::fromUtf8(e.what()), 10000);
        return;
    }
    for (const std::string& w : m_textures.warnings)
        emit message(QString::fromStdString(w), 10000);
    emit texturesChanged(m_textures);
}

QStringList DocumentController::recentFiles() const
{
    return QSettings().value("recentFiles").toStringList();
}

void DocumentController::addRecentFile(const QString& path)
{
    QStringList files = recentFiles();
    files.removeAll(path);
    files.prepend(path);
    while (files.size() > kMaxRecentFiles)
        files.removeLast();
    QSettings().setValue("recentFiles", files);
    emit recentFilesChanged();
}

void DocumentController::watchTextureFiles()
{
    QStringList wanted;
    const fur::TextureSettings& t = m_document.preset().textures;
    // A painted map is the document's own, in memory: its file is what Save writes.
    std::vector<const fur::TextureSlot*> onDisk = {&t.diffuse, &t.alpha};
    if (!m_document.paintedMap(PaintableMap::Length))
        onDisk.push_back(&t.length);
    if (!m_document.paintedMap(PaintableMap::Direction))
        onDisk.push_back(&t.direction);
    for (const fur::TextureSlot* slot : onDisk)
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

void DocumentController::textureFileChanged(const QString& path)
{
    // Many programs save by writing a new file and renaming it over the old
    // one, which ends the watch: watch the path again once it is back.
    QTimer::singleShot(100, this, [this, path] {
        if (QFileInfo::exists(path) && !m_textureWatcher.files().contains(path))
            m_textureWatcher.addPath(path);
        reloadTextures();
    });
}

void DocumentController::autosaveNow()
{
    try {
        if (m_document.isModified())
            m_recovery.save(m_document.preset(), m_document.path(), m_document.paintedMapsInUse());
        else
            m_recovery.remove();
    } catch (const std::exception& e) {
        emit message(tr("Autosave failed: %1").arg(QString::fromUtf8(e.what())), 10000);
    }
}

void DocumentController::offerRecovery()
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
            m_dialogParent,
            tr("Fur Studio did not close normally. Restore the unsaved changes to %1?").arg(what))) {
        m_document.reset(recovered->preset, recovered->originalPath, true, recovered->painted);
        emit message(tr("Restored unsaved changes to %1").arg(what), 10000);
    } else {
        m_recovery.remove();
    }
}

} // namespace furstudio
