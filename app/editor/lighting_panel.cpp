#include "lighting_panel.hpp"

#include "colour_button.hpp"
#include "number_control.hpp"
#include "prompter.hpp"
#include "qimage_conversion.hpp"

#include <fur/image/image_io.hpp>
#include <fur/lighting/stage_io.hpp>

#include <QCheckBox>
#include <QComboBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include <algorithm>

namespace furstudio {

namespace {

NumberSpec angleSpec(fur::Range r)
{
    return {r.min, r.max, std::max(r.min, -180.0), std::min(r.max, 180.0), 1, false, QStringLiteral("°")};
}

// An HDR image shown as a thumbnail: x / (1 + x) per channel, so highlights
// above 1 keep their shape instead of clipping.
QImage environmentPreview(const std::string& path)
{
    fur::Image image = fur::loadImage(path, 256).image;
    fur::Image rgba(image.width, image.height, 4);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            for (int c = 0; c < 3; ++c) {
                const float v = std::max(image.at(x, y, image.channels >= 3 ? c : 0), 0.0f);
                rgba.at(x, y, c) = v / (1.0f + v);
            }
            rgba.at(x, y, 3) = 1.0f;
        }
    return toQImage(rgba);
}

QString lightLabel(const fur::DirectionalLight& l, int index)
{
    return QObject::tr("Light %1: %2°, %3°, ×%4 (%5)")
               .arg(index + 1)
               .arg(l.azimuthDegrees, 0, 'f', 0)
               .arg(l.elevationDegrees, 0, 'f', 0)
               .arg(l.intensity, 0, 'g', 3)
               .arg(l.space == fur::LightSpace::Camera ? QObject::tr("camera") : QObject::tr("world")) +
           (l.shadows ? QObject::tr(", shadows") : QString());
}

} // namespace

