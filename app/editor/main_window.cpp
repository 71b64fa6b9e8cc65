#include "main_window.hpp"

#include "brush_bar.hpp"
#include "brush_tool.hpp"
#include "lighting_panel.hpp"
#include "outline_panel.hpp"
#include "parameter_panel.hpp"
#include "preset_library.hpp"
#include "prompter.hpp"
#include "scene_bar.hpp"
#include "viewport.hpp"
#include "wheel_guard.hpp"

#include <fur/lighting/stage_io.hpp>
#include <fur/mesh/fur_parts.hpp>
#include <fur/scene/scene_file.hpp>

#include <fur/mesh/shapes.hpp>
#include <fur/preset/builtin_presets.hpp>

#include <QAction>
#include <QCloseEvent>
#include <QCursor>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileInfo>
#include <QLabel>
#include <QLocale>
#include <QMenuBar>
#include <QMimeData>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <QUndoView>

namespace furstudio {

namespace {

bool isMeshFile(const QString& path)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    return suffix == "gltf" || suffix == "glb";
}

} // namespace

MainWindow::MainWindow(Prompter& prompter, Options options, QWidget* parent)
    : QMainWindow(parent), m_prompter(prompter), m_options(std::move(options))
{
    setAcceptDrops(true);
    // The wheel scrolls the docks; it edits a control only once it has focus.
    WheelGuard::installOnApplication();
    m_controller = std::make_unique<DocumentController>(
        m_prompter, this, DocumentController::Options{m_options.recoveryFolder, m_options.autosaveSeconds},
        [this] { return m_library->userFolder(); });
    m_viewport = new Viewport(this);
    setCentralWidget(m_viewport);
    // Under the viewport: the timeline and the fur scale of the preview.
    m_sceneBar = new SceneBar(*m_viewport, this);
    QToolBar* scene = new QToolBar(tr("Scene"), this);
    scene->setObjectName("scene");
    scene->addWidget(m_sceneBar);
    addToolBar(Qt::BottomToolBarArea, scene);
    // Over the viewport: the brush (paint mode and its settings).
    m_brush = new BrushTool(*m_controller, *m_viewport, this);
    m_brushBar = new BrushBar(this);
    m_brush->setSettings(m_brushBar->settings());
    connect(m_brushBar, &BrushBar::settingsChanged, m_brush, &BrushTool::setSettings);
    connect(m_brush, &BrushTool::settingsEdited, this, [this](const BrushTool::Settings& settings) {
        m_brushBar->showSettings(settings);
        BrushBar::saveSettings(settings);
    });
    // No undo, redo or file action in the middle of a stroke: the stroke's
    // own step comes at its end, and must find the document it began on.
    connect(m_brush, &BrushTool::strokeStarted, this, [this] {
        for (const char* name : {"undo", "redo", "open", "save", "saveAs", "export", "exportGltf",
                                 "importMesh", "newScene", "openScene", "saveScene"})
            m_actions[name]->setEnabled(false);
    });
    connect(m_brush, &BrushTool::strokeFinished, this, [this] {
        QUndoStack* undo = m_controller->document().undoStack();
        m_actions["undo"]->setEnabled(undo->canUndo());
        m_actions["redo"]->setEnabled(undo->canRedo());
        for (const char* name : {"open", "save", "saveAs", "export", "exportGltf", "importMesh", "newScene",
                                 "openScene", "saveScene"})
            m_actions[name]->setEnabled(true);
    });
    createDocks();
    createActions();
    createMenus();
    QToolBar* brush = new QToolBar(tr("Brush"), this);
    brush->setObjectName("brush");
    brush->addAction(m_actions["paint"]);
    // The brush's settings show only while it paints; the Paint toggle always.
    QAction* brushSettings = brush->addWidget(m_brushBar);
    brushSettings->setVisible(false);
    connect(m_actions["paint"], &QAction::toggled, brushSettings, &QAction::setVisible);
    addToolBar(Qt::TopToolBarArea, brush);

    m_frameLabel = new QLabel(this);
    m_shellLabel = new QLabel(this);
    m_triangleLabel = new QLabel(this);
    m_rendererLabel = new QLabel(this);
    for (QLabel* label : {m_frameLabel, m_shellLabel, m_triangleLabel, m_rendererLabel})
        statusBar()->addPermanentWidget(label);

    connectController();
    connect(m_panel, &ParameterPanel::animationToggled, this, [this](bool on) {
        m_viewport->setAnimating(on);
        m_actions["animate"]->setChecked(on);
    });
    connect(m_viewport, &Viewport::frameRendered, this, &MainWindow::updateStatus);
    connect(m_viewport, &Viewport::notice, this,
            [this](const QString& message) { statusBar()->showMessage(message, 10000); });
    connect(m_viewport, &Viewport::renderError, this, [this](const QString& message) {
        // A failure that repeats every frame is reported once.
        if (message == m_lastRenderError)
            return;
        m_lastRenderError = message;
        showError(tr("Rendering failed"), message);
    });

    // The embedded default: Leopard on the rounded box, the demo's camera, animating.
    m_controller->document().reset(fur::defaultPreset(), QString());
    resize(1500, 900);
}

