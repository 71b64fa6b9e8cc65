#include "outline_panel.hpp"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace furstudio {

namespace {

QString orUnnamed(const std::string& name)
{
    return name.empty() ? QObject::tr("(unnamed)") : QString::fromStdString(name);
}

} // namespace

OutlinePanel::OutlinePanel(QWidget* parent) : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    m_tree = new QTreeWidget(this);
    m_tree->setObjectName("outline");
    m_tree->setColumnCount(3);
    m_tree->setHeaderLabels({tr("Node (fur)"), tr("Mesh"), tr("Material")});
    m_tree->setRootIsDecorated(false);
    m_tree->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_tree->setToolTip(tr("Untick a part to take its fur off: it then shows its material's base colour"));
    layout->addWidget(m_tree);
    auto* buttons = new QHBoxLayout;
    m_all = new QPushButton(tr("All"), this);
    m_all->setToolTip(tr("Fur on every part"));
    m_none = new QPushButton(tr("None"), this);
    m_none->setToolTip(tr("Fur on no part: each shows its material's base colour"));
    m_isolate = new QPushButton(tr("Isolate"), this);
    m_isolate->setCheckable(true);
    m_isolate->setToolTip(
        tr("Show the selected part alone in the viewport (every part while none is selected)"));
    buttons->addWidget(m_all);
    buttons->addWidget(m_none);
    buttons->addWidget(m_isolate);
    buttons->addStretch(1);
    layout->addLayout(buttons);
    connect(m_tree, &QTreeWidget::itemChanged, this, [this] { emit barePartsChanged(bareParts()); });
    connect(m_tree, &QTreeWidget::itemSelectionChanged, this,
            [this] { emit selectedPartChanged(selectedPart()); });
    connect(m_isolate, &QPushButton::toggled, this, &OutlinePanel::isolateToggled);
    connect(m_all, &QPushButton::clicked, this, [this] { checkAll(true); });
    connect(m_none, &QPushButton::clicked, this, [this] { checkAll(false); });
}

void OutlinePanel::checkAll(bool fur)
{
    {
        const QSignalBlocker block(m_tree);
        for (int i = 0; i < m_tree->topLevelItemCount(); ++i) {
            QTreeWidgetItem* item = m_tree->topLevelItem(i);
            if (item->flags() & Qt::ItemIsUserCheckable)
                item->setCheckState(0, fur ? Qt::Checked : Qt::Unchecked);
        }
    }
    emit barePartsChanged(bareParts()); // one change, not one per part
}

int OutlinePanel::selectedPart() const
{
    const QList<QTreeWidgetItem*> items = m_tree->selectedItems();
    if (items.isEmpty() || !(items.front()->flags() & Qt::ItemIsUserCheckable))
        return -1;
    return items.front()->data(0, Qt::UserRole).toInt();
}

void OutlinePanel::selectPart(int part)
{
    const QSignalBlocker block(m_tree);
    m_tree->clearSelection();
    for (int i = 0; i < m_tree->topLevelItemCount(); ++i) {
        QTreeWidgetItem* item = m_tree->topLevelItem(i);
        if ((item->flags() & Qt::ItemIsUserCheckable) && item->data(0, Qt::UserRole).toInt() == part) {
            item->setSelected(true);
            m_tree->scrollToItem(item);
        }
    }
}

void OutlinePanel::showMesh(const fur::Mesh& mesh, const std::vector<std::uint32_t>& bare)
{
    m_isolate->setChecked(false); // another mesh: every part shows (reported, so the viewport hears it)
    const QSignalBlocker block(m_tree);
    m_tree->clear();
    for (std::size_t i = 0; i < mesh.parts.size(); ++i) {
        const fur::MeshPart& part = mesh.parts[i];
        auto* item = new QTreeWidgetItem(m_tree);
        item->setText(0, orUnnamed(part.node));
        item->setText(1, orUnnamed(part.mesh));
        item->setText(2, part.material >= 0 ? orUnnamed(mesh.materials[std::size_t(part.material)].name)
                                            : tr("(default)"));
        item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
        const bool isBare = std::find(bare.begin(), bare.end(), std::uint32_t(i)) != bare.end();
        item->setCheckState(0, isBare ? Qt::Unchecked : Qt::Checked);
        item->setData(0, Qt::UserRole, int(i));
    }
    if (mesh.parts.empty()) {
        auto* item = new QTreeWidgetItem(m_tree);
        item->setText(0, tr("Built-in shape: fur on all of it"));
        item->setFlags(Qt::ItemIsEnabled);
    }
}

std::vector<std::uint32_t> OutlinePanel::bareParts() const
{
    std::vector<std::uint32_t> bare;
    for (int i = 0; i < m_tree->topLevelItemCount(); ++i) {
        const QTreeWidgetItem* item = m_tree->topLevelItem(i);
        if ((item->flags() & Qt::ItemIsUserCheckable) && item->checkState(0) == Qt::Unchecked)
            bare.push_back(std::uint32_t(item->data(0, Qt::UserRole).toInt()));
    }
    return bare;
}

} // namespace furstudio