LightingPanel::LightingPanel(Prompter& prompter, QWidget* parent) : QWidget(parent), m_prompter(prompter)
{
    auto* layout = new QVBoxLayout(this);

    auto* lights = new QGroupBox(tr("Lights"), this);
    auto* lightsLayout = new QVBoxLayout(lights);
    m_list = new QListWidget(lights);
    m_list->setMaximumHeight(100);
    lightsLayout->addWidget(m_list);
    auto* buttons = new QHBoxLayout;
    m_add = new QPushButton(tr("Add"), lights);
    m_remove = new QPushButton(tr("Remove"), lights);
    buttons->addWidget(m_add);
    buttons->addWidget(m_remove);
    lightsLayout->addLayout(buttons);
    m_lightCount = new QLabel(lights);
    m_lightCount->setWordWrap(true);
    lightsLayout->addWidget(m_lightCount);
    m_lightControls = new QWidget(lights);
    auto* form = new QFormLayout(m_lightControls);
    form->setContentsMargins(0, 0, 0, 0);
    m_azimuth = new NumberControl(angleSpec(fur::limits::kLightAngle), m_lightControls);
    m_elevation = new NumberControl(angleSpec(fur::limits::kLightElevation), m_lightControls);
    m_intensity = new NumberControl(
        {fur::limits::kLightIntensity.min, fur::limits::kLightIntensity.max, 0.0, 4.0, 3, false, {}},
        m_lightControls);
    m_lightColour = new ColourButton(prompter, m_lightControls);
    m_space = new QComboBox(m_lightControls);
    m_space->addItem(tr("Camera"), int(fur::LightSpace::Camera));
    m_space->addItem(tr("World"), int(fur::LightSpace::World));
    m_space->setToolTip(tr("Camera: the light orbits with the view. World: the model turns under it"));
    m_azimuth->setToolTip(
        tr("Camera: from the eye towards the view's right. World: about the mesh's up from its front. "
           "Ctrl-drag in the viewport turns the first light"));
    form->addRow(tr("Azimuth"), m_azimuth);
    form->addRow(tr("Elevation"), m_elevation);
    form->addRow(tr("Intensity"), m_intensity);
    form->addRow(tr("Colour"), m_lightColour);
    m_shadows = new QCheckBox(tr("Casts shadows"), m_lightControls);
    m_shadows->setToolTip(tr("Lit presets: the body hides the fur and the parts behind it from this light "
                             "(a shadow map from the light, drawn every frame)"));
    form->addRow(tr("Fixed to"), m_space);
    form->addRow(QString(), m_shadows);
    lightsLayout->addWidget(m_lightControls);
    auto* mapForm = new QFormLayout;
    mapForm->setContentsMargins(0, 0, 0, 0);
    m_shadowMapSize = new QComboBox(lights);
    for (const int size : {512, 1024, 2048, 4096})
        m_shadowMapSize->addItem(tr("%1 × %1").arg(size), size);
    m_shadowMapSize->setToolTip(tr("Texels on a side of each shadowed light's map, which spans the model and "
                                   "its fur: larger is sharper and slower"));
    mapForm->addRow(tr("Shadow map"), m_shadowMapSize);
    lightsLayout->addLayout(mapForm);
    layout->addWidget(lights);

    auto* ambient = new QGroupBox(tr("Ambient"), this);
    auto* ambientForm = new QFormLayout(ambient);
    m_ambient = new QComboBox(ambient);
    m_ambient->addItem(tr("None"), int(fur::AmbientKind::None));
    m_ambient->addItem(tr("Hemisphere"), int(fur::AmbientKind::Hemisphere));
    m_ambient->addItem(tr("Environment"), int(fur::AmbientKind::Environment));
    m_sky = new ColourButton(prompter, ambient);
    m_ground = new ColourButton(prompter, ambient);
    m_ambientIntensity = new NumberControl(
        {fur::limits::kLightIntensity.min, fur::limits::kLightIntensity.max, 0.0, 4.0, 3, false, {}},
        ambient);
    m_environmentButton = new QPushButton(tr("Choose HDR…"), ambient);
    m_environmentThumbnail = new QLabel(ambient);
    m_environmentThumbnail->setMinimumHeight(64);
    m_environmentRotation = new NumberControl(angleSpec(fur::limits::kEnvironmentRotation), ambient);
    m_environmentRotation->setToolTip(
        tr("The environment turned about the world's up: its light on the fur and its backdrop together"));
    m_backdrop = new QComboBox(ambient);
    m_backdrop->addItem(tr("Background colour"), int(fur::Backdrop::Colour));
    m_backdrop->addItem(tr("Environment"), int(fur::Backdrop::Environment));
    m_backdrop->addItem(tr("Environment, blurred"), int(fur::Backdrop::BlurredEnvironment));
    m_backdrop->setToolTip(tr("Behind lit fur: the preset's background colour, or the environment image "
                              "sharp or out of focus (through the exposure and tone curve)"));
    ambientForm->addRow(tr("Type"), m_ambient);
    ambientForm->addRow(tr("Sky"), m_sky);
    ambientForm->addRow(tr("Ground"), m_ground);
    ambientForm->addRow(tr("Intensity"), m_ambientIntensity);
    ambientForm->addRow(tr("Environment"), m_environmentButton);
    ambientForm->addRow(m_environmentThumbnail);
    ambientForm->addRow(tr("Rotation"), m_environmentRotation);
    ambientForm->addRow(tr("Backdrop"), m_backdrop);
    layout->addWidget(ambient);

    // The lit frame's look: exposure and tone curve (fur/lighting/tone_mapping.hpp).
    auto* look = new QGroupBox(tr("Look (lit presets)"), this);
    auto* lookForm = new QFormLayout(look);
    m_exposure = new NumberControl(
        {fur::limits::kExposure.min, fur::limits::kExposure.max, -4.0, 4.0, 1, false, QStringLiteral(" EV")},
        look);
    m_exposure->setToolTip(tr("Brighter or darker in stops: each one doubles or halves the lit frame"));
    m_toneMapping = new QComboBox(look);
    m_toneMapping->addItem(tr("None (clip)"), int(fur::ToneMapping::None));
    m_toneMapping->addItem(tr("Filmic"), int(fur::ToneMapping::Filmic));
    m_toneMapping->setToolTip(tr("Filmic rolls bright fur and bare parts off towards white instead of "
                                 "clipping them (the ACES film curve)"));
    lookForm->addRow(tr("Exposure"), m_exposure);
    lookForm->addRow(tr("Tone mapping"), m_toneMapping);
    layout->addWidget(look);

    auto* files = new QGroupBox(tr("Stage"), this);
    auto* filesLayout = new QHBoxLayout(files);
    m_loadStage = new QPushButton(tr("Load…"), files);
    m_saveStage = new QPushButton(tr("Save…"), files);
    m_resetStage = new QPushButton(tr("Reset"), files);
    m_loadStage->setToolTip(tr("Read a stage file (the format fur render --stage reads)"));
    m_saveStage->setToolTip(tr("Write these lights and this ambient as a stage file for fur render --stage"));
    m_resetStage->setToolTip(
        tr("Back to the default stage: key, fill and rim lights under a soft hemisphere"));
    filesLayout->addWidget(m_loadStage);
    filesLayout->addWidget(m_saveStage);
    filesLayout->addWidget(m_resetStage);
    layout->addWidget(files);
    layout->addStretch();

    const auto editLight = [this](auto change) {
        const int i = selectedLight();
        if (i < 0)
            return;
        fur::Stage s = m_stage;
        change(s.lights[std::size_t(i)]);
        edited(s);
    };
    connect(m_list, &QListWidget::currentRowChanged, this, [this] {
        refresh();
        emit lightSelected(selectedLight());
    });
    connect(m_add, &QPushButton::clicked, this, [this] {
        if (int(m_stage.lights.size()) >= fur::kMaxStageLights)
            return;
        fur::Stage s = m_stage;
        s.lights.push_back({30.0, 30.0, glm::dvec3(1.0), 0.5, fur::LightSpace::Camera});
        edited(s);
        m_list->setCurrentRow(int(s.lights.size()) - 1);
    });
    connect(m_remove, &QPushButton::clicked, this, [this] {
        const int i = selectedLight();
        if (i < 0)
            return;
        fur::Stage s = m_stage;
        s.lights.erase(s.lights.begin() + i);
        edited(s);
    });
    connect(m_azimuth, &NumberControl::edited, this, [editLight](double v, bool) {
        editLight([v](fur::DirectionalLight& l) { l.azimuthDegrees = v; });
    });
    connect(m_elevation, &NumberControl::edited, this, [editLight](double v, bool) {
        editLight([v](fur::DirectionalLight& l) { l.elevationDegrees = v; });
    });
    connect(m_intensity, &NumberControl::edited, this,
            [editLight](double v, bool) { editLight([v](fur::DirectionalLight& l) { l.intensity = v; }); });
    connect(m_lightColour, &ColourButton::colourChosen, this,
            [editLight](const glm::dvec3& c) { editLight([c](fur::DirectionalLight& l) { l.colour = c; }); });
    connect(m_space, &QComboBox::activated, this, [this, editLight] {
        const auto space = fur::LightSpace(m_space->currentData().toInt());
        editLight([space](fur::DirectionalLight& l) { l.space = space; });
    });
    connect(m_shadows, &QCheckBox::clicked, this,
            [editLight](bool on) { editLight([on](fur::DirectionalLight& l) { l.shadows = on; }); });
    connect(m_shadowMapSize, &QComboBox::activated, this, [this] {
        fur::Stage s = m_stage;
        s.shadowMapSize = m_shadowMapSize->currentData().toInt();
        edited(s);
    });
    connect(m_ambient, &QComboBox::activated, this, [this] {
        const auto kind = fur::AmbientKind(m_ambient->currentData().toInt());
        if (kind == fur::AmbientKind::Environment && m_stage.ambient.environmentFile.empty()) {
            chooseEnvironment(); // nothing to show until a file is chosen
            return;
        }
        fur::Stage s = m_stage;
        s.ambient.kind = kind;
        if (kind == fur::AmbientKind::Hemisphere && s.ambient.sky == glm::dvec3(0.0) &&
            s.ambient.ground == glm::dvec3(0.0))
            s.ambient = fur::defaultStage().ambient;
        edited(s);
    });
    const auto editAmbient = [this](auto change) {
        fur::Stage s = m_stage;
        change(s.ambient);
        edited(s);
    };
    connect(m_sky, &ColourButton::colourChosen, this,
            [editAmbient](const glm::dvec3& c) { editAmbient([c](fur::Ambient& a) { a.sky = c; }); });
    connect(m_ground, &ColourButton::colourChosen, this,
            [editAmbient](const glm::dvec3& c) { editAmbient([c](fur::Ambient& a) { a.ground = c; }); });
    connect(m_ambientIntensity, &NumberControl::edited, this,
            [editAmbient](double v, bool) { editAmbient([v](fur::Ambient& a) { a.intensity = v; }); });
    connect(m_environmentButton, &QPushButton::clicked, this, &LightingPanel::chooseEnvironment);
    connect(m_environmentRotation, &NumberControl::edited, this,
            [editAmbient](double v, bool) { editAmbient([v](fur::Ambient& a) { a.rotationDegrees = v; }); });
    connect(m_backdrop, &QComboBox::activated, this, [this] {
        fur::Stage s = m_stage;
        s.backdrop = fur::Backdrop(m_backdrop->currentData().toInt());
        edited(s);
    });
    connect(m_exposure, &NumberControl::edited, this, [this](double v, bool) {
        fur::Stage s = m_stage;
        s.exposure = v;
        edited(s);
    });
    connect(m_toneMapping, &QComboBox::activated, this, [this] {
        fur::Stage s = m_stage;
        s.toneMapping = fur::ToneMapping(m_toneMapping->currentData().toInt());
        edited(s);
    });
    connect(m_loadStage, &QPushButton::clicked, this, &LightingPanel::loadStage);
    connect(m_saveStage, &QPushButton::clicked, this, &LightingPanel::saveStage);
    connect(m_resetStage, &QPushButton::clicked, this, [this] { edited(fur::defaultStage()); });

    showStage(fur::defaultStage());
}