MainWindow::~MainWindow()
{
    // The document's undo stack reports "clean" as it is destroyed; the
    // title need not follow any more.
    m_controller->document().disconnect(this);
}

void MainWindow::connectController()
{
    DocumentController& c = *m_controller;
    Document& document = c.document();
    connect(&document, &Document::presetChanged, this, &MainWindow::documentChanged);
    connect(&document, &Document::pathChanged, this, &MainWindow::updateTitle);
    connect(&document, &Document::modifiedChanged, this, &MainWindow::updateTitle);
    connect(m_panel, &ParameterPanel::presetEdited, &c, &DocumentController::applyEdit);
    // A slider dragged: the viewport may draw lighter frames until it stops.
    connect(m_panel, &ParameterPanel::presetEdited, m_viewport,
            [this](const fur::Preset&, const QString&, const QString&, bool continuing) {
                if (continuing)
                    m_viewport->noteInteraction();
            });
    connect(&c, &DocumentController::editRefused, this, [this] {
        m_panel->showPreset(m_controller->document().preset(), m_controller->document().path());
    });
    connect(&c, &DocumentController::texturesChanged, this, [this](const fur::MaterialTextures& textures) {
        m_viewport->setTextures(textures);
        m_panel->showTextures(textures);
    });
    connect(&c, &DocumentController::meshImported, this,
            [this](const fur::ImportedMesh& mesh, const QString& source) {
                m_viewport->setMesh(mesh, source == "box");
                m_sceneBar->showMesh(m_controller->meshSource());
                // A file with one clip opens with it chosen, playing while
                // the animation runs (a scene or --animation may choose again).
                if (mesh.rig.clips.size() == 1) {
                    m_sceneBar->showClip(0, 0.0);
                    m_sceneBar->playButton()->setChecked(m_actions["animate"]->isChecked());
                }
                // The parts without fur remembered for this mesh, by index; a
                // mesh never set up gets the default (a character's skinned
                // parts furred, its props bare: fur/mesh/fur_parts.hpp).
                const QString key = SceneBar::settingsKey("bareParts", m_controller->meshSource());
                std::vector<std::uint32_t> bare = fur::defaultBareParts(mesh.mesh);
                if (QSettings().contains(key)) {
                    bare.clear();
                    for (const QVariant& v : QSettings().value(key).toList())
                        bare.push_back(std::uint32_t(v.toUInt()));
                }
                m_viewport->setBareParts(bare);
                m_outline->showMesh(mesh.mesh, m_viewport->bareParts());
                for (const std::string& shape : fur::builtinShapeNames())
                    m_actions["mesh." + QString::fromStdString(shape)]->setChecked(
                        QString::fromStdString(shape) == source);
            });
    // A stroke, its undo and redo: the texels it changed go to the GPU in
    // place; the slot's thumbnail follows once painting pauses.
    m_thumbnailRefresh = new QTimer(this);
    m_thumbnailRefresh->setSingleShot(true);
    m_thumbnailRefresh->setInterval(250);
    connect(m_thumbnailRefresh, &QTimer::timeout, this, [this] {
        m_panel->showTextures(m_controller->loadDocumentTextures(m_controller->document().preset()));
    });
    connect(&document, &Document::painted, this, [this](const PaintedMap& map, const QRect& region) {
        if (m_controller->document().paintedMap(map.which).get() != &map)
            return; // not what the slot shows now
        m_viewport->updatePaintedRegion(map.which, map.image, region);
        m_thumbnailRefresh->start();
    });
    connect(&c, &DocumentController::recentFilesChanged, this, &MainWindow::updateRecentMenu);
    connect(&c, &DocumentController::message, this,
            [this](const QString& text, int ms) { statusBar()->showMessage(text, ms); });
    connect(m_viewport, &Viewport::glReady, this,
            [this] { m_controller->setMaxTextureSize(m_viewport->maxTextureSize()); });
}

