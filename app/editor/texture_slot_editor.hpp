#pragma once
// One texture slot (diffuse, alpha or length): a thumbnail of what the
// renderer gets, the kind (none, file, generator; for the diffuse also the
// mesh's own colour), a file picker with
// drag-and-drop, the mask channel, and a generator with its seed, size and
// parameters; for the diffuse the colour space lit presets decode it from.
#include <fur/preset/preset.hpp>

#include <QWidget>
#include <vector>

class QComboBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;
class QWidget;

namespace furstudio {

class NumberControl;
class Prompter;

class TextureSlotEditor : public QWidget {
    Q_OBJECT
public:
    TextureSlotEditor(const QString& slotName, fur::TextureUse use, Prompter& prompter,
                      QWidget* parent = nullptr);

    // The slot as the preset has it, the image the renderer got for it (for
    // the thumbnail, at most kThumbnailSize) and the preset file's path (chosen files are stored
    // relative to it once the preset has been saved).
    void setSlot(const fur::TextureSlot& slot, const QImage& thumbnail, const QString& presetPath);
    // The alpha slot: a file's red, green and blue as the strand mask's
    // channels (docs/strand-shape.md) among the channel choices.
    void offerStrandChannel();
    QImage thumbnail() const; // as shown
    const fur::TextureSlot& slot() const { return m_slot; }

    static constexpr int kThumbnailSize = 64; // pixels, square

    // The file formats the image loader reads, for file dialogs.
    static QString imageFilter();
    static bool isImageFile(const QString& path);

    QComboBox* kindBox() const { return m_kind; }
    QComboBox* colourSpaceBox() const { return m_colourSpace; } // the diffuse's; null for data slots
    QComboBox* generatorBox() const { return m_generator; }
    QSpinBox* seedBox() const { return m_seed; }
    // Picks `path` as a file slot, exactly as the file dialog or a drop would.
    void chooseFile(const QString& path);

signals:
    void slotEdited(const fur::TextureSlot& slot, bool continuing);

protected:
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void showSlot();
    void rebuildParameters();
    void edit(const fur::TextureSlot& slot, bool continuing = false);
    fur::GeneratorSpec defaultGenerator() const;

    QString m_slotName;
    fur::TextureUse m_use;
    Prompter& m_prompter;
    fur::TextureSlot m_slot;
    QString m_presetPath;

    QLabel* m_thumbnail;
    QComboBox* m_kind;
    QComboBox* m_colourSpace = nullptr;
    QWidget* m_filePage;
    QLineEdit* m_file;
    QComboBox* m_channel;
    QWidget* m_generatorPage;
    QComboBox* m_generator;
    QSpinBox* m_seed;
    QComboBox* m_size;
    QFormLayout* m_parameterForm;
    std::string m_parametersFor; // the generator whose controls are built
    std::vector<std::pair<std::string, NumberControl*>> m_numbers;
    std::vector<std::pair<std::string, QPushButton*>> m_colours;
};

} // namespace furstudio