void LightingPanel::chooseEnvironment()
{
    const QString file = m_prompter.openFile(this, tr("Environment image"),
                                             tr("HDR images (*.hdr *.exr *.tif *.tiff);;All files (*)"));
    if (file.isEmpty()) {
        refresh(); // the combo box goes back to what the stage has
        return;
    }
    try {
        const std::string path = QFileInfo(file).absoluteFilePath().toStdString();
        const fur::LoadedEnvironment env = fur::loadEnvironment(path);
        fur::Stage s = m_stage;
        fur::useEnvironment(s.ambient, path, env);
        m_environmentThumbnail->setPixmap(
            QPixmap::fromImage(environmentPreview(path)).scaledToWidth(200, Qt::SmoothTransformation));
        edited(s);
    } catch (const std::exception& e) {
        refresh();
        emit fileFailed(tr("Environment image"), QString::fromUtf8(e.what()));
    }
}

void LightingPanel::loadStage()
{
    const QString file =
        m_prompter.openFile(this, tr("Load stage"), tr("Stage files (*.json);;All files (*)"));
    if (file.isEmpty())
        return;
    try {
        const std::string path = QFileInfo(file).absoluteFilePath().toStdString();
        // Kept absolute in memory, as a chosen environment is: the stage
        // lives on in the settings, away from the file's folder.
        std::vector<std::string> warnings;
        edited(fur::withEnvironmentAbsolute(fur::loadStageFile(path, &warnings),
                                            QFileInfo(file).absolutePath().toStdString()));
        for (const std::string& w : warnings)
            emit notice(QString::fromStdString(w));
    } catch (const std::exception& e) {
        emit fileFailed(tr("Load stage"), QString::fromUtf8(e.what()));
    }
}

