#include "texture_slot_editor.hpp"

#include "number_control.hpp"
#include "prompter.hpp"

#include <fur/preset/preset_io.hpp>

#include <QComboBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMimeData>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>
#include <cctype>
#include <climits>

namespace furstudio {

namespace {

// A generator parameter's name in words: "rosetteSize" reads "Rosette size".
QString parameterLabel(const std::string& name)
{
    QString words;
    for (const char c : name) {
        if (std::isupper(static_cast<unsigned char>(c)) && !words.isEmpty())
            words += QLatin1Char(' ') + QChar(char(std::tolower(static_cast<unsigned char>(c))));
        else
            words += QChar(c);
    }
    if (!words.isEmpty())
        words[0] = words[0].toUpper();
    return words;
}

QString swatchStyle(const std::array<double, 3>& c)
{
    const QColor q = QColor::fromRgbF(float(std::clamp(c[0], 0.0, 1.0)), float(std::clamp(c[1], 0.0, 1.0)),
                                      float(std::clamp(c[2], 0.0, 1.0)));
    return QStringLiteral("background-color: %1;").arg(q.name());
}
} // namespace

QString TextureSlotEditor::imageFilter()
{
    return QObject::tr("Images (*.png *.jpg *.jpeg *.tif *.tiff *.tga *.bmp *.exr *.hdr);;All files (*)");
}

bool TextureSlotEditor::isImageFile(const QString& path)
{
    static const QStringList extensions{"png", "jpg", "jpeg", "tif", "tiff", "tga", "bmp", "exr", "hdr"};
    return extensions.contains(QFileInfo(path).suffix().toLower());
}

QImage TextureSlotEditor::thumbnail() const
{
    return m_thumbnail->pixmap().toImage();
}

void TextureSlotEditor::offerStrandChannel()
{
    const QSignalBlocker block(m_channel);
    m_channel->addItem(tr("Strand (red, green, blue)"), int(fur::MaskChannel::Strand));
}

TextureSlotEditor::TextureSlotEditor(const QString& slotName, fur::TextureUse use, Prompter& prompter,
                                     QWidget* parent)
    : QWidget(parent), m_slotName(slotName), m_use(use), m_prompter(prompter), m_thumbnail(new QLabel(this)),
      m_kind(new QComboBox(this)), m_filePage(new QWidget(this)), m_file(new QLineEdit(m_filePage)),
      m_channel(new QComboBox(m_filePage)), m_generatorPage(new QWidget(this)),
      m_generator(new QComboBox(m_generatorPage)), m_seed(new QSpinBox(m_generatorPage)),
      m_size(new QComboBox(m_generatorPage)), m_parameterForm(nullptr)
{
    setAcceptDrops(true);
    m_thumbnail->setFixedSize(kThumbnailSize, kThumbnailSize);
    m_thumbnail->setFrameShape(QFrame::StyledPanel);
    m_thumbnail->setAlignment(Qt::AlignCenter);
    m_thumbnail->setToolTip(tr("Drop an image file here"));

    m_kind->addItem(tr("None"), int(fur::TextureSlot::Kind::None));
    m_kind->addItem(tr("File"), int(fur::TextureSlot::Kind::File));
    m_kind->addItem(tr("Generator"), int(fur::TextureSlot::Kind::Generator));
    if (use == fur::TextureUse::Diffuse) {
        // Each furred part's own material colour (white on the built-in shapes).
        m_kind->addItem(tr("Mesh colour"), int(fur::TextureSlot::Kind::Mesh));
        m_kind->setItemData(m_kind->count() - 1,
                            tr("Each furred part's glTF base colour (factor times texture); white on the "
                               "built-in shapes"),
                            Qt::ToolTipRole);
    }
    auto* clear = new QPushButton(tr("Clear"), this);

    auto* top = new QGridLayout;
    top->addWidget(m_thumbnail, 0, 0, 3, 1);
    top->addWidget(m_kind, 0, 1);
    top->addWidget(clear, 1, 1, Qt::AlignLeft);
    if (use == fur::TextureUse::Diffuse) {
        // What a lit preset decodes the colours from (docs/shading.md,
        // "Linear light"); unlit presets show the values as they are.
        m_colourSpace = new QComboBox(this);
        m_colourSpace->setObjectName(QStringLiteral("colourSpace"));
        m_colourSpace->addItem(tr("sRGB colours"), int(fur::ColourSpace::Srgb));
        m_colourSpace->addItem(tr("Linear values"), int(fur::ColourSpace::Linear));
        m_colourSpace->setToolTip(
            tr("How a lit preset reads this image: as sRGB-encoded colours (painted "
               "textures, photos) decoded to linear light, or as linear values. An HDR "
               "image is linear either way; unlit presets use the values as they are."));
        top->addWidget(m_colourSpace, 2, 1);
        connect(m_colourSpace, &QComboBox::activated, this, [this] {
            fur::TextureSlot s = m_slot;
            s.colourSpace = fur::ColourSpace(m_colourSpace->currentData().toInt());
            edit(s);
        });
    }

    // File page: path, browse, channel (masks).
    auto* fileLayout = new QFormLayout(m_filePage);
    fileLayout->setContentsMargins(0, 0, 0, 0);
    m_file->setReadOnly(true);
    auto* browse = new QPushButton(tr("Browse…"), m_filePage);
    auto* fileRow = new QHBoxLayout;
    fileRow->addWidget(m_file, 1);
    fileRow->addWidget(browse);
    fileLayout->addRow(tr("File"), fileRow);
    const std::pair<const char*, fur::MaskChannel> channels[] = {
        {"Auto", fur::MaskChannel::Auto},   {"Red", fur::MaskChannel::Red},
        {"Green", fur::MaskChannel::Green}, {"Blue", fur::MaskChannel::Blue},
        {"Alpha", fur::MaskChannel::Alpha}, {"Luminance", fur::MaskChannel::Luminance}};
    for (const auto& [name, channel] : channels)
        m_channel->addItem(tr(name), int(channel));

    if (use == fur::TextureUse::Mask)
        fileLayout->addRow(tr("Channel"), m_channel);
    else
        m_channel->hide();

    // Generator page.
    auto* genLayout = new QFormLayout(m_generatorPage);
    genLayout->setContentsMargins(0, 0, 0, 0);
    for (const fur::GeneratorInfo& info : fur::textureGenerators())
        if (info.use == use)
            m_generator->addItem(QString::fromStdString(info.name), QString::fromStdString(info.name));
    m_seed->setRange(0, INT_MAX);
    for (int s = 64; s <= 4096; s *= 2)
        m_size->addItem(QString::number(s), s);
    genLayout->addRow(tr("Generator"), m_generator);
    genLayout->addRow(tr("Seed"), m_seed);
    genLayout->addRow(tr("Size"), m_size);
    m_parameterForm = genLayout;

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addLayout(top);
    layout->addWidget(m_filePage);
    layout->addWidget(m_generatorPage);

    connect(clear, &QPushButton::clicked, this, [this] { edit({}); });
    connect(m_kind, &QComboBox::activated, this, [this] {
        const auto kind = fur::TextureSlot::Kind(m_kind->currentData().toInt());
        if (kind == m_slot.kind)
            return;
        if (kind == fur::TextureSlot::Kind::None)
            edit({});
        else if (kind == fur::TextureSlot::Kind::Generator)
            edit(fur::TextureSlot::fromGenerator(defaultGenerator()));
        else if (kind == fur::TextureSlot::Kind::Mesh)
            edit(fur::TextureSlot::fromMesh());
        else {
            const QString path = m_prompter.openFile(this, tr("%1 texture").arg(m_slotName), imageFilter());
            if (!path.isEmpty())
                chooseFile(path);
            else
                showSlot(); // back to what the slot is
        }
    });
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString path = m_prompter.openFile(this, tr("%1 texture").arg(m_slotName), imageFilter());
        if (!path.isEmpty())
            chooseFile(path);
    });
    connect(m_channel, &QComboBox::activated, this, [this] {
        fur::TextureSlot s = m_slot;
        s.channel = fur::MaskChannel(m_channel->currentData().toInt());
        edit(s);
    });
    connect(m_generator, &QComboBox::activated, this, [this] {
        fur::TextureSlot s = m_slot;
        s.generator.name = m_generator->currentData().toString().toStdString();
        s.generator.numbers.clear();
        s.generator.colours.clear();
        edit(s);
    });
    connect(m_seed, &QSpinBox::valueChanged, this, [this](int seed) {
        fur::TextureSlot s = m_slot;
        s.generator.seed = std::uint64_t(seed);
        edit(s);
    });
    connect(m_size, &QComboBox::activated, this, [this] {
        fur::TextureSlot s = m_slot;
        s.generator.size = m_size->currentData().toInt();
        edit(s);
    });
    showSlot();
}