QAction* MainWindow::addAction(const QString& name, const QString& text, const QKeySequence& shortcut)
{
    auto* a = new QAction(text, this);
    if (!shortcut.isEmpty())
        a->setShortcut(shortcut);
    m_actions[name] = a;
    return a;
}

QAction* MainWindow::action(const QString& name) const
{
    const auto it = m_actions.find(name);
    return it == m_actions.end() ? nullptr : it->second;
}

void MainWindow::createActions()
{
    DocumentController* c = m_controller.get();
    for (const fur::BuiltinPreset& b : fur::builtinPresets()) {
        const QString id = QString::fromStdString(b.id);
        connect(addAction("new." + id, QString::fromStdString(b.name)), &QAction::triggered, c,
                [c, id] { c->newFromBuiltin(id); });
    }
    m_actions["new.leopard"]->setShortcut(QKeySequence::New);
    connect(addAction("open", tr("&Open Preset…"), QKeySequence::Open), &QAction::triggered, this, [this] {
        // Unsaved changes are asked about before the file dialog, not after it.
        if (!m_controller->maybeSave())
            return;
        const QString path = m_prompter.openFile(this, tr("Open Preset"), tr("Fur presets (*.json)"));
        if (!path.isEmpty())
            m_controller->openPreset(path, DocumentController::Unsaved::AlreadyAsked);
    });
    connect(addAction("newScene", tr("New Scen&e")), &QAction::triggered, this, [this] { newScene(); });
    connect(addAction("openScene", tr("Open Sce&ne…")), &QAction::triggered, this, [this] {
        if (!m_controller->maybeSave())
            return;
        const QString path = m_prompter.openFile(this, tr("Open Scene"), tr("Fur scenes (*.furscene)"));
        if (!path.isEmpty())
            openScene(path, false);
    });
    connect(addAction("saveScene", tr("Save Scene As…")), &QAction::triggered, this,
            [this] { saveSceneAs(); });
    connect(addAction("save", tr("&Save"), QKeySequence::Save), &QAction::triggered, c, [c] { c->save(); });
    connect(addAction("saveAs", tr("Save &As…"), QKeySequence::SaveAs), &QAction::triggered, c,
            [c] { c->saveAs(); });
    // Ctrl+Shift+S wherever the platform's Save As is another key (or none).
    m_actions["saveAs"]->setShortcuts({QKeySequence::SaveAs, QKeySequence(tr("Ctrl+Shift+S"))});
    connect(addAction("export", tr("&Export Bundle…"), QKeySequence(tr("Ctrl+E"))), &QAction::triggered, c,
            [c] { c->exportBundle(); });
    connect(addAction("exportGltf", tr("Export &glTF…"), QKeySequence(tr("Ctrl+Shift+E"))),
            &QAction::triggered, this, [this] { exportGltf(); });
    connect(addAction("importMesh", tr("&Import Mesh…"), QKeySequence(tr("Ctrl+I"))), &QAction::triggered,
            this, [this] {
                const QString path =
                    m_prompter.openFile(this, tr("Import Mesh"), tr("glTF 2.0 (*.gltf *.glb)"));
                if (!path.isEmpty())
                    importMesh(path);
            });
    for (const std::string& shape : fur::builtinShapeNames()) {
        const QString name = QString::fromStdString(shape);
        QAction* a = addAction("mesh." + name, name.left(1).toUpper() + name.mid(1));
        a->setCheckable(true);
        connect(a, &QAction::triggered, c, [c, name] { c->importMesh(name); });
    }
    connect(addAction("frameSelected", tr("Frame &Selected"), QKeySequence(Qt::Key_Period)),
            &QAction::triggered, m_viewport, &Viewport::frameSelected);
    m_actions["frameSelected"]->setToolTip(
        tr("The camera round the part selected in the Outline, or round the "
           "fur with none"));
    connect(addAction("screenshot", tr("Save Scree&nshot…"), QKeySequence(tr("Ctrl+P"))), &QAction::triggered,
            this, [this] { saveScreenshot(); });
    connect(addAction("quit", tr("&Quit"), QKeySequence::Quit), &QAction::triggered, this, &QWidget::close);

    QAction* undo = c->document().undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    m_actions["undo"] = undo;
    QAction* redo = c->document().undoStack()->createRedoAction(this, tr("&Redo"));
    // The platform's redo (Ctrl+Shift+Z here) and Ctrl+Y, as Blender, Maya and Photoshop take it.
    redo->setShortcuts({QKeySequence::Redo, QKeySequence(tr("Ctrl+Y"))});
    m_actions["redo"] = redo;

    QAction* animate = addAction("animate", tr("&Animate"), QKeySequence(tr("Ctrl+Space")));
    animate->setCheckable(true);
    animate->setChecked(true);
    connect(animate, &QAction::toggled, this, [this](bool on) {
        m_viewport->setAnimating(on);
        m_panel->setAnimating(on);
    });
    QAction* turntable = addAction("turntable", tr("&Turntable"));
    turntable->setCheckable(true);
    turntable->setChecked(true);
    connect(turntable, &QAction::toggled, m_viewport, &Viewport::setTurntable);
    // Paint mode: the left button paints with the brush. A turning model
    // would slide under it, so the turntable stops.
    QAction* paint = addAction("paint", tr("&Paint"), QKeySequence(Qt::Key_B));
    // B from any of the editor's windows (a floating dock's too); a text
    // field still takes the letter (it overrides a shortcut of a plain key).
    paint->setShortcutContext(Qt::ApplicationShortcut);
    paint->setCheckable(true);
    paint->setToolTip(tr("Paint with the brush: drag on the mesh (Alt+drag orbits)"));
    // F and Shift+F while painting: the brush's radius and strength by the
    // pointer (Blender's keys); Frame Mesh keeps its F outside paint mode.
    QAction* brushRadius = addAction("brushRadius", tr("Brush &Radius"));
    QAction* brushStrength = addAction("brushStrength", tr("Brush Stre&ngth"));
    QAction* brushCancel = addAction("brushCancel", tr("Cancel Brush Change"), QKeySequence(Qt::Key_Escape));
    for (QAction* a : {brushRadius, brushStrength, brushCancel})
        a->setEnabled(false);
    brushRadius->setAutoRepeat(false); // a held key begins once, not again and again
    brushStrength->setAutoRepeat(false);
    const auto adjust = [this](BrushTool::Adjust what) {
        // From the menu, or with the pointer off the viewport: from its middle.
        const QPoint at = m_viewport->mapFromGlobal(QCursor::pos());
        m_brush->beginAdjusting(what, m_viewport->rect().contains(at) ? at : m_viewport->rect().center());
    };
    // Esc is the brush's only while it adjusts.
    connect(m_brush, &BrushTool::adjustingChanged, brushCancel, &QAction::setEnabled);
    connect(brushRadius, &QAction::triggered, this, [adjust] { adjust(BrushTool::Adjust::Radius); });
    connect(brushStrength, &QAction::triggered, this, [adjust] { adjust(BrushTool::Adjust::Strength); });
    connect(brushCancel, &QAction::triggered, this, [this] { m_brush->finishAdjusting(false); });
    connect(paint, &QAction::toggled, this, [this, turntable, brushRadius, brushStrength](bool on) {
        if (!on)
            m_brush->finishAdjusting(true);
        m_actions["frame"]->setShortcut(on ? QKeySequence() : QKeySequence(Qt::Key_F));
        brushRadius->setShortcut(on ? QKeySequence(Qt::Key_F) : QKeySequence());
        brushStrength->setShortcut(on ? QKeySequence(Qt::SHIFT | Qt::Key_F) : QKeySequence());
        for (QAction* a : {brushRadius, brushStrength})
            a->setEnabled(on);
        m_viewport->setPaintMode(on);
        if (on && turntable->isChecked()) {
            turntable->setChecked(false);
            statusBar()->showMessage(tr("Paint mode: the turntable stopped"), 5000);
        }
    });
    connect(addAction("frame", tr("&Frame Mesh"), QKeySequence(Qt::Key_F)), &QAction::triggered, m_viewport,
            &Viewport::frameMesh);
    connect(addAction("resetCamera", tr("&Demo Camera"), QKeySequence(Qt::Key_Home)), &QAction::triggered,
            m_viewport, &Viewport::resetCamera);
    // Light gizmos over a lit preset's frame: on unless turned off (remembered).
    QAction* gizmos = addAction("lightGizmos", tr("&Light Gizmos"));
    gizmos->setCheckable(true);
    gizmos->setChecked(QSettings().value("viewport/lightGizmos", true).toBool());
    gizmos->setToolTip(tr("Show the stage's lights over the fur: drag a light's handle to turn it"));
    m_viewport->setLightGizmosShown(gizmos->isChecked());
    connect(gizmos, &QAction::toggled, this, [this](bool on) {
        QSettings().setValue("viewport/lightGizmos", on);
        m_viewport->setLightGizmosShown(on);
    });
    // The first casting light's shadow map in the corner, for finding out
    // why a shadow falls where it does (not remembered: a debugging view).
    QAction* shadowMap = addAction("shadowMap", tr("&Shadow Map"));
    shadowMap->setCheckable(true);
    shadowMap->setToolTip(tr("Show the first casting light's shadow map (the body's depth from the light) in "
                             "the viewport's corner"));
    connect(shadowMap, &QAction::toggled, m_viewport, &Viewport::setShadowMapShown);
    connect(addAction("background", tr("&Background Colour…")), &QAction::triggered, this, [this] {
        if (const auto colour = m_prompter.chooseColour(this, m_viewport->background()))
            m_viewport->setBackground(*colour);
    });

    // Multisampling: the user's choice once made (remembered); until then
    // on where the viewport measured it to cost under 1.3x a frame.
    QAction* multisampling = addAction("multisampling", tr("&Multisampling (%1x)").arg(Viewport::kSamples));
    multisampling->setCheckable(true);
    const QVariant chosen = QSettings().value("viewport/multisampling");
    if (chosen.isValid()) {
        multisampling->setChecked(chosen.toBool());
        m_viewport->setMultisampling(chosen.toBool());
    }
    connect(m_viewport, &Viewport::multisamplingDecided, this, [this, multisampling](bool on, double cost) {
        QSignalBlocker block(multisampling);
        multisampling->setChecked(on);
        // Plain words first, the figure after.
        statusBar()->showMessage(on ? tr("Multisampling on (%1x a frame on this GPU)").arg(cost, 0, 'f', 2)
                                    : tr("Multisampling off: slow on this GPU (%1x a frame; View ▸ "
                                         "Multisampling turns it on)")
                                          .arg(cost, 0, 'f', 2),
                                 10000);
    });
    connect(multisampling, &QAction::toggled, this, [this](bool on) {
        QSettings().setValue("viewport/multisampling", on);
        m_viewport->setMultisampling(on);
    });
    QAction* floatBlending = addAction("floatBlending", tr("&Float Blending (dithered)"));
    floatBlending->setCheckable(true);
    floatBlending->setChecked(QSettings().value("viewport/floatBlending", false).toBool());
    m_viewport->setFloatBlending(floatBlending->isChecked());
    connect(floatBlending, &QAction::toggled, this, [this](bool on) {
        QSettings().setValue("viewport/floatBlending", on);
        m_viewport->setFloatBlending(on);
    });
}

