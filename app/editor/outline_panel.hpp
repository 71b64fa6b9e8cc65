#pragma once
// The Outline dock: the imported scene's parts (each primitive of each
// node, with its mesh and material) with a check box for fur on each. A part
// without fur shows its material's base colour. The choice belongs to the
// preview, not the preset: it is remembered per mesh in the settings.
#include <fur/mesh/mesh.hpp>

#include <QWidget>
#include <cstdint>
#include <vector>

class QTreeWidget;

namespace furstudio {

class OutlinePanel : public QWidget {
    Q_OBJECT
public:
    explicit OutlinePanel(QWidget* parent = nullptr);

    // Lists `mesh`'s parts, the ones in `bare` unchecked (none for a
    // built-in shape, which has no parts).
    void showMesh(const fur::Mesh& mesh, const std::vector<std::uint32_t>& bare);
    std::vector<std::uint32_t> bareParts() const;
    QTreeWidget* tree() const { return m_tree; }

signals:
    void barePartsChanged(const std::vector<std::uint32_t>& bare);

private:
    QTreeWidget* m_tree = nullptr;
};

} // namespace furstudio