fur::GeneratorSpec TextureSlotEditor::defaultGenerator() const
{
    fur::GeneratorSpec spec;
    spec.name = m_generator->count() > 0 ? m_generator->itemData(0).toString().toStdString() : std::string();
    spec.seed = 1;
    spec.size = 256;
    return spec;
}

void TextureSlotEditor::setSlot(const fur::TextureSlot& slot, const QImage& thumbnail,
                                const QString& presetPath)
{
    m_slot = slot;
    m_presetPath = presetPath;
    if (thumbnail.isNull())
        m_thumbnail->setText(tr("none"));
    else
        m_thumbnail->setPixmap(QPixmap::fromImage(thumbnail));
    showSlot();
}

void TextureSlotEditor::chooseFile(const QString& path)
{
    fur::TextureSlot s = fur::TextureSlot::fromFile(QFileInfo(path).absoluteFilePath().toStdString());
    // Saved presets refer to their textures relative to themselves, so a
    // folder of preset and textures can move as a whole.
    if (!m_presetPath.isEmpty())
        s.file = fur::makePresetRelativePath(s.file, m_presetPath.toStdString());
    if (m_slot.kind == fur::TextureSlot::Kind::File)
        s.channel = m_slot.channel;
    if (m_slot.kind == fur::TextureSlot::Kind::File || m_slot.kind == fur::TextureSlot::Kind::Generator)
        s.colourSpace = m_slot.colourSpace; // another image of the same kind
    edit(s);
}