void MainWindow::createMenus()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QMenu* newMenu = file->addMenu(tr("&New"));
    for (const fur::BuiltinPreset& b : fur::builtinPresets())
        newMenu->addAction(m_actions["new." + QString::fromStdString(b.id)]);
    file->addAction(m_actions["open"]);
    m_recentMenu = file->addMenu(tr("Recent &Files"));
    file->addSeparator();
    file->addAction(m_actions["save"]);
    file->addAction(m_actions["saveAs"]);
    file->addAction(m_actions["export"]);
    file->addAction(m_actions["exportGltf"]);
    file->addSeparator();
    file->addAction(m_actions["newScene"]);
    file->addAction(m_actions["openScene"]);
    file->addAction(m_actions["saveScene"]);
    file->addSeparator();
    file->addAction(m_actions["importMesh"]);
    QMenu* shapes = file->addMenu(tr("Built-in &Mesh"));
    for (const std::string& shape : fur::builtinShapeNames())
        shapes->addAction(m_actions["mesh." + QString::fromStdString(shape)]);
    file->addSeparator();
    file->addAction(m_actions["screenshot"]);
    file->addSeparator();
    file->addAction(m_actions["quit"]);
    updateRecentMenu();

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    edit->addAction(m_actions["undo"]);
    edit->addAction(m_actions["redo"]);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    view->addAction(m_actions["frameSelected"]);
    view->addAction(m_actions["animate"]);
    view->addAction(m_actions["paint"]);
    view->addAction(m_actions["brushRadius"]);
    view->addAction(m_actions["brushStrength"]);
    QWidget::addAction(m_actions["brushCancel"]); // Esc: a key, not a menu item
    view->addAction(m_actions["turntable"]);
    view->addSeparator();
    view->addAction(m_actions["frame"]);
    view->addAction(m_actions["resetCamera"]);
    view->addAction(m_actions["background"]);
    view->addAction(m_actions["lightGizmos"]);
    view->addAction(m_actions["shadowMap"]);
    view->addSeparator();
    view->addAction(m_actions["multisampling"]);
    view->addAction(m_actions["floatBlending"]);
    view->addSeparator();
    for (QDockWidget* dock : findChildren<QDockWidget*>())
        view->addAction(dock->toggleViewAction());
    m_actions["mesh.box"]->setChecked(true);
}

