#pragma once
// The parameter dock: a control for every preset value, grouped (Shells,
// Colour, Textures, Wind, Length, Shading, Quality), each row made from the
// preset field table (fur/preset/preset_fields.hpp: label, range, slider,
// tooltip). Each control reports a whole new preset; the window validates
// and applies it.
#include <fur/material/material_textures.hpp>
#include <fur/preset/preset.hpp>
#include <fur/preset/preset_fields.hpp>
#include <fur/render/render_types.hpp>

#include <QLabel>
#include <QScrollArea>
#include <QString>
#include <functional>
#include <map>
#include <string_view>
#include <vector>

class QCheckBox;
class QComboBox;
class QFormLayout;
class QLineEdit;
class QToolButton;
class QVBoxLayout;

namespace furstudio {

struct NumberSpec;
class ColourButton;
class NumberControl;
class Prompter;
class RampEditor;

class TextureSlotEditor;

class ParameterPanel : public QScrollArea {
    Q_OBJECT
public:
    explicit ParameterPanel(Prompter& prompter, QWidget* parent = nullptr);

    // Shows `preset` in every control without reporting edits.
    void showPreset(const fur::Preset& preset, const QString& presetPath);
    // The images the renderer got, for the texture thumbnails (only when they changed).
    void showTextures(const fur::MaterialTextures& textures);
    void setAnimating(bool on);
    // What the last frame drew, beside "Shells drawn": the count and why
    // (authored, asked, the LOD rule's, a close-up's added shells).
    void showDrawnShells(const fur::FrameStats& stats);
    QLabel* drawnShellsLabel() const { return m_drawnShells; }

    // Controls by key, e.g. "shells.layers", "textures.mipmaps" (tests drive them).
    NumberControl* number(const QString& key) const;
    QCheckBox* checkBox(const QString& key) const;
    QComboBox* comboBox(const QString& key) const;
    TextureSlotEditor* slotEditor(const QString& key) const;
    ColourButton* colourButton(const QString& key) const;
    RampEditor* rampEditor() const { return m_ramp; }
    QCheckBox* animateBox() const { return m_animate; }
    QStringList numberKeys() const;

    // The groups fold: a click on a group's title hides its rows or shows
    // them again, remembered between runs (QSettings "parameters/collapsed").
    QStringList groupNames() const;
    bool isGroupCollapsed(const QString& name) const;
    void setGroupCollapsed(const QString& name, bool collapsed);
    QToolButton* groupHeader(const QString& name) const;
    // The filter box above the groups: only the rows whose label holds its
    // text (any case) show, in every group with one, folded or not; empty,
    // every row again and the groups as they were folded.
    QLineEdit* filterBox() const { return m_filter; }
    // Whether a row shows now: the rows of a folded group do not; the label
    // is the row's, "Fur length" (a row spanning the group: its widget's key).
    bool isRowShown(const QString& group, const QString& label) const;

    static QString text(std::string_view utf8);

signals:
    void presetEdited(const fur::Preset& preset, const QString& description, const QString& key,
                      bool continuing);
    void animationToggled(bool on);

private:
    using Getter = std::function<double(const fur::Preset&)>;
    using Setter = std::function<void(fur::Preset&, double)>;
    struct Group {
        QString name;
        QToolButton* header = nullptr;
        QWidget* body = nullptr;
        QFormLayout* form = nullptr;
    };
    QFormLayout* addGroup(const QString& title);
    const Group* findGroup(const QString& name) const;
    void applyFolding();
    // A row's label as the filter matches it (a spanning row: its widget's object name).
    static QString rowLabel(const QFormLayout* form, int row);
    void addNumber(QFormLayout* form, const QString& key, const QString& label, const NumberSpec& spec,
                   Getter get, Setter set);
    void addCheck(QFormLayout* form, const QString& key, const QString& label,
                  std::function<bool(const fur::Preset&)> get, std::function<void(fur::Preset&, bool)> set);
    // A combo box of (label, value) items for an enum-like value.
    void addChoice(QFormLayout* form, const QString& key, const QString& label, const QString& toolTip,
                   const std::vector<std::pair<QString, int>>& items,
                   std::function<int(const fur::Preset&)> get, std::function<void(fur::Preset&, int)> set);
    void addColour(QFormLayout* form, const QString& key, const QString& label,
                   std::function<glm::dvec3(const fur::Preset&)> get,
                   std::function<void(fur::Preset&, const glm::dvec3&)> set);
    void addFieldRow(QFormLayout* form, const fur::PresetField& field);
    void addCustomRow(QFormLayout* form, const fur::PresetField& field);
    void addStrandMaskView(QFormLayout* form);
    void addShadingEnabling();
    void addSlot(QFormLayout* form, const QString& key, const QString& label, fur::TextureUse use,
                 fur::TextureSlot fur::TextureSettings::*member);

    Prompter& m_prompter;
    QVBoxLayout* m_layout;
    fur::Preset m_preset;
    QString m_presetPath;
    std::map<QString, QImage> m_thumbnails;
    std::vector<std::function<void(const fur::Preset&)>> m_refreshers;
    std::map<QString, NumberControl*> m_numbers;
    std::map<QString, QCheckBox*> m_checks;
    std::map<QString, QComboBox*> m_combos;
    fur::MaterialTextures m_textures; // as last shown: the thumbnails are made from it
    std::map<QString, TextureSlotEditor*> m_slots;
    std::map<QString, ColourButton*> m_colours;
    std::map<QString, fur::TextureSlot fur::TextureSettings::*> m_slotMembers;
    QLabel* m_drawnShells = nullptr;
    RampEditor* m_ramp = nullptr;
    QCheckBox* m_animate = nullptr;
    QLineEdit* m_name = nullptr;
    QLineEdit* m_filter = nullptr;
    std::vector<Group> m_groups;
};

} // namespace furstudio
