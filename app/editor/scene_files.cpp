// Scene files in the editor (docs/scene-format.md): the window's preset,
// mesh, fur parts and scale, clip, clocks, camera and stage kept in one
// .furscene, and opened again.

#include "document_controller.hpp"
#include "lighting_panel.hpp"
#include "main_window.hpp"
#include "outline_panel.hpp"
#include "prompter.hpp"
#include "scene_bar.hpp"
#include "viewport.hpp"

#include <fur/base/error.hpp>
#include <fur/mesh/fur_parts.hpp>
#include <fur/preset/preset_io.hpp>
#include <fur/render/fur_scale.hpp>
#include <fur/scene/scene_file.hpp>
#include <fur/sources/sources.hpp>

#include <QAction>
#include <QFileInfo>
#include <QStatusBar>

#include <algorithm>

#include <filesystem>

namespace furstudio {

namespace {

// The document's preset for a scene: by its file when that is saved and
// unchanged, else embedded with its texture files absolute (each must be on
// disk: a painted map not yet saved cannot be named).
void presetOf(DocumentController& c, fur::SceneFile& scene)
{
    const Document& doc = c.document();
    if (!doc.path().isEmpty() && !doc.isModified()) {
        scene.preset = QFileInfo(doc.path()).absoluteFilePath().toStdString();
        return;
    }
    fur::Preset preset = doc.preset();
    for (fur::TextureSlot* slot : {&preset.textures.diffuse, &preset.textures.alpha, &preset.textures.length,
                                   &preset.textures.direction}) {
        if (slot->kind != fur::TextureSlot::Kind::File)
            continue;
        const std::string file = doc.path().isEmpty()
                                     ? std::filesystem::absolute(slot->file).lexically_normal().string()
                                     : fur::resolvePresetRelativePath(slot->file, doc.path().toStdString());
        std::error_code ec;
        if (!std::filesystem::is_regular_file(file, ec))
            throw fur::Error::at(doc.displayName().toStdString(), slot->file,
                                 "the preset names a file that is not on disk yet (a painted map?): save the "
                                 "preset first");
        slot->file = file;
    }
    scene.embeddedPreset = preset;
    scene.preset.clear();
}

// The parts without fur by name: none when they are the mesh's default;
// else the bare parts' names, or the furred ones', whichever names exactly
// these parts (a name matches a node, mesh or material).
void partsOf(const fur::Mesh& mesh, const std::vector<std::uint32_t>& bare, fur::SceneFile& scene)
{
    if (bare == fur::defaultBareParts(mesh))
        return;
    const auto nodeNames = [&](bool bareOnes) {
        std::vector<std::string> names;
        for (std::uint32_t p = 0; p < mesh.parts.size(); ++p)
            if (std::binary_search(bare.begin(), bare.end(), p) == bareOnes)
                names.push_back(mesh.parts[p].node);
        return names;
    };
    const std::vector<std::string> off = nodeNames(true);
    const std::vector<std::string> on = nodeNames(false);
    const auto exact = [&](const std::vector<std::string>& furOn, const std::vector<std::string>& furOff) {
        try {
            return fur::bareParts(mesh, furOn, furOff) == bare;
        } catch (const fur::Error&) {
            return false;
        }
    };
    if (!off.empty() && exact({}, off))
        scene.furOff = off;
    else if (!on.empty() && exact(on, {}))
        scene.furOn = on;
    else
        throw fur::Error::at(
            "scene", "fur parts",
            "the parts without fur cannot be told apart by their names (parts share a name)");
}

} // namespace

bool MainWindow::saveSceneAs(const QString& chosen)
{
    QString path = chosen;
    if (path.isEmpty()) {
        const QString name = m_controller->document().displayName();
        path =
            m_prompter.saveFile(this, tr("Save Scene As"), name + ".furscene", tr("Fur scenes (*.furscene)"));
        if (path.isEmpty())
            return false;
    }
    if (!fur::isScenePath(path.toStdString()))
        path += QString::fromUtf8(fur::kSceneSuffix.data(), int(fur::kSceneSuffix.size()));
    try {
        fur::SceneFile scene;
        presetOf(*m_controller, scene);
        const QString& source = m_controller->meshSource();
        scene.mesh = source.toStdString();
        partsOf(m_viewport->mesh(), m_viewport->bareParts(), scene);
        scene.furScale = fur::toString(m_viewport->furScaleSetting());
        if (m_viewport->clip() >= 0)
            scene.animation = fur::SceneAnimation{
                m_viewport->rig().clips[std::size_t(m_viewport->clip())].name, m_viewport->clipTime()};
        scene.time = m_viewport->timeSeconds();
        scene.turntable = m_viewport->turntable();
        const fur::Camera camera = m_viewport->frameParams().camera;
        scene.camera = fur::SceneCamera{camera.eye, camera.target, camera.fovYDegrees};
        scene.stage = m_viewport->stage();
        const QColor background = m_viewport->background();
        scene.background = glm::dvec3(background.redF(), background.greenF(), background.blueF());
        fur::saveSceneFile(scene, path.toStdString());
    } catch (const std::exception& e) {
        showError(tr("Cannot save scene"), QString::fromUtf8(e.what()));
        return false;
    }
    m_controller->addRecentFile(QFileInfo(path).absoluteFilePath());
    statusBar()->showMessage(tr("Saved scene %1").arg(QFileInfo(path).fileName()), 5000);
    return true;
}

bool MainWindow::openScene(const QString& path, bool askUnsaved)
{
    fur::SceneFile scene;
    fur::ImportedMesh mesh;
    std::vector<std::uint32_t> bare;
    std::optional<fur::FurScale> scale;
    int clip = -1;
    try {
        // All of it read and checked before the window changes.
        scene = fur::loadSceneFile(path.toStdString());
        mesh = fur::loadMeshByNameOrFile(scene.mesh);
        bare = scene.furOn.empty() && scene.furOff.empty()
                   ? fur::defaultBareParts(mesh.mesh)
                   : fur::bareParts(mesh.mesh, scene.furOn, scene.furOff);
        if (!scene.furScale.empty())
            scale = fur::parseFurScale(scene.furScale);
        if (scene.animation) {
            const std::optional<int> found = mesh.rig.findClip(scene.animation->clip);
            if (!found)
                throw fur::Error::at(path.toStdString(), "/animation/clip",
                                     "'" + scene.animation->clip + "' is not a clip of " + scene.mesh);
            clip = *found;
        }
    } catch (const std::exception& e) {
        showError(tr("Cannot open scene"), QString::fromUtf8(e.what()));
        return false;
    }
    const DocumentController::Unsaved unsaved =
        askUnsaved ? DocumentController::Unsaved::Ask : DocumentController::Unsaved::AlreadyAsked;
    const bool opened = scene.embeddedPreset
                            ? m_controller->openUntitled(*scene.embeddedPreset, path, unsaved)
                            : m_controller->openPreset(QString::fromStdString(scene.preset), unsaved);
    if (!opened || !m_controller->importMesh(QString::fromStdString(scene.mesh)))
        return false;
    applyBareParts(bare);
    if (scale)
        m_sceneBar->setFurScale(*scale);
    m_sceneBar->showClip(clip, scene.animation ? scene.animation->time : 0.0);
    m_viewport->setTimeSeconds(scene.time);
    m_actions["turntable"]->setChecked(scene.turntable); // its toggle turns the viewport's
    if (scene.camera)
        m_viewport->setOrbitCamera(fur::OrbitCamera::lookingAt(
            scene.camera->eye, scene.camera->target, glm::dvec3(mesh.mesh.up), scene.camera->fovYDegrees));
    else if (scene.mesh == "box")
        m_viewport->resetCamera();
    else
        m_viewport->frameMesh();
    applyStage(scene.stage.value_or(fur::defaultStage()));
    if (scene.background)
        m_viewport->setBackground(QColor::fromRgbF(float(scene.background->r), float(scene.background->g),
                                                   float(scene.background->b)));
    m_controller->addRecentFile(QFileInfo(path).absoluteFilePath());
    statusBar()->showMessage(tr("Opened scene %1").arg(QFileInfo(path).fileName()), 5000);
    return true;
}

bool MainWindow::newScene()
{
    if (!m_controller->newFromBuiltin(QStringLiteral("leopard")) ||
        !m_controller->importMesh(QStringLiteral("box")))
        return false;
    applyBareParts({});
    m_sceneBar->setFurScale(fur::defaultFurScale(m_viewport->mesh()));
    m_viewport->resetCamera();
    applyStage(fur::defaultStage());
    return true;
}

} // namespace furstudio