void MainWindow::createDocks()
{
    m_panel = new ParameterPanel(m_prompter, this);
    auto* parameters = new QDockWidget(tr("Parameters"), this);
    parameters->setObjectName("parameters");
    parameters->setWidget(m_panel);
    addDockWidget(Qt::RightDockWidgetArea, parameters);

    // The stage is the preview's, not the document's: remembered between
    // runs in the settings, never saved into a preset.
    m_lighting = new LightingPanel(m_prompter, this);
    auto* lighting = new QDockWidget(tr("Lighting"), this);
    lighting->setObjectName("lighting");
    lighting->setWidget(m_lighting);
    addDockWidget(Qt::RightDockWidgetArea, lighting);
    tabifyDockWidget(parameters, lighting);
    parameters->raise();
    m_outline = new OutlinePanel(this);
    auto* outline = new QDockWidget(tr("Outline"), this);
    outline->setObjectName("outline");
    outline->setWidget(m_outline);
    addDockWidget(Qt::RightDockWidgetArea, outline);
    tabifyDockWidget(lighting, outline);
    parameters->raise();
    m_outline->showMesh(fur::makeRoundedBox(), {});
    connect(m_outline, &OutlinePanel::barePartsChanged, this, &MainWindow::applyBareParts);
    // One selected part between the Outline and the viewport.
    connect(m_outline, &OutlinePanel::selectedPartChanged, m_viewport, &Viewport::setSelectedPart);
    connect(m_outline, &OutlinePanel::isolateToggled, m_viewport, &Viewport::setIsolating);
    connect(m_viewport, &Viewport::partClicked, this, [this](int part) {
        m_outline->selectPart(part);
        m_viewport->setSelectedPart(part);
    });
    const QString savedStage = QSettings().value("viewport/stage").toString();
    if (!savedStage.isEmpty()) {
        try {
            m_lighting->showStage(fur::parseStage(savedStage.toStdString(), "saved stage (settings)", ""));
        } catch (const std::exception& e) {
            statusBar()->showMessage(tr("The saved light stage could not be read, using the default: %1")
                                         .arg(QString::fromUtf8(e.what())));
        }
    }
    m_viewport->setStage(m_lighting->stage());
    connect(m_lighting, &LightingPanel::stageChanged, this, [this](const fur::Stage& stage) {
        m_viewport->setStage(stage);
        m_viewport->setSelectedLight(m_lighting->selectedLight());
        QSettings().setValue("viewport/stage", QString::fromStdString(fur::stageToJson(stage)));
    });
    connect(m_viewport, &Viewport::stageDragged, this, &MainWindow::applyStage);
    // One selected light between the dock's list and the viewport's gizmos.
    connect(m_lighting, &LightingPanel::lightSelected, m_viewport, &Viewport::setSelectedLight);
    connect(m_viewport, &Viewport::lightPicked, m_lighting, &LightingPanel::selectLight);
    connect(m_lighting, &LightingPanel::notice, this,
            [this](const QString& message) { statusBar()->showMessage(message, 10000); });
    connect(
        m_lighting, &LightingPanel::fileFailed, this,
        [this](const QString& title, const QString& message) { m_prompter.showError(this, title, message); });

    m_library = new PresetLibrary(this);
    auto* library = new QDockWidget(tr("Presets"), this);
    library->setObjectName("presets");
    library->setWidget(m_library);
    addDockWidget(Qt::LeftDockWidgetArea, library);
    QString folder = m_options.userPresetFolder;
    if (folder.isEmpty())
        folder = QSettings().value("userPresetFolder").toString();
    if (folder.isEmpty())
        folder = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/presets";
    m_library->setUserFolder(folder);
    m_library->setThumbnailRenderer([this](const fur::Preset& preset, const QString& path) -> QImage {
        if (!m_viewport->hasRenderer())
            return {};
        return m_viewport->renderThumbnail(preset, m_controller->loadTextures(preset, path), 88);
    });
    connect(m_library, &PresetLibrary::builtinRequested, m_controller.get(),
            &DocumentController::newFromBuiltin);
    connect(m_library, &PresetLibrary::fileRequested, m_controller.get(),
            [this](const QString& path) { m_controller->openPreset(path); });
    connect(m_library, &PresetLibrary::chooseFolderRequested, this, [this] {
        const QString chosen = m_prompter.chooseFolder(this, tr("Preset folder"), m_library->userFolder());
        if (chosen.isEmpty())
            return;
        QSettings().setValue("userPresetFolder", chosen);
        m_library->setUserFolder(chosen);
    });

    auto* history = new QDockWidget(tr("History"), this);
    history->setObjectName("history");
    history->setWidget(new QUndoView(m_controller->document().undoStack(), history));
    addDockWidget(Qt::LeftDockWidgetArea, history);
}

