#include "scene_bar.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSettings>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QToolButton>
#include <cmath>

namespace furstudio {

QString SceneBar::settingsKey(const QString& setting, QString meshSource)
{
    return "viewport/" + setting + "/" + meshSource.replace('/', '|');
}

SceneBar::SceneBar(Viewport& viewport, QWidget* parent) : QWidget(parent), m_viewport(viewport)
{
    auto* row = new QHBoxLayout(this);
    row->setContentsMargins(4, 2, 4, 2);

    m_clip = new QComboBox(this);
    m_clip->setObjectName("clip");
    m_clip->setToolTip(tr("The glTF animation clip that poses the mesh"));
    m_clip->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    m_play = new QToolButton(this);
    m_play->setObjectName("play");
    m_play->setCheckable(true);
    m_play->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
    m_play->setToolTip(tr("Play or pause the clip"));
    m_scrub = new QSlider(Qt::Horizontal, this);
    m_scrub->setObjectName("scrub");
    m_scrub->setRange(0, kScrubSteps);
    m_scrub->setMinimumWidth(160);
    m_scrub->setToolTip(tr("Time in the clip"));
    m_time = new QLabel(this);
    m_time->setObjectName("clipTime");
    m_time->setMinimumWidth(90);
    m_speed = new QDoubleSpinBox(this);
    m_speed->setObjectName("speed");
    m_speed->setRange(0.05, 8.0);
    m_speed->setSingleStep(0.25);
    m_speed->setDecimals(2);
    m_speed->setSuffix(tr("x"));
    m_speed->setValue(1.0);
    m_speed->setToolTip(tr("Playback speed"));
    m_loop = new QCheckBox(tr("Loop"), this);
    m_loop->setObjectName("loop");
    m_loop->setChecked(true);
    m_follow = new QCheckBox(tr("Follow"), this);
    m_follow->setObjectName("follow");
    m_follow->setToolTip(tr("The camera follows the character as the clip moves it (remembered)"));
    m_follow->setChecked(QSettings().value("viewport/cameraFollow", false).toBool());
    m_viewport.setCameraFollow(m_follow->isChecked());

    m_scaleMode = new QComboBox(this);
    m_scaleMode->setObjectName("furScaleMode");
    m_scaleMode->addItem(tr("Fit to mesh"), int(fur::FurScale::Mode::Fit));
    m_scaleMode->addItem(tr("Real size"), int(fur::FurScale::Mode::RealSize));
    m_scaleMode->addItem(tr("Custom"), int(fur::FurScale::Mode::Value));
    m_scaleMode->setToolTip(
        tr("How long the preset's fur is on this mesh: fit sizes it as on the demo box, real "
           "size reads the mesh's units (glTF: metres; a preset unit is 1 cm)"));
    m_scaleValue = new QDoubleSpinBox(this);
    m_scaleValue->setObjectName("furScaleValue");
    m_scaleValue->setRange(1e-6, 1e6);
    m_scaleValue->setDecimals(6);
    m_scaleValue->setToolTip(tr("Mesh units per preset unit; editing it makes the scale custom"));

    row->addWidget(new QLabel(tr("Clip"), this));
    row->addWidget(m_clip);
    row->addWidget(m_play);
    row->addWidget(m_scrub, 1);
    row->addWidget(m_time);
    row->addWidget(m_speed);
    row->addWidget(m_loop);
    row->addWidget(m_follow);
    row->addSpacing(16);
    row->addWidget(new QLabel(tr("Fur scale"), this));
    row->addWidget(m_scaleMode);
    row->addWidget(m_scaleValue);

    connect(m_clip, &QComboBox::currentIndexChanged, this, &SceneBar::clipChosen);
    connect(m_play, &QToolButton::toggled, this, [this](bool on) {
        m_viewport.setClipPlaying(on);
        m_play->setIcon(style()->standardIcon(on ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
    });
    connect(m_scrub, &QSlider::valueChanged, this, [this](int v) {
        if (m_scrub->isSliderDown())
            m_viewport.noteInteraction(); // scrubbing: lighter frames until it stops
        m_viewport.setClipTime(duration() * v / kScrubSteps);
    });
    connect(m_speed, &QDoubleSpinBox::valueChanged, &m_viewport, &Viewport::setClipSpeed);
    connect(m_loop, &QCheckBox::toggled, &m_viewport, &Viewport::setClipLoop);
    connect(m_follow, &QCheckBox::toggled, this, [this](bool on) {
        QSettings().setValue("viewport/cameraFollow", on);
        m_viewport.setCameraFollow(on);
    });
    connect(&m_viewport, &Viewport::clipTimeChanged, this, &SceneBar::showClipTime);
    connect(&m_viewport, &Viewport::clipPlayingChanged, this, [this](bool playing) {
        QSignalBlocker block(m_play);
        m_play->setChecked(playing);
        m_play->setIcon(style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
    });
    connect(m_scaleMode, &QComboBox::currentIndexChanged, this, [this] {
        const auto mode = fur::FurScale::Mode(m_scaleMode->currentData().toInt());
        // Custom starts from the value shown, so choosing it changes nothing yet.
        m_viewport.setFurScale({mode, m_scaleValue->value()});
        scaleEdited();
    });
    connect(m_scaleValue, &QDoubleSpinBox::editingFinished, this, [this] {
        if (std::abs(m_scaleValue->value() - m_viewport.furScale()) <= 1e-12 * m_viewport.furScale())
            return;
        m_viewport.setFurScale({fur::FurScale::Mode::Value, m_scaleValue->value()});
        scaleEdited();
    });
    showMesh("box");
}

void SceneBar::showMesh(const QString& source)
{
    m_source = source;
    {
        const QSignalBlocker block(m_clip);
        m_clip->clear();
        const fur::Rig& rig = m_viewport.rig();
        m_clip->addItem(rig.clips.empty() ? tr("No animation") : tr("Rest pose"));
        for (const fur::AnimationClip& clip : rig.clips)
            m_clip->addItem(QString::fromStdString(clip.name));
        m_clip->setEnabled(!rig.clips.empty());
    }
    clipChosen(0);
    const QString saved = QSettings().value(settingsKey("furScale", source)).toString();
    if (const std::optional<fur::FurScale> scale = fur::parseFurScale(saved.toStdString()))
        m_viewport.setFurScale(*scale);
    showScale();
}

void SceneBar::setFurScale(const fur::FurScale& scale)
{
    m_viewport.setFurScale(scale);
    scaleEdited();
}

void SceneBar::showClip(int clip, double seconds)
{
    m_clip->setCurrentIndex(clip + 1);
    m_viewport.setClipTime(seconds);
}

void SceneBar::clipChosen(int index)
{
    m_viewport.setClip(index - 1);
    const bool clip = m_viewport.clip() >= 0;
    {
        const QSignalBlocker block(m_play);
        m_play->setChecked(false);
        m_play->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
    }
    for (QWidget* w : std::initializer_list<QWidget*>{m_play, m_scrub, m_speed, m_loop, m_follow})
        w->setEnabled(clip);
    showClipTime(0.0);
}

double SceneBar::duration() const
{
    const int clip = m_viewport.clip();
    return clip >= 0 ? m_viewport.rig().clips[std::size_t(clip)].duration : 0.0;
}

void SceneBar::showClipTime(double seconds)
{
    const double d = duration();
    {
        const QSignalBlocker block(m_scrub);
        m_scrub->setValue(d > 0.0 ? int(std::lround(seconds / d * kScrubSteps)) : 0);
    }
    m_time->setText(m_viewport.clip() >= 0 ? tr("%1 / %2 s").arg(seconds, 0, 'f', 2).arg(d, 0, 'f', 2)
                                           : QString());
}

void SceneBar::scaleEdited()
{
    QSettings().setValue(settingsKey("furScale", m_source),
                         QString::fromStdString(fur::toString(m_viewport.furScaleSetting())));
    showScale();
}

void SceneBar::showScale()
{
    const QSignalBlocker blockMode(m_scaleMode);
    const QSignalBlocker blockValue(m_scaleValue);
    m_scaleMode->setCurrentIndex(m_scaleMode->findData(int(m_viewport.furScaleSetting().mode)));
    m_scaleValue->setValue(m_viewport.furScale());
}

} // namespace furstudio
