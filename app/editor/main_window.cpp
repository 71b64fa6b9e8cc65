// The window's construction, menus, docks and status bar; the file actions
// are in main_window_files.cpp.
#include "main_window.hpp"

#include "parameter_panel.hpp"
#include "preset_library.hpp"
#include "prompter.hpp"
#include "viewport.hpp"

#include <fur/mesh/shapes.hpp>
#include <fur/preset/builtin_presets.hpp>
#include <fur/preset/preset_io.hpp>

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QLabel>
#include <QLocale>
#include <QMenuBar>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QUndoView>

namespace furstudio {

namespace {
// Whether two texture settings name the same images (UV tiling, offset and
// mipmaps are uniforms and sampler state: no load).
bool sameTextureSources(const fur::TextureSettings& a, const fur::TextureSettings& b)
{
    return a.diffuse == b.diffuse && a.alpha == b.alpha && a.length == b.length;
}
} // namespace

MainWindow::MainWindow(Prompter& prompter, Options options, QWidget* parent)
    : QMainWindow(parent), m_prompter(prompter), m_options(std::move(options)),
      m_recovery(m_options.recoveryFolder)
{
    setAcceptDrops(true);
    m_viewport = new Viewport(this);
    setCentralWidget(m_viewport);
    createDocks();
    createActions();
    createMenus();

    m_frameLabel = new QLabel(this);
    m_shellLabel = new QLabel(this);
    m_triangleLabel = new QLabel(this);
    m_rendererLabel = new QLabel(this);
    for (QLabel* label : {m_frameLabel, m_shellLabel, m_triangleLabel, m_rendererLabel})
        statusBar()->addPermanentWidget(label);

    connect(&m_document, &Document::presetChanged, this, &MainWindow::documentChanged);
    connect(&m_document, &Document::pathChanged, this, &MainWindow::updateTitle);
    connect(&m_document, &Document::modifiedChanged, this, &MainWindow::updateTitle);
    connect(m_panel, &ParameterPanel::presetEdited, this, &MainWindow::applyEdit);
    connect(m_panel, &ParameterPanel::animationToggled, this, [this](bool on) {
        m_viewport->setAnimating(on);
        m_actions["animate"]->setChecked(on);
    });
    connect(m_viewport, &Viewport::frameRendered, this, &MainWindow::updateStatus);
    connect(m_viewport, &Viewport::renderError, this, [this](const QString& message) {
        // A failure that repeats every frame is reported once.
        if (message == m_lastRenderError)
            return;
        m_lastRenderError = message;
        showError(tr("Rendering failed"), message);
    });
    connect(&m_textureWatcher, &QFileSystemWatcher::fileChanged, this, &MainWindow::textureFileChanged);

    m_autosaveTimer.setInterval(std::max(m_options.autosaveSeconds, 1) * 1000);
    connect(&m_autosaveTimer, &QTimer::timeout, this, &MainWindow::autosaveNow);
    m_autosaveTimer.start();

    // The embedded default: Leopard on the rounded box, the demo's camera, animating.
    m_document.reset(fur::defaultPreset(), QString());
    resize(1500, 900);
}

MainWindow::~MainWindow() = default;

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
    for (const fur::BuiltinPreset& b : fur::builtinPresets()) {
        const QString id = QString::fromStdString(b.id);
        connect(addAction("new." + id, QString::fromStdString(b.name)), &QAction::triggered, this,
                [this, id] { newFromBuiltin(id); });
    }
    m_actions["new.leopard"]->setShortcut(QKeySequence::New);
    connect(addAction("open", tr("&Open Preset…"), QKeySequence::Open), &QAction::triggered, this, [this] {
        const QString path = m_prompter.openFile(this, tr("Open Preset"), tr("Fur presets (*.json)"));
        if (!path.isEmpty())
            openPreset(path);
    });
    connect(addAction("save", tr("&Save"), QKeySequence::Save), &QAction::triggered, this,
            [this] { save(); });
    connect(addAction("saveAs", tr("Save &As…"), QKeySequence::SaveAs), &QAction::triggered, this,
            [this] { saveAs(); });
    connect(addAction("export", tr("&Export Preset JSON…"), QKeySequence(tr("Ctrl+E"))), &QAction::triggered,
            this, [this] { exportBundle(); });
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
        connect(a, &QAction::triggered, this, [this, name] { importMesh(name); });
    }
    connect(addAction("screenshot", tr("Save Scree&nshot…"), QKeySequence(tr("Ctrl+P"))), &QAction::triggered,
            this, [this] { saveScreenshot(); });
    connect(addAction("quit", tr("&Quit"), QKeySequence::Quit), &QAction::triggered, this, &QWidget::close);

    QAction* undo = m_document.undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    m_actions["undo"] = undo;
    QAction* redo = m_document.undoStack()->createRedoAction(this, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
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
    connect(addAction("frame", tr("&Frame Mesh"), QKeySequence(Qt::Key_F)), &QAction::triggered, m_viewport,
            &Viewport::frameMesh);
    connect(addAction("resetCamera", tr("&Demo Camera"), QKeySequence(Qt::Key_Home)), &QAction::triggered,
            m_viewport, &Viewport::resetCamera);
    connect(addAction("background", tr("&Background Colour…")), &QAction::triggered, this, [this] {
        if (const auto c = m_prompter.chooseColour(this, m_viewport->background()))
            m_viewport->setBackground(*c);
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
    view->addAction(m_actions["animate"]);
    view->addAction(m_actions["turntable"]);
    view->addSeparator();
    view->addAction(m_actions["frame"]);
    view->addAction(m_actions["resetCamera"]);
    view->addAction(m_actions["background"]);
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
        return m_viewport->renderThumbnail(preset, loadTextures(preset, path), 88);
    });
    connect(m_library, &PresetLibrary::builtinRequested, this, &MainWindow::newFromBuiltin);
    connect(m_library, &PresetLibrary::fileRequested, this, &MainWindow::openPreset);
    connect(m_library, &PresetLibrary::chooseFolderRequested, this, [this] {
        const QString chosen = m_prompter.chooseFolder(this, tr("Preset folder"), m_library->userFolder());
        if (chosen.isEmpty())
            return;
        QSettings().setValue("userPresetFolder", chosen);
        m_library->setUserFolder(chosen);
    });

    auto* history = new QDockWidget(tr("History"), this);
    history->setObjectName("history");
    history->setWidget(new QUndoView(m_document.undoStack(), history));
    addDockWidget(Qt::LeftDockWidgetArea, history);
}