void MainWindow::documentChanged()
{
    const Document& document = m_controller->document();
    m_panel->showPreset(document.preset(), document.path());
    m_viewport->setPreset(document.preset());
    updateTitle();
}

void MainWindow::updateTitle()
{
    Document& document = m_controller->document();
    setWindowTitle(tr("%1[*] — Fur Studio").arg(document.displayName()));
    setWindowModified(document.isModified());
}

void MainWindow::updateStatus()
{
    const fur::FrameStats& s = m_viewport->lastStats();
    m_frameLabel->setText(
        m_viewport->lastFrameWasPreview()
            ? tr("%1 ms (half resolution while you move)").arg(m_viewport->lastFrameMilliseconds(), 0, 'f', 1)
            : tr("%1 ms").arg(m_viewport->lastFrameMilliseconds(), 0, 'f', 1));
    QString shells =
        s.culled ? tr("off screen") : tr("shells %1 / %2").arg(s.shellsDrawn).arg(s.shellsAuthored);
    if (s.addedShells)
        shells += tr(" (close-up: shells added)");
    else if (s.adaptive)
        shells += tr(" (adaptive)");
    if (s.shellsTrimmed > 0)
        shells += tr(", %1 trimmed").arg(s.shellsTrimmed);
    m_shellLabel->setText(shells);
    m_panel->showDrawnShells(s);
    m_triangleLabel->setText(tr("%1 triangles").arg(QLocale().toString(qulonglong(s.triangles))));
    m_rendererLabel->setText(m_viewport->rendererDescription());
}

