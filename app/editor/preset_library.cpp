#include "preset_library.hpp"

#include <fur/preset/builtin_presets.hpp>
#include <fur/preset/preset_io.hpp>

#include <QDir>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

namespace furstudio {

namespace {
constexpr int kIconSize = 88;
enum Role { KindRole = Qt::UserRole, SourceRole };
enum Kind { Builtin, File };
} // namespace

PresetLibrary::PresetLibrary(QWidget* parent)
    : QWidget(parent), m_list(new QListWidget(this)), m_folderLabel(new QLabel(this))
{
    m_list->setViewMode(QListView::IconMode);
    m_list->setIconSize(QSize(kIconSize, kIconSize));
    m_list->setGridSize(QSize(kIconSize + 24, kIconSize + 34));
    m_list->setResizeMode(QListView::Adjust);
    m_list->setMovement(QListView::Static);
    m_list->setWordWrap(true);
    auto* folderButton = new QPushButton(tr("Folder…"), this);
    folderButton->setToolTip(tr("Choose the folder of your own presets"));
    m_folderLabel->setWordWrap(true);
    m_folderLabel->setTextInteractionFlags(Qt::TextSelectableByMouse);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(m_list, 1);
    auto* row = new QHBoxLayout;
    row->addWidget(m_folderLabel, 1);
    row->addWidget(folderButton);
    layout->addLayout(row);

    connect(folderButton, &QPushButton::clicked, this, &PresetLibrary::chooseFolderRequested);
    connect(m_list, &QListWidget::itemActivated, this, [this](QListWidgetItem* item) {
        if (item->data(KindRole).toInt() == Builtin)
            emit builtinRequested(item->data(SourceRole).toString());
        else
            emit fileRequested(item->data(SourceRole).toString());
    });
    // A preset saved into (or removed from) the folder shows up by itself.
    connect(&m_watcher, &QFileSystemWatcher::directoryChanged, this, &PresetLibrary::refresh);
    // One thumbnail per timer tick, so the window stays responsive meanwhile.
    m_thumbnailTimer.setInterval(30);
    connect(&m_thumbnailTimer, &QTimer::timeout, this, &PresetLibrary::renderNextThumbnail);
    refresh();
}

void PresetLibrary::setThumbnailRenderer(ThumbnailRenderer renderer)
{
    m_render = std::move(renderer);
    if (!m_pending.isEmpty())
        m_thumbnailTimer.start();
}

void PresetLibrary::setUserFolder(const QString& folder)
{
    if (!m_watcher.directories().isEmpty())
        m_watcher.removePaths(m_watcher.directories());
    m_folder = folder;
    // Made if missing, so it can be watched and Save As can suggest it.
    if (!folder.isEmpty())
        QDir().mkpath(folder);
    if (!folder.isEmpty() && QDir(folder).exists())
        m_watcher.addPath(folder);
    refresh();
}

void PresetLibrary::refresh()
{
    m_thumbnailTimer.stop();
    m_pending.clear();
    m_list->clear();
    for (const fur::BuiltinPreset& b : fur::builtinPresets()) {
        auto* item = new QListWidgetItem(QString::fromStdString(b.name), m_list);
        item->setData(KindRole, Builtin);
        item->setData(SourceRole, QString::fromStdString(b.id));
        item->setToolTip(tr("Built-in preset %1").arg(QString::fromStdString(b.name)));
        m_pending << item;
    }
    m_folderLabel->setText(m_folder.isEmpty() ? tr("No user folder") : m_folder);
    if (!m_folder.isEmpty()) {
        const QFileInfoList files = QDir(m_folder).entryInfoList({"*.json"}, QDir::Files, QDir::Name);
        for (const QFileInfo& file : files) {
            auto* item = new QListWidgetItem(file.completeBaseName(), m_list);
            item->setData(KindRole, File);
            item->setData(SourceRole, file.absoluteFilePath());
            item->setToolTip(file.absoluteFilePath());
            m_pending << item;
        }
    }
    if (m_render)
        m_thumbnailTimer.start();
}

void PresetLibrary::renderNextThumbnail()
{
    if (m_pending.isEmpty() || !m_render) {
        m_thumbnailTimer.stop();
        return;
    }
    QListWidgetItem* item = m_pending.front();
    QImage image;
    try {
        if (item->data(KindRole).toInt() == Builtin) {
            if (const auto preset = fur::findBuiltinPreset(item->data(SourceRole).toString().toStdString()))
                image = m_render(*preset, QString());
        } else {
            const QString path = item->data(SourceRole).toString();
            image = m_render(fur::loadPresetFile(path.toStdString()), path);
        }
    } catch (const std::exception& e) {
        // A broken file in the folder is listed, marked, and never opened silently.
        item->setToolTip(QString::fromUtf8(e.what()));
        item->setForeground(Qt::red);
        m_pending.pop_front();
        return;
    }
    if (image.isNull()) // the renderer is not ready yet: try again later
        return;
    item->setIcon(QIcon(QPixmap::fromImage(image)));
    m_pending.pop_front();
    if (m_pending.isEmpty())
        m_thumbnailTimer.stop();
}

} // namespace furstudio