void LightingPanel::saveStage()
{
    const QString file = m_prompter.saveFile(this, tr("Save stage"), QStringLiteral("stage.json"),
                                             tr("Stage files (*.json);;All files (*)"));
    if (file.isEmpty())
        return;
    try {
        fur::saveStageFile(
            fur::withEnvironmentRelative(m_stage, QFileInfo(file).absolutePath().toStdString()),
            QFileInfo(file).absoluteFilePath().toStdString());
    } catch (const std::exception& e) {
        emit fileFailed(tr("Save stage"), QString::fromUtf8(e.what()));
    }
}

void LightingPanel::selectLight(int light)
{
    if (light >= 0 && light < int(m_stage.lights.size()))
        m_list->setCurrentRow(light);
}

int LightingPanel::selectedLight() const
{
    const int row = m_list->currentRow();
    return row >= 0 && row < int(m_stage.lights.size()) ? row : -1;
}

NumberControl* LightingPanel::number(const QString& key) const
{
    if (key == QLatin1String("azimuth"))
        return m_azimuth;
    if (key == QLatin1String("elevation"))
        return m_elevation;
    if (key == QLatin1String("intensity"))
        return m_intensity;
    if (key == QLatin1String("ambientIntensity"))
        return m_ambientIntensity;
    if (key == QLatin1String("exposure"))
        return m_exposure;
    if (key == QLatin1String("environmentRotation"))
        return m_environmentRotation;
    return nullptr;
}