void TextureSlotEditor::edit(const fur::TextureSlot& slot, bool continuing)
{
    emit slotEdited(slot, continuing);
}

void TextureSlotEditor::showSlot()
{
    {
        const QSignalBlocker block(m_kind);
        m_kind->setCurrentIndex(m_kind->findData(int(m_slot.kind)));
    }
    m_filePage->setVisible(m_slot.kind == fur::TextureSlot::Kind::File);
    m_generatorPage->setVisible(m_slot.kind == fur::TextureSlot::Kind::Generator);
    m_file->setText(QString::fromStdString(m_slot.file));
    m_file->setToolTip(QString::fromStdString(m_slot.file));
    {
        const QSignalBlocker block(m_channel);
        m_channel->setCurrentIndex(m_channel->findData(int(m_slot.channel)));
    }
    if (m_colourSpace) {
        const QSignalBlocker block(m_colourSpace);
        m_colourSpace->setCurrentIndex(m_colourSpace->findData(int(m_slot.colourSpace)));
        m_colourSpace->setVisible(m_slot.kind == fur::TextureSlot::Kind::File ||
                                  m_slot.kind == fur::TextureSlot::Kind::Generator);
    }
    if (m_slot.kind != fur::TextureSlot::Kind::Generator)
        return;
    const QSignalBlocker b1(m_generator), b2(m_seed), b3(m_size);
    m_generator->setCurrentIndex(m_generator->findData(QString::fromStdString(m_slot.generator.name)));
    m_seed->setValue(int(std::min<std::uint64_t>(m_slot.generator.seed, INT_MAX)));
    int sizeIndex = m_size->findData(m_slot.generator.size);
    if (sizeIndex < 0) { // a size a preset file gave that is not a power of two
        m_size->addItem(QString::number(m_slot.generator.size), m_slot.generator.size);
        sizeIndex = m_size->count() - 1;
    }
    m_size->setCurrentIndex(sizeIndex);
    rebuildParameters();
}