fur::MaterialTextures MainWindow::loadTextures(const fur::Preset& preset, const QString& presetPath)
{
    return m_textureCache.loadMaterial(preset.textures, presetPath.toStdString(),
                                       m_viewport->maxTextureSize());
}

bool MainWindow::applyEdit(const fur::Preset& preset, const QString& description, const QString& key,
                           bool continuing)
{
    try {
        // The same rules as a preset file (ranges, choices, and the ones
        // across fields), so the editor can never save what it cannot load.
        fur::parsePreset(fur::presetToJson(preset), m_document.displayName().toStdString());
        // The images must load too; a slider elsewhere in the preset keeps them.
        if (!sameTextureSources(preset.textures, m_document.preset().textures))
            loadTextures(preset, m_document.path());
    } catch (const std::exception& e) {
        showError(tr("Cannot apply %1").arg(description), QString::fromUtf8(e.what()));
        m_panel->showPreset(m_document.preset(), m_document.path()); // the controls go back
        return false;
    }
    m_document.edit(preset, description, key, continuing);
    return true;
}

void MainWindow::documentChanged()
{
    const fur::Preset& preset = m_document.preset();
    const bool slotsChanged = !m_texturesFor || m_texturesPath != m_document.path() ||
                              !sameTextureSources(preset.textures, *m_texturesFor);
    m_panel->showPreset(preset, m_document.path());
    if (slotsChanged)
        reloadTextures();
    m_viewport->setPreset(preset);
    watchTextureFiles();
    updateTitle();
}

void MainWindow::reloadTextures()
{
    const fur::Preset& preset = m_document.preset();
    try {
        m_textures = loadTextures(preset, m_document.path());
        m_texturesFor = preset.textures;
        m_texturesPath = m_document.path();
    } catch (const std::exception& e) {
        // E.g. a texture file deleted since: keep drawing the last good images.
        statusBar()->showMessage(QString::fromUtf8(e.what()), 10000);
        return;
    }
    for (const std::string& w : m_textures.warnings)
        statusBar()->showMessage(QString::fromStdString(w), 10000);
    m_viewport->setTextures(m_textures);
    m_panel->showTextures(m_textures);
}

void MainWindow::updateTitle()
{
    setWindowTitle(tr("%1[*] — Fur Studio").arg(m_document.displayName()));
    setWindowModified(m_document.isModified());
}

void MainWindow::updateStatus()
{
    const fur::FrameStats& s = m_viewport->lastStats();
    m_frameLabel->setText(tr("%1 ms").arg(m_viewport->lastFrameMilliseconds(), 0, 'f', 1));
    QString shells =
        s.culled ? tr("off screen") : tr("shells %1 / %2").arg(s.shellsDrawn).arg(s.shellsAuthored);
    if (s.adaptive)
        shells += tr(" (adaptive)");
    if (s.shellsTrimmed > 0)
        shells += tr(", %1 trimmed").arg(s.shellsTrimmed);
    m_shellLabel->setText(shells);
    m_triangleLabel->setText(tr("%1 triangles").arg(QLocale().toString(qulonglong(s.triangles))));
    m_rendererLabel->setText(m_viewport->rendererDescription());
}

void MainWindow::showError(const QString& title, const QString& message)
{
    statusBar()->showMessage(message, 10000);
    m_prompter.showError(this, title, message);
}

} // namespace furstudio
