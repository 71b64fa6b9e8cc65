#include "parameter_panel.hpp"

#include "colour_button.hpp"
#include "number_control.hpp"
#include "qimage_conversion.hpp"
#include "ramp_editor.hpp"
#include "texture_slot_editor.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLineEdit>
#include <QSignalBlocker>
#include <QVBoxLayout>
#include <cmath>
#include <fur/image/image.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace furstudio {

namespace {

NumberSpec spec(fur::Range range, double sliderMin, double sliderMax, int decimals, bool logarithmic = false,
                QString suffix = {})
{
    return {range.min, range.max, sliderMin, sliderMax, decimals, logarithmic, std::move(suffix)};
}

constexpr fur::Range kLayerRange{double(fur::limits::kMinLayers), double(fur::limits::kMaxLayers)};

// Wind direction as the user thinks of it: an azimuth about +Z and an
// elevation above the XY plane, in degrees.
double azimuthDegrees(const glm::dvec3& d)
{
    return glm::degrees(std::atan2(d.y, d.x));
}
double elevationDegrees(const glm::dvec3& d)
{
    const double len = glm::length(d);
    return len > 0.0 ? glm::degrees(std::asin(std::clamp(d.z / len, -1.0, 1.0))) : 0.0;
}
glm::dvec3 directionFrom(double azimuth, double elevation)
{
    const double a = glm::radians(azimuth), e = glm::radians(elevation);
    glm::dvec3 d(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
    // Exact zeros where the angles say so, so files stay readable (1, 0, 0).
    for (int i = 0; i < 3; ++i)
        if (std::abs(d[i]) < 1e-12)
            d[i] = 0.0;
    return d;
}

} // namespace

ParameterPanel::ParameterPanel(Prompter& prompter, QWidget* parent)
    : QScrollArea(parent), m_prompter(prompter), m_layout(nullptr)
{
    auto* content = new QWidget(this);
    m_layout = new QVBoxLayout(content);
    setWidget(content);
    setWidgetResizable(true);
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setMinimumWidth(340);

    // Preset
    QFormLayout* presetForm = addGroup(tr("Preset"));
    m_name = new QLineEdit(this);
    presetForm->addRow(tr("Name"), m_name);
    connect(m_name, &QLineEdit::editingFinished, this, [this] {
        fur::Preset p = m_preset;
        p.name = m_name->text().toStdString();
        if (p.name != m_preset.name)
            emit presetEdited(p, tr("Name"), QStringLiteral("name"), false);
    });
    m_refreshers.push_back([this](const fur::Preset& p) {
        const QSignalBlocker block(m_name);
        m_name->setText(QString::fromStdString(p.name));
    });

    // Shells
    QFormLayout* shells = addGroup(tr("Shells"));
    // Length and sampling apart: the length is layers x thickness (the
    // file keeps the demo's two numbers); the shell count is how finely it
    // is drawn; the authored layers are the ramp's steps. Each keeps the
    // fur's length.
    addNumber(
        shells, "shells.length", tr("Fur length"),
        spec({fur::limits::kThickness.min, fur::limits::kThickness.max}, 0.05, 40.0, 4, true),
        [](const fur::Preset& p) { return p.shells.length(); },
        [](fur::Preset& p, double v) {
            p.shells.thickness =
                std::clamp(v / p.shells.layers, fur::limits::kThickness.min, fur::limits::kThickness.max);
        });
    addNumber(
        shells, "shells.count", tr("Shells drawn"), spec(kLayerRange, 1, 128, 0),
        [](const fur::Preset& p) { return p.shells.count > 0 ? p.shells.count : p.shells.layers; },
        [](fur::Preset& p, double v) {
            const int count = int(std::lround(v));
            p.shells.count = count == p.shells.layers ? 0 : count;
        });
    addNumber(
        shells, "shells.layers", tr("Authored layers"), spec(kLayerRange, 1, 128, 0),
        [](const fur::Preset& p) { return p.shells.layers; },
        [](fur::Preset& p, double v) {
            const double length = p.shells.length();
            p.shells.layers = int(std::lround(v));
            p.shells.thickness = std::clamp(length / p.shells.layers, fur::limits::kThickness.min,
                                            fur::limits::kThickness.max);
            if (p.shells.count == p.shells.layers)
                p.shells.count = 0;
        });
    addCheck(
        shells, "shells.opacityCorrection", tr("Opacity correction"),
        [](const fur::Preset& p) { return p.shells.opacityCorrection; },
        [](fur::Preset& p, bool v) { p.shells.opacityCorrection = v; });

    // Colour
    QFormLayout* colour = addGroup(tr("Colour"));
    m_ramp = new RampEditor(m_prompter, this);
    colour->addRow(m_ramp);
    connect(m_ramp, &RampEditor::rampEdited, this, [this](const fur::ColourRamp& ramp, bool continuing) {
        fur::Preset p = m_preset;
        p.ramp = ramp;
        emit presetEdited(p, tr("Colour ramp"), QStringLiteral("ramp"), continuing);
    });
    m_refreshers.push_back([this](const fur::Preset& p) { m_ramp->setRamp(p.ramp); });

    // Textures
    QFormLayout* textures = addGroup(tr("Textures"));
    addSlot(textures, "textures.diffuse", tr("Diffuse"), fur::TextureUse::Diffuse,
            &fur::TextureSettings::diffuse);
    addSlot(textures, "textures.alpha", tr("Alpha"), fur::TextureUse::Mask, &fur::TextureSettings::alpha);
    // Which of the strand mask's channels the alpha thumbnail shows (a view,
    // not the preset's: no undo step; docs/strand-shape.md).
    auto* maskView = new QComboBox(this);
    maskView->setObjectName("textures.alpha.view");
    maskView->addItem(tr("Profile (red)"), 0);
    maskView->addItem(tr("Strand random (green)"), 1);
    maskView->addItem(tr("Strand id (blue)"), 2);
    maskView->setToolTip(tr("The strand mask's channel the thumbnail shows"));
    textures->addRow(tr("Alpha shows"), maskView);
    m_combos["textures.alpha.view"] = maskView;
    connect(maskView, &QComboBox::currentIndexChanged, this, [this] { showTextures(m_textures); });
    addSlot(textures, "textures.length", tr("Length"), fur::TextureUse::Mask, &fur::TextureSettings::length);
    addNumber(
        textures, "textures.uvScale.u", tr("UV tiling U"), spec(fur::limits::kUvScale, 0.1, 16.0, 3, true),
        [](const fur::Preset& p) { return p.textures.uvScale.x; },
        [](fur::Preset& p, double v) { p.textures.uvScale.x = v; });
    addNumber(
        textures, "textures.uvScale.v", tr("UV tiling V"), spec(fur::limits::kUvScale, 0.1, 16.0, 3, true),
        [](const fur::Preset& p) { return p.textures.uvScale.y; },
        [](fur::Preset& p, double v) { p.textures.uvScale.y = v; });
    addNumber(
        textures, "textures.uvOffset.u", tr("UV offset U"), spec(fur::limits::kUvOffset, -1.0, 1.0, 3),
        [](const fur::Preset& p) { return p.textures.uvOffset.x; },
        [](fur::Preset& p, double v) { p.textures.uvOffset.x = v; });
    addNumber(
        textures, "textures.uvOffset.v", tr("UV offset V"), spec(fur::limits::kUvOffset, -1.0, 1.0, 3),
        [](const fur::Preset& p) { return p.textures.uvOffset.y; },
        [](fur::Preset& p, double v) { p.textures.uvOffset.y = v; });
    addCheck(
        textures, "textures.mipmaps", tr("Mipmaps"), [](const fur::Preset& p) { return p.textures.mipmaps; },
        [](fur::Preset& p, bool v) { p.textures.mipmaps = v; });

    // Wind
    QFormLayout* wind = addGroup(tr("Wind"));
    m_animate = new QCheckBox(tr("Animate"), this);
    m_animate->setChecked(true);
    m_animate->setToolTip(tr("Runs the clock for the wind and the turntable (not saved in the preset)"));
    wind->addRow(m_animate);
    connect(m_animate, &QCheckBox::toggled, this, &ParameterPanel::animationToggled);
    addNumber(
        wind, "wind.waveScale", tr("Wave scale"), spec(fur::limits::kWaveScale, 0.0, 3.0, 3),
        [](const fur::Preset& p) { return p.wind.waveScale; },
        [](fur::Preset& p, double v) { p.wind.waveScale = v; });
    addNumber(
        wind, "wind.stiffness", tr("Stiffness"), spec(fur::limits::kStiffness, 0.0, 8.0, 3),
        [](const fur::Preset& p) { return p.wind.stiffness; },
        [](fur::Preset& p, double v) { p.wind.stiffness = v; });
    addNumber(
        wind, "wind.wavePeriod", tr("Wave period"), spec(fur::limits::kPeriod, 0.1, 30.0, 3, true, " s"),
        [](const fur::Preset& p) { return p.wind.wavePeriod; },
        [](fur::Preset& p, double v) { p.wind.wavePeriod = v; });
    addNumber(
        wind, "wind.gustPeriod", tr("Gust period"), spec(fur::limits::kPeriod, 0.1, 60.0, 3, true, " s"),
        [](const fur::Preset& p) { return p.wind.gustPeriod; },
        [](fur::Preset& p, double v) { p.wind.gustPeriod = v; });
    addNumber(
        wind, "wind.gustDepth", tr("Gust depth"), spec(fur::limits::kGustDepth, 0.0, 1.0, 3),
        [](const fur::Preset& p) { return p.wind.gustDepth; },
        [](fur::Preset& p, double v) { p.wind.gustDepth = v; });
    addNumber(
        wind, "wind.azimuth", tr("Direction"), spec({-180.0, 180.0}, -180.0, 180.0, 1, false, "°"),
        [](const fur::Preset& p) { return azimuthDegrees(p.wind.direction); },
        [](fur::Preset& p, double v) {
            p.wind.direction = directionFrom(v, elevationDegrees(p.wind.direction));
        });
    addNumber(
        wind, "wind.elevation", tr("Elevation"), spec({-90.0, 90.0}, -90.0, 90.0, 1, false, "°"),
        [](const fur::Preset& p) { return elevationDegrees(p.wind.direction); },
        [](fur::Preset& p, double v) {
            p.wind.direction = directionFrom(azimuthDegrees(p.wind.direction), v);
        });
    addNumber(
        wind, "wind.strength", tr("Strength"), spec(fur::limits::kWindStrength, 0.0, 20.0, 3),
        [](const fur::Preset& p) { return p.wind.strength; },
        [](fur::Preset& p, double v) { p.wind.strength = v; });
    addNumber(
        wind, "wind.speed", tr("Animation speed"), spec(fur::limits::kSpeed, 0.0, 4.0, 3, false, "×"),
        [](const fur::Preset& p) { return p.wind.speed; },
        [](fur::Preset& p, double v) { p.wind.speed = v; });

    // Motion: strands lag behind an animated mesh's own movement.
    QFormLayout* motion = addGroup(tr("Motion"));
    addNumber(
        motion, "motion.strength", tr("Lag"), spec(fur::limits::kMotionStrength, 0.0, 0.5, 3, false, " s"),
        [](const fur::Preset& p) { return p.motion.strength; },
        [](fur::Preset& p, double v) { p.motion.strength = v; });
    addNumber(
        motion, "motion.maxBend", tr("Maximum bend"), spec(fur::limits::kMotionMaxBend, 0.0, 20.0, 3),
        [](const fur::Preset& p) { return p.motion.maxBend; },
        [](fur::Preset& p, double v) { p.motion.maxBend = v; });

    // Grooming: the direction map's comb and gravity (docs/grooming.md).
    QFormLayout* groom = addGroup(tr("Grooming"));
    addSlot(groom, "textures.direction", tr("Direction"), fur::TextureUse::Direction,
            &fur::TextureSettings::direction);
    addNumber(
        groom, "groom.strength", tr("Comb strength"), spec(fur::limits::kGroomStrength, 0.0, 1.0, 3),
        [](const fur::Preset& p) { return p.groom.strength; },
        [](fur::Preset& p, double v) { p.groom.strength = v; });
    addNumber(
        groom, "groom.profile", tr("Comb profile"), spec(fur::limits::kGroomProfile, 0.25, 4.0, 3, true),
        [](const fur::Preset& p) { return p.groom.profile; },
        [](fur::Preset& p, double v) { p.groom.profile = v; });
    addNumber(
        groom, "groom.gravity", tr("Gravity"), spec(fur::limits::kGravity, 0.0, 1.0, 3),
        [](const fur::Preset& p) { return p.groom.gravity; },
        [](fur::Preset& p, double v) { p.groom.gravity = v; });
    addCheck(
        groom, "groom.meshDown", tr("Gravity along the mesh's down"),
        [](const fur::Preset& p) { return p.groom.gravityDirection == glm::dvec3(0.0); },
        // Off: glTF's down (-Y) to start from, editable below.
        [](fur::Preset& p, bool v) {
            p.groom.gravityDirection = v ? glm::dvec3(0.0) : glm::dvec3(0.0, -1.0, 0.0);
        });
    const char* axes[3] = {"X", "Y", "Z"};
    for (int axis = 0; axis < 3; ++axis)
        addNumber(
            groom, QString("groom.gravityDirection.%1").arg(QChar('x' + axis)),
            tr("Gravity %1 (world)").arg(axes[axis]), spec({-1.0, 1.0}, -1.0, 1.0, 3),
            [axis](const fur::Preset& p) { return p.groom.gravityDirection[axis]; },
            [axis](fur::Preset& p, double v) {
                // All three at 0 is the mesh's down again.
                p.groom.gravityDirection[axis] = v;
            });

    // Strand shape (docs/strand-shape.md): all at their defaults, the
    // demo's flat mask.
    QFormLayout* strand = addGroup(tr("Strand shape"));
    struct StrandNumber {
        const char* key;
        QString label;
        NumberSpec spec;
        double fur::StrandSettings::*field;
    };
    const StrandNumber strandNumbers[] = {
        {"strand.rootThickness", tr("Root thickness"), spec(fur::limits::kStrandThickness, 0.05, 1.0, 3),
         &fur::StrandSettings::rootThickness},
        {"strand.tipThickness", tr("Tip thickness"), spec(fur::limits::kStrandThickness, 0.05, 1.0, 3),
         &fur::StrandSettings::tipThickness},
        {"strand.lengthVariation", tr("Length variation"), spec(fur::limits::kLengthVariation, 0.0, 1.0, 3),
         &fur::StrandSettings::lengthVariation},
        {"strand.density", tr("Strand density"), spec(fur::limits::kStrandDensity, 0.25, 8.0, 3, true),
         &fur::StrandSettings::density},
        {"strand.curlRadius", tr("Curl radius"),
         spec(fur::limits::kCurlRadius, 0.0, 8.0, 2, false, tr(" texels")), &fur::StrandSettings::curlRadius},
        {"strand.curlTurns", tr("Curl turns"), spec(fur::limits::kCurlTurns, 0.0, 6.0, 2),
         &fur::StrandSettings::curlTurns},
        {"strand.clumping", tr("Clumping"), spec(fur::limits::kClumping, 0.0, 1.0, 3),
         &fur::StrandSettings::clumping},
        {"strand.clumps", tr("Clumps across"), spec(fur::limits::kClumps, 1.0, 64.0, 1, true),
         &fur::StrandSettings::clumps},
    };
    for (const StrandNumber& n : strandNumbers) {
        const auto field = n.field;
        addNumber(
            strand, n.key, n.label, n.spec, [field](const fur::Preset& p) { return p.strand.*field; },
            [field](fur::Preset& p, double v) { p.strand.*field = v; });
    }
    // Fins: strength 0 is none (the demo).
    addNumber(
        strand, "fins.strength", tr("Fins"), spec(fur::limits::kFinStrength, 0.0, 1.0, 3),
        [](const fur::Preset& p) { return p.fins.strength; },
        [](fur::Preset& p, double v) { p.fins.strength = v; });
    addNumber(
        strand, "fins.fade", tr("Fin fade"), spec(fur::limits::kFinFade, 1.0, 16.0, 2, true),
        [](const fur::Preset& p) { return p.fins.fade; }, [](fur::Preset& p, double v) { p.fins.fade = v; });

    // Length
    QFormLayout* length = addGroup(tr("Length"));
    addChoice(
        length, "length.source", tr("Source"), tr("Where the per-area fur length comes from"),
        {{tr("Uniform"), int(fur::LengthSource::None)},
         {tr("Mesh vertices"), int(fur::LengthSource::Vertex)},
         {tr("Length texture"), int(fur::LengthSource::Texture)}},
        [](const fur::Preset& p) { return int(p.length.source); },
        [](fur::Preset& p, int v) { p.length.source = fur::LengthSource(v); });
    addChoice(
        length, "length.mapSpace", tr("Map UVs"),
        tr("How the length texture is read: tiled like the strand mask, or once over the mesh's own UVs "
           "(a painted map)"),
        {{tr("Tiled"), int(fur::LengthMapSpace::Tiled)}, {tr("Mesh"), int(fur::LengthMapSpace::Mesh)}},
        [](const fur::Preset& p) { return int(p.length.mapSpace); },
        [](fur::Preset& p, int v) { p.length.mapSpace = fur::LengthMapSpace(v); });
    addNumber(
        length, "length.scale", tr("Length scale"), spec(fur::limits::kLengthScale, 0.0, 3.0, 3),
        [](const fur::Preset& p) { return p.length.scale; },
        [](fur::Preset& p, double v) { p.length.scale = v; });

    addShadingGroup();

    // Quality
    QFormLayout* quality = addGroup(tr("Quality"));
    addCheck(
        quality, "shells.cullBackFaces", tr("Cull back-facing shells"),
        [](const fur::Preset& p) { return p.shells.cullBackFaces; },
        [](fur::Preset& p, bool v) { p.shells.cullBackFaces = v; });
    addCheck(
        quality, "lod.enabled", tr("Adaptive shell count"),
        [](const fur::Preset& p) { return p.lod.enabled; },
        [](fur::Preset& p, bool v) { p.lod.enabled = v; });
    addNumber(
        quality, "lod.minShells", tr("Minimum shells"), spec(kLayerRange, 1, 64, 0),
        [](const fur::Preset& p) { return p.lod.minShells; },
        [](fur::Preset& p, double v) { p.lod.minShells = int(std::lround(v)); });
    addNumber(
        quality, "lod.shellsPerPixel", tr("Shells per pixel"),
        spec(fur::limits::kShellsPerPixel, 0.1, 16.0, 3, true),
        [](const fur::Preset& p) { return p.lod.shellsPerPixel; },
        [](fur::Preset& p, double v) { p.lod.shellsPerPixel = v; });
    // Far fur's prefiltered shells (docs/benchmarks.md): 0 turns them off.
    addNumber(
        quality, "lod.prefilterDepth", tr("Prefilter below (px)"),
        spec(fur::limits::kPrefilterDepth, 0.0, 32.0, 2),
        [](const fur::Preset& p) { return p.lod.prefilterDepth; },
        [](fur::Preset& p, double v) { p.lod.prefilterDepth = v; });
    addNumber(
        quality, "lod.prefilterParallax", tr("Prefiltered px a shell"),
        spec(fur::limits::kPrefilterParallax, 0.0, 16.0, 2),
        [](const fur::Preset& p) { return p.lod.prefilterParallax; },
        [](fur::Preset& p, double v) { p.lod.prefilterParallax = v; });
    m_layout->addStretch();
}

// The preset's shading (docs/shading.md): the model and, for hair, every
// term. The stage that lights it is the Lighting dock's.
void ParameterPanel::addShadingGroup()
{
    using fur::Preset;
    namespace lim = fur::limits;
    QFormLayout* form = addGroup(tr("Shading"));
    addChoice(
        form, "shading.model", tr("Model"),
        tr("Unlit: the original demo's diffuse × ramp. Hair: lit by the stage in the Lighting dock"),
        {{tr("Unlit"), int(fur::ShadingModel::Unlit)}, {tr("Hair"), int(fur::ShadingModel::Hair)}},
        [](const Preset& p) { return int(p.shading.model); },
        [](Preset& p, int v) { p.shading.model = fur::ShadingModel(v); });
    addNumber(
        form, "shading.normalBlend", tr("Surface diffuse"), spec(lim::kUnitInterval, 0.0, 1.0, 3),
        [](const Preset& p) { return p.shading.normalBlend; },
        [](Preset& p, double v) { p.shading.normalBlend = v; });
    addNumber(
        form, "shading.wrap", tr("Wrap"), spec(lim::kUnitInterval, 0.0, 1.0, 3),
        [](const Preset& p) { return p.shading.wrap; }, [](Preset& p, double v) { p.shading.wrap = v; });
    const auto lobe = [&](const QString& prefix, const QString& name,
                          fur::SpecularLobe fur::ShadingSettings::*member) {
        addColour(
            form, prefix + ".colour", name + tr(" colour"),
            [member](const Preset& p) { return (p.shading.*member).colour; },
            [member](Preset& p, const glm::dvec3& c) { (p.shading.*member).colour = c; });
        addNumber(
            form, prefix + ".strength", name + tr(" strength"), spec(lim::kLobeStrength, 0.0, 2.0, 3),
            [member](const Preset& p) { return (p.shading.*member).strength; },
            [member](Preset& p, double v) { (p.shading.*member).strength = v; });
        addNumber(
            form, prefix + ".exponent", name + tr(" exponent"),
            spec(lim::kLobeExponent, 1.0, 1024.0, 1, true),
            [member](const Preset& p) { return (p.shading.*member).exponent; },
            [member](Preset& p, double v) { (p.shading.*member).exponent = v; });
        addNumber(
            form, prefix + ".shift", name + tr(" shift"), spec(lim::kLobeShift, -0.5, 0.5, 3),
            [member](const Preset& p) { return (p.shading.*member).shift; },
            [member](Preset& p, double v) { (p.shading.*member).shift = v; });
    };
    lobe("shading.primary", tr("Primary"), &fur::ShadingSettings::primary);
    lobe("shading.secondary", tr("Secondary"), &fur::ShadingSettings::secondary);
    addChoice(
        form, "shading.secondaryMask", tr("Secondary mask"), tr("What breaks up the secondary highlight"),
        {{tr("None"), int(fur::SpecularMask::None)},
         {tr("Strand mask"), int(fur::SpecularMask::Strand)},
         {tr("Noise"), int(fur::SpecularMask::Noise)}},
        [](const Preset& p) { return int(p.shading.secondaryMask); },
        [](Preset& p, int v) { p.shading.secondaryMask = fur::SpecularMask(v); });
    addNumber(
        form, "shading.maskScale", tr("Noise scale"), spec(lim::kMaskScale, 0.5, 128.0, 2, true),
        [](const Preset& p) { return p.shading.maskScale; },
        [](Preset& p, double v) { p.shading.maskScale = v; });
    addColour(
        form, "shading.rimColour", tr("Rim colour"), [](const Preset& p) { return p.shading.rimColour; },
        [](Preset& p, const glm::dvec3& c) { p.shading.rimColour = c; });
    addNumber(
        form, "shading.rimStrength", tr("Rim strength"), spec(lim::kLobeStrength, 0.0, 2.0, 3),
        [](const Preset& p) { return p.shading.rimStrength; },
        [](Preset& p, double v) { p.shading.rimStrength = v; });
    addNumber(
        form, "shading.rimPower", tr("Rim power"), spec(lim::kRimPower, 0.0, 8.0, 2),
        [](const Preset& p) { return p.shading.rimPower; },
        [](Preset& p, double v) { p.shading.rimPower = v; });
    addNumber(
        form, "shading.rimFocus", tr("Rim focus"), spec(lim::kRimPower, 0.0, 8.0, 2),
        [](const Preset& p) { return p.shading.rimFocus; },
        [](Preset& p, double v) { p.shading.rimFocus = v; });
    addNumber(
        form, "shading.occlusion", tr("Occlusion"), spec(lim::kUnitInterval, 0.0, 1.0, 3),
        [](const Preset& p) { return p.shading.occlusion; },
        [](Preset& p, double v) { p.shading.occlusion = v; });
    addNumber(
        form, "shading.occlusionCurve", tr("Occlusion curve"), spec(lim::kOcclusionCurve, 0.1, 8.0, 2, true),
        [](const Preset& p) { return p.shading.occlusionCurve; },
        [](Preset& p, double v) { p.shading.occlusionCurve = v; });
    // The hair terms mean nothing to an unlit preset: shown, but disabled.
    m_refreshers.push_back([this](const Preset& p) {
        for (const auto& [key, control] : m_numbers)
            if (key.startsWith(QLatin1String("shading.")))
                control->setEnabled(p.shading.lit());
        for (const auto& [key, button] : m_colours)
            if (key.startsWith(QLatin1String("shading.")))
                button->setEnabled(p.shading.lit());
        m_combos.at(QStringLiteral("shading.secondaryMask"))->setEnabled(p.shading.lit());
    });
}

void ParameterPanel::addChoice(QFormLayout* form, const QString& key, const QString& label,
                               const QString& toolTip, const std::vector<std::pair<QString, int>>& items,
                               std::function<int(const fur::Preset&)> get,
                               std::function<void(fur::Preset&, int)> set)
{
    auto* box = new QComboBox(this);
    for (const auto& [text, value] : items)
        box->addItem(text, value);
    box->setToolTip(toolTip);
    form->addRow(label, box);
    m_combos[key] = box;
    connect(box, &QComboBox::activated, this, [this, box, key, label, set] {
        fur::Preset p = m_preset;
        set(p, box->currentData().toInt());
        emit presetEdited(p, label, key, false);
    });
    m_refreshers.push_back([box, get](const fur::Preset& p) {
        const QSignalBlocker block(box);
        box->setCurrentIndex(box->findData(get(p)));
    });
}

void ParameterPanel::addColour(QFormLayout* form, const QString& key, const QString& label,
                               std::function<glm::dvec3(const fur::Preset&)> get,
                               std::function<void(fur::Preset&, const glm::dvec3&)> set)
{
    auto* button = new ColourButton(m_prompter, this);
    form->addRow(label, button);
    m_colours[key] = button;
    connect(button, &ColourButton::colourChosen, this, [this, key, label, set](const glm::dvec3& c) {
        fur::Preset p = m_preset;
        set(p, c);
        emit presetEdited(p, label, key, false);
    });
    m_refreshers.push_back([button, get](const fur::Preset& p) { button->setColour(get(p)); });
}

ColourButton* ParameterPanel::colourButton(const QString& key) const
{
    const auto it = m_colours.find(key);
    return it == m_colours.end() ? nullptr : it->second;
}

QFormLayout* ParameterPanel::addGroup(const QString& title)
{
    auto* box = new QGroupBox(title, widget());
    auto* form = new QFormLayout(box);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    m_layout->addWidget(box);
    return form;
}

void ParameterPanel::addNumber(QFormLayout* form, const QString& key, const QString& label,
                               const NumberSpec& s, Getter get, Setter set)
{
    auto* control = new NumberControl(s, this);
    form->addRow(label, control);
    m_numbers[key] = control;
    connect(control, &NumberControl::edited, this, [this, key, label, set](double v, bool continuing) {
        fur::Preset p = m_preset;
        set(p, v);
        emit presetEdited(p, label, key, continuing);
    });
    m_refreshers.push_back([control, get](const fur::Preset& p) { control->setValue(get(p)); });
}

void ParameterPanel::addCheck(QFormLayout* form, const QString& key, const QString& label,
                              std::function<bool(const fur::Preset&)> get,
                              std::function<void(fur::Preset&, bool)> set)
{
    auto* box = new QCheckBox(label, this);
    form->addRow(box);
    m_checks[key] = box;
    connect(box, &QCheckBox::toggled, this, [this, key, label, set](bool on) {
        fur::Preset p = m_preset;
        set(p, on);
        emit presetEdited(p, label, key, false);
    });
    m_refreshers.push_back([box, get](const fur::Preset& p) {
        const QSignalBlocker block(box);
        box->setChecked(get(p));
    });
}

void ParameterPanel::addSlot(QFormLayout* form, const QString& key, const QString& label, fur::TextureUse use,
                             fur::TextureSlot fur::TextureSettings::*member)
{
    auto* editor = new TextureSlotEditor(label, use, m_prompter, this);
    if (key == "textures.alpha")
        editor->offerStrandChannel();
    auto* box = new QGroupBox(label, this);
    auto* layout = new QVBoxLayout(box);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(editor);
    form->addRow(box);
    m_slots[key] = editor;
    m_slotMembers[key] = member;
    connect(editor, &TextureSlotEditor::slotEdited, this,
            [this, key, label, member](const fur::TextureSlot& slot, bool continuing) {
                fur::Preset p = m_preset;
                p.textures.*member = slot;
                emit presetEdited(p, tr("%1 texture").arg(label), key, continuing);
            });
    m_refreshers.push_back([this, editor, key, member](const fur::Preset& p) {
        editor->setSlot(p.textures.*member, m_thumbnails[key], m_presetPath);
    });
}

void ParameterPanel::showPreset(const fur::Preset& preset, const QString& presetPath)
{
    m_preset = preset;
    m_presetPath = presetPath;
    for (const auto& refresh : m_refreshers)
        refresh(preset);
}

void ParameterPanel::showTextures(const fur::MaterialTextures& textures)
{
    // Scaled once here, not at every edit that refreshes the slot editors.
    const auto thumbnail = [](const fur::Image& image) {
        const QImage full = toQImage(image);
        return full.isNull()
                   ? full
                   : full.scaled(TextureSlotEditor::kThumbnailSize, TextureSlotEditor::kThumbnailSize,
                                 Qt::KeepAspectRatio, Qt::SmoothTransformation);
    };
    m_thumbnails["textures.diffuse"] = thumbnail(textures.diffuse);
    // One of the strand mask's channels, grey (a one-channel mask has its red alone).
    m_textures = textures;
    const int channel = std::min(m_combos["textures.alpha.view"]->currentData().toInt(),
                                 std::max(textures.alpha.channels - 1, 0));
    m_thumbnails["textures.alpha"] = thumbnail(fur::channelAsGrey(textures.alpha, channel));
    m_thumbnails["textures.length"] = thumbnail(textures.length);
    // A direction map as red and green (blue 0), 0.5 each where it does not bend.
    m_thumbnails["textures.direction"] = thumbnail(fur::redGreenAsRgb(textures.direction));
    for (const auto& [key, editor] : m_slots)
        editor->setSlot(m_preset.textures.*m_slotMembers[key], m_thumbnails[key], m_presetPath);
}

void ParameterPanel::setAnimating(bool on)
{
    const QSignalBlocker block(m_animate);
    m_animate->setChecked(on);
}

NumberControl* ParameterPanel::number(const QString& key) const
{
    const auto it = m_numbers.find(key);
    return it == m_numbers.end() ? nullptr : it->second;
}

QCheckBox* ParameterPanel::checkBox(const QString& key) const
{
    const auto it = m_checks.find(key);
    return it == m_checks.end() ? nullptr : it->second;
}

QComboBox* ParameterPanel::comboBox(const QString& key) const
{
    const auto it = m_combos.find(key);
    return it == m_combos.end() ? nullptr : it->second;
}

TextureSlotEditor* ParameterPanel::slotEditor(const QString& key) const
{
    const auto it = m_slots.find(key);
    return it == m_slots.end() ? nullptr : it->second;
}

QStringList ParameterPanel::numberKeys() const
{
    QStringList keys;
    for (const auto& [key, control] : m_numbers)
        keys << key;
    return keys;
}

} // namespace furstudio
