#pragma once
// The Lighting dock: the preview's light stage (fur/lighting/stage.hpp),
// not part of any preset. Lights (add, remove, azimuth, elevation, colour,
// intensity, fixed to the world or the camera, casting the body's shadow
// or not, and the shadow maps' size), the ambient (none, a
// hemisphere, an HDR environment with a thumbnail, its rotation, shown or
// not behind the fur), the look (exposure, tone curve), and the whole stage
// loaded from or saved to a stage file (the format `fur render --stage`
// reads) or reset to the default. Every change reports the whole new
// stage; the window remembers it between runs.
#include <fur/lighting/stage.hpp>

#include <QWidget>

class QCheckBox;
class QComboBox;
class QLabel;
class QListWidget;
class QPushButton;

namespace furstudio {

class ColourButton;
class NumberControl;
class Prompter;

class LightingPanel : public QWidget {
    Q_OBJECT
public:
    explicit LightingPanel(Prompter& prompter, QWidget* parent = nullptr);

    const fur::Stage& stage() const { return m_stage; }
    // Shows `stage` without reporting it.
    void showStage(const fur::Stage& stage);
    int selectedLight() const;
    // Selects light `light` in the list (a viewport gizmo picked it).
    void selectLight(int light);

    // For the tests: the controls by name ("azimuth", "elevation",
    // "intensity", "ambientIntensity", "environmentRotation", "exposure"),
    // buttons and lists.
    NumberControl* number(const QString& key) const;
    QPushButton* addButton() const { return m_add; }
    QPushButton* removeButton() const { return m_remove; }
    QPushButton* environmentButton() const { return m_environmentButton; }
    QPushButton* loadStageButton() const { return m_loadStage; }
    QPushButton* saveStageButton() const { return m_saveStage; }
    QPushButton* resetStageButton() const { return m_resetStage; }
    QLabel* lightCountLabel() const { return m_lightCount; }
    QComboBox* ambientBox() const { return m_ambient; }
    QComboBox* spaceBox() const { return m_space; }
    QComboBox* toneMappingBox() const { return m_toneMapping; }
    QComboBox* backdropBox() const { return m_backdrop; }
    QCheckBox* shadowsBox() const { return m_shadows; }
    QComboBox* shadowMapSizeBox() const { return m_shadowMapSize; }
    QListWidget* lightList() const { return m_list; }
    ColourButton* lightColour() const { return m_lightColour; }
    QLabel* environmentThumbnail() const { return m_environmentThumbnail; }

signals:
    void stageChanged(const fur::Stage& stage);
    // The list's selection moved (-1: no light).
    void lightSelected(int light);
    // An environment image or a stage file could not be read, or a stage
    // file written (the stage is unchanged); `title` says which.
    void fileFailed(const QString& title, const QString& message);
    // A stage file was read with something the user should know (an
    // environment image's NaN texels replaced, downscaled).
    void notice(const QString& message);

private:
    void edited(const fur::Stage& stage);
    void refresh();
    void chooseEnvironment();
    void loadStage();
    void saveStage();

    Prompter& m_prompter;
    fur::Stage m_stage;
    QListWidget* m_list = nullptr;
    QPushButton* m_add = nullptr;
    QPushButton* m_remove = nullptr;
    NumberControl* m_azimuth = nullptr;
    NumberControl* m_elevation = nullptr;
    NumberControl* m_intensity = nullptr;
    ColourButton* m_lightColour = nullptr;
    QComboBox* m_space = nullptr;
    QCheckBox* m_shadows = nullptr;
    QComboBox* m_shadowMapSize = nullptr;
    QComboBox* m_ambient = nullptr;
    ColourButton* m_sky = nullptr;
    ColourButton* m_ground = nullptr;
    NumberControl* m_ambientIntensity = nullptr;
    NumberControl* m_environmentRotation = nullptr;
    QComboBox* m_backdrop = nullptr;
    NumberControl* m_exposure = nullptr;
    QComboBox* m_toneMapping = nullptr;
    QPushButton* m_environmentButton = nullptr;
    QLabel* m_environmentThumbnail = nullptr;
    QWidget* m_lightControls = nullptr;
    QLabel* m_lightCount = nullptr;
    QPushButton* m_loadStage = nullptr;
    QPushButton* m_saveStage = nullptr;
    QPushButton* m_resetStage = nullptr;
};

} // namespace furstudio
