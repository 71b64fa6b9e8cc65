#include "preset_library.hpp"

#include <fur/preset/builtin_presets.hpp>
#include <fur/preset/preset_io.hpp>

#include <QDir>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPainter>
#include <QPushButton>
#include <QVBoxLayout>

namespace furstudio {

namespace {
constexpr int kIconSize = 88;
enum Role { KindRole = Qt::UserRole, SourceRole };
enum Kind { Builtin, File };

// The thumbnail with a badge in its corner: "lit" (amber) for the hair
// model, "unlit" (grey) for the demo's shading.
QImage withShadingBadge(QImage image, bool lit)
{
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    QFont font = painter.font();
    font.setPixelSize(std::max(9, image.height() / 8));
    font.setBold(true);
    painter.setFont(font);
    const QString text = lit ? QObject::tr("lit") : QObject::tr("unlit");
    const QRect box = painter.fontMetrics().boundingRect(text).adjusted(-3, -1, 3, 1);
    const QRect at(image.width() - box.width() - 2, image.height() - box.height() - 2, box.width(),
                   box.height());
    painter.setPen(Qt::NoPen);
    painter.setBrush(lit ? QColor(235, 170, 40, 220) : QColor(90, 90, 90, 200));
    painter.drawRoundedRect(at, 3, 3);
    painter.setPen(lit ? QColor(40, 25, 0) : QColor(235, 235, 235));
    painter.drawText(at, Qt::AlignCenter, text);
    return image;
}

// Shown until an item's thumbnail is drawn: every item has an icon of the
// thumbnails' size from the start, so the grid is laid out once, evenly (an
// item laid out by its name alone kept that place when its icon came).
QIcon placeholderIcon()
{
    QPixmap pixmap(kIconSize, kIconSize);
    pixmap.fill(QColor(70, 70, 70));
    return QIcon(pixmap);
}
} // namespace

PresetLibrary::PresetLibrary(QWidget* parent)
    : QWidget(parent), m_list(new QListWidget(this)), m_filter(new QLineEdit(this)),
      m_folderLabel(new QLabel(this))
{
    m_filter->setPlaceholderText(tr("Filter by name"));
    m_filter->setClearButtonEnabled(true);
    connect(m_filter, &QLineEdit::textChanged, this, &PresetLibrary::applyFilter);
    m_list->setViewMode(QListView::IconMode);
    m_list->setIconSize(QSize(kIconSize, kIconSize));
    m_list->setGridSize(QSize(kIconSize + 24, kIconSize + 34));
    m_list->setResizeMode(QListView::Adjust);
    m_list->setMovement(QListView::Static);
    m_list->setUniformItemSizes(true);
    m_list->setWordWrap(true);
    auto* folderButton = new QPushButton(tr("Folder…"), this);
    folderButton->setToolTip(tr("Choose the folder of your own presets"));
    m_folderLabel->setWordWrap(true);
    m_folderLabel->setTextInteractionFlags(Qt::TextSelectableByMouse);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(m_filter);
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
        item->setIcon(placeholderIcon());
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
            item->setIcon(placeholderIcon());
            m_pending << item;
        }
    }
    applyFilter();
    if (m_render)
        m_thumbnailTimer.start();
}

void PresetLibrary::applyFilter()
{
    const QString text = m_filter->text().trimmed();
    for (int i = 0; i < m_list->count(); ++i) {
        QListWidgetItem* item = m_list->item(i);
        item->setHidden(!text.isEmpty() && !item->text().contains(text, Qt::CaseInsensitive));
    }
}

void PresetLibrary::renderNextThumbnail()
{
    if (m_pending.isEmpty() || !m_render) {
        m_thumbnailTimer.stop();
        return;
    }
    QListWidgetItem* item = m_pending.front();
    QImage image;
    bool lit = false;
    try {
        if (item->data(KindRole).toInt() == Builtin) {
            if (const auto preset = fur::findBuiltinPreset(item->data(SourceRole).toString().toStdString())) {
                image = m_render(*preset, QString());
                lit = preset->shading.lit();
            }
        } else {
            const QString path = item->data(SourceRole).toString();
            const fur::Preset preset = fur::loadPresetFile(path.toStdString());
            image = m_render(preset, path);
            lit = preset.shading.lit();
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
    item->setIcon(QIcon(QPixmap::fromImage(withShadingBadge(image, lit))));
    item->setData(kLitRole, lit);
    item->setToolTip(item->toolTip() + (lit ? tr(" · lit (the hair model)") : tr(" · unlit")));
    m_pending.pop_front();
    if (m_pending.isEmpty())
        m_thumbnailTimer.stop();
}

} // namespace furstudio