void MainWindow::applyStage(const fur::Stage& stage)
{
    m_lighting->showStage(stage);
    m_viewport->setStage(stage);
    m_viewport->setSelectedLight(m_lighting->selectedLight()); // the list may have clamped its row
    QSettings().setValue("viewport/stage", QString::fromStdString(fur::stageToJson(stage)));
}

void MainWindow::applyBareParts(const std::vector<std::uint32_t>& bare)
{
    m_viewport->setBareParts(bare);
    if (m_outline->bareParts() != bare)
        m_outline->showMesh(m_viewport->mesh(), bare);
    QVariantList list;
    for (const std::uint32_t p : bare)
        list << QVariant::fromValue(p);
    QSettings().setValue(SceneBar::settingsKey("bareParts", m_controller->meshSource()), list);
}

void MainWindow::updateRecentMenu()
{
    m_recentMenu->clear();
    const QStringList files = m_controller->recentFiles();
    for (const QString& file : files)
        connect(m_recentMenu->addAction(QFileInfo(file).fileName()), &QAction::triggered, m_controller.get(),
                [this, file] {
                    if (fur::isScenePath(file.toStdString()))
                        openScene(file);
                    else
                        m_controller->openPreset(file);
                });
    m_recentMenu->setEnabled(!files.isEmpty());
}

void MainWindow::showError(const QString& title, const QString& message)
{
    statusBar()->showMessage(message, 10000);
    m_prompter.showError(this, title, message);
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

void MainWindow::closeEvent(QCloseEvent* event)
{
    if (!m_controller->maybeSave()) {
        event->ignore();
        return;
    }
    m_controller->closed();
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event)
{
    const QList<QUrl> urls = event->mimeData()->urls();
    if (urls.size() != 1 || !urls.front().isLocalFile())
        return;
    const QString path = urls.front().toLocalFile();
    if (isMeshFile(path) || QFileInfo(path).suffix().toLower() == "json" ||
        fur::isScenePath(path.toStdString()))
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
        else if (fur::isScenePath(path.toStdString()))
            openScene(path);
        else
            m_controller->openPreset(path);
    });
}

} // namespace furstudio
