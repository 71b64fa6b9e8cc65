// The fur in and out of glTF in the editor (docs/gltf-extension.md): Export
// glTF writes what the viewport shows (the preset, the mesh, its fur parts
// and scale) as a .glb with FURSTUDIO_shell_fur; importing a mesh that
// carries fur opens that fur with it.
#include "main_window.hpp"

#include "document_controller.hpp"
#include "outline_panel.hpp"
#include "painted_map.hpp"
#include "prompter.hpp"
#include "scene_bar.hpp"
#include "viewport.hpp"

#include <fur/exchange/gltf_fur.hpp>
#include <fur/sources/sources.hpp>

#include <QFileInfo>
#include <QStatusBar>

namespace furstudio {

bool MainWindow::exportGltf(const QString& chosen)
{
    QString path = chosen;
    if (path.isEmpty()) {
        const QString name = m_controller->document().displayName();
        path = m_prompter.saveFile(this, tr("Export glTF"), name + ".glb", tr("glTF binary (*.glb)"));
        if (path.isEmpty())
            return false;
    }
    if (QFileInfo(path).suffix().isEmpty())
        path += ".glb";
    const Document& document = m_controller->document();
    try {
        fur::GltfFurExport options;
        options.mesh = m_controller->meshSource().toStdString();
        options.bareParts = m_viewport->bareParts();
        options.furScale = m_viewport->furScaleSetting();
        // Painted maps as they are now, saved or not, as the bundle export takes them.
        fur::UnsavedSlotImages unsaved;
        if (const auto length = document.paintedMap(PaintableMap::Length))
            unsaved.length = &length->image;
        if (const auto direction = document.paintedMap(PaintableMap::Direction))
            unsaved.direction = &direction->image;
        const fur::GltfFurExportResult result = fur::exportFurGltf(
            document.preset(), document.path().toStdString(), options, path.toStdString(), unsaved);
        QString text = tr("Exported %1: %2 on %n material(s)", nullptr, int(result.furredMaterials))
                           .arg(QFileInfo(path).fileName(), QString::fromStdString(document.preset().name));
        for (const std::string& w : result.warnings)
            text += " · " + QString::fromStdString(w);
        statusBar()->showMessage(text, 10000);
    } catch (const std::exception& e) {
        showError(tr("Cannot export glTF"), QString::fromUtf8(e.what()));
        return false;
    }
    return true;
}

bool MainWindow::importMesh(const QString& shapeOrPath, bool takeFur)
{
    if (!m_controller->importMesh(shapeOrPath))
        return false;
    if (!takeFur || fur::isBuiltinShapeName(shapeOrPath.toStdString()))
        return true;
    std::optional<fur::EmbeddedFur> fur;
    try {
        fur = fur::readEmbeddedFur(m_viewport->mesh(), shapeOrPath.toStdString());
    } catch (const std::exception& e) {
        // The mesh is in; its fur is not.
        showError(tr("Cannot open the fur in the mesh"), QString::fromUtf8(e.what()));
        return true;
    }
    if (!fur)
        return true;
    // The fur exported with the mesh, untitled: the user may keep the
    // preset they had (Cancel at the unsaved-changes question).
    if (!m_controller->openUntitled(fur->preset, shapeOrPath, DocumentController::Unsaved::Ask))
        return true;
    applyBareParts(fur->bareParts);
    m_sceneBar->setFurScale({fur::FurScale::Mode::Value, fur->furScale});
    QString text = tr("Opened the fur exported with %1: %2")
                       .arg(QFileInfo(shapeOrPath).fileName(), QString::fromStdString(fur->preset.name));
    for (const std::string& w : fur->warnings)
        text += " · " + QString::fromStdString(w);
    statusBar()->showMessage(text, 10000);
    return true;
}

} // namespace furstudio