void LightingPanel::edited(const fur::Stage& stage)
{
    if (stage == m_stage)
        return;
    showStage(stage);
    emit stageChanged(m_stage);
}

void LightingPanel::showStage(const fur::Stage& stage)
{
    const bool environmentChanged = stage.ambient.environmentFile != m_stage.ambient.environmentFile;
    m_stage = stage;
    if (environmentChanged) {
        m_environmentThumbnail->clear();
        if (!stage.ambient.environmentFile.empty()) {
            try {
                m_environmentThumbnail->setPixmap(
                    QPixmap::fromImage(environmentPreview(stage.ambient.environmentFile))
                        .scaledToWidth(200, Qt::SmoothTransformation));
            } catch (const std::exception&) {
                m_environmentThumbnail->setText(tr("(cannot read the environment image)"));
            }
        }
    }
    refresh();
}

void LightingPanel::refresh()
{
    const QSignalBlocker blockList(m_list);
    const int row = std::clamp(m_list->currentRow(), 0, std::max(int(m_stage.lights.size()) - 1, 0));
    m_list->clear();
    for (std::size_t i = 0; i < m_stage.lights.size(); ++i)
        m_list->addItem(lightLabel(m_stage.lights[i], int(i)));
    if (!m_stage.lights.empty())
        m_list->setCurrentRow(row);
    const int i = selectedLight();
    m_lightControls->setEnabled(i >= 0);
    m_remove->setEnabled(i >= 0);
    const bool full = int(m_stage.lights.size()) >= fur::kMaxStageLights;
    m_add->setEnabled(!full);
    const QString limit = tr("A stage holds at most %1 lights: the fur's shaders light with up to %1.")
                              .arg(fur::kMaxStageLights);
    m_add->setToolTip(
        full ? limit : tr("Add a light (%1 of %2)").arg(m_stage.lights.size() + 1).arg(fur::kMaxStageLights));
    m_lightCount->setText(full ? limit : QString());
    m_lightCount->setVisible(full);
    if (i >= 0) {
        const fur::DirectionalLight& l = m_stage.lights[std::size_t(i)];
        m_azimuth->setValue(l.azimuthDegrees);
        m_elevation->setValue(l.elevationDegrees);
        m_intensity->setValue(l.intensity);
        m_lightColour->setColour(l.colour);
        const QSignalBlocker block(m_space);
        m_space->setCurrentIndex(m_space->findData(int(l.space)));
        const QSignalBlocker blockShadows(m_shadows);
        m_shadows->setChecked(l.shadows);
    }
    {
        // A stage file's size that is not one of the choices is shown as itself.
        const QSignalBlocker block(m_shadowMapSize);
        int at = m_shadowMapSize->findData(m_stage.shadowMapSize);
        if (at < 0) {
            m_shadowMapSize->addItem(tr("%1 × %1").arg(m_stage.shadowMapSize), m_stage.shadowMapSize);
            at = m_shadowMapSize->count() - 1;
        }
        m_shadowMapSize->setCurrentIndex(at);
    }
    const fur::Ambient& a = m_stage.ambient;
    {
        const QSignalBlocker block(m_ambient);
        m_ambient->setCurrentIndex(m_ambient->findData(int(a.kind)));
    }
    m_sky->setColour(a.sky);
    m_ground->setColour(a.ground);
    m_sky->setEnabled(a.kind == fur::AmbientKind::Hemisphere);
    m_ground->setEnabled(a.kind == fur::AmbientKind::Hemisphere);
    m_ambientIntensity->setValue(a.intensity);
    m_exposure->setValue(m_stage.exposure);
    {
        const QSignalBlocker block(m_toneMapping);
        m_toneMapping->setCurrentIndex(m_toneMapping->findData(int(m_stage.toneMapping)));
    }
    m_ambientIntensity->setEnabled(a.kind != fur::AmbientKind::None);
    // Both belong to an environment; the choice is kept while another ambient is shown.
    const bool environment = a.kind == fur::AmbientKind::Environment;
    m_environmentRotation->setValue(a.rotationDegrees);
    m_environmentRotation->setEnabled(environment);
    {
        const QSignalBlocker block(m_backdrop);
        m_backdrop->setCurrentIndex(m_backdrop->findData(int(m_stage.backdrop)));
    }
    m_backdrop->setEnabled(environment);
}

} // namespace furstudio