void TextureSlotEditor::rebuildParameters()
{
    const fur::GeneratorInfo* info = fur::findGenerator(m_slot.generator.name);
    if (!info)
        return;
    if (m_parametersFor != info->name) {
        while (m_parameterForm->rowCount() > 3) // generator, seed, size stay
            m_parameterForm->removeRow(3);
        m_numbers.clear();
        m_colours.clear();
        m_parametersFor = info->name;
        for (const fur::GeneratorParam& param : info->params) {
            const QString label = parameterLabel(param.name);
            if (param.kind == fur::GeneratorParam::Kind::Number) {
                NumberSpec spec{param.minValue, param.maxValue, param.minValue, param.maxValue, 3, false, {}};
                auto* control = new NumberControl(spec, m_generatorPage);
                control->setToolTip(QString::fromStdString(param.description));
                const std::string name = param.name;
                connect(control, &NumberControl::edited, this, [this, name](double v, bool continuing) {
                    fur::TextureSlot s = m_slot;
                    s.generator.numbers[name] = v;
                    edit(s, continuing);
                });
                m_parameterForm->addRow(label, control);
                m_numbers.emplace_back(param.name, control);
            } else {
                auto* button = new QPushButton(m_generatorPage);
                button->setToolTip(QString::fromStdString(param.description));
                const std::string name = param.name;
                const std::array<double, 3> fallback = param.defaultColour;
                connect(button, &QPushButton::clicked, this, [this, name, fallback] {
                    const auto it = m_slot.generator.colours.find(name);
                    const std::array<double, 3> c =
                        it != m_slot.generator.colours.end() ? it->second : fallback;
                    const auto chosen = m_prompter.chooseColour(
                        this, QColor::fromRgbF(float(c[0]), float(c[1]), float(c[2])));
                    if (!chosen)
                        return;
                    fur::TextureSlot s = m_slot;
                    s.generator.colours[name] = {chosen->redF(), chosen->greenF(), chosen->blueF()};
                    edit(s);
                });
                m_parameterForm->addRow(label, button);
                m_colours.emplace_back(param.name, button);
            }
        }
    }
    for (const auto& [name, control] : m_numbers) {
        const auto it = m_slot.generator.numbers.find(name);
        for (const fur::GeneratorParam& param : info->params)
            if (param.name == name)
                control->setValue(it != m_slot.generator.numbers.end() ? it->second : param.defaultValue);
    }
    for (const auto& [name, button] : m_colours) {
        const auto it = m_slot.generator.colours.find(name);
        for (const fur::GeneratorParam& param : info->params)
            if (param.name == name)
                button->setStyleSheet(
                    swatchStyle(it != m_slot.generator.colours.end() ? it->second : param.defaultColour));
    }
}

void TextureSlotEditor::dragEnterEvent(QDragEnterEvent* event)
{
    const QList<QUrl> urls = event->mimeData()->urls();
    if (urls.size() == 1 && urls.front().isLocalFile() && isImageFile(urls.front().toLocalFile()))
        event->acceptProposedAction();
}

void TextureSlotEditor::dropEvent(QDropEvent* event)
{
    const QList<QUrl> urls = event->mimeData()->urls();
    if (urls.size() == 1 && urls.front().isLocalFile()) {
        chooseFile(urls.front().toLocalFile());
        event->acceptProposedAction();
    }
}

} // namespace furstudio
