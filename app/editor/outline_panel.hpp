#pragma once
// The Outline dock: the imported scene's parts (each primitive of each
// node, with its mesh and material) with a check box for fur on each. A part
// without fur shows its material's base colour. The choice belongs to the
// preview, not the preset: it is remembered per mesh in the settings. The
// selected part is highlighted in the viewport (a click there selects one
// too) and View > Frame Selected frames it; Isolate shows it alone in the
// viewport; All and None put fur on every part or on none.
#include <fur/mesh/mesh.hpp>

#include <QWidget>
#include <cstdint>
#include <vector>

class QPushButton;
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
    // The selected part's index, -1 for none; selecting one by code emits
    // nothing.
    int selectedPart() const;
    void selectPart(int part);
    QPushButton* allButton() const { return m_all; }
    QPushButton* noneButton() const { return m_none; }
    QPushButton* isolateButton() const { return m_isolate; }

signals:
    void barePartsChanged(const std::vector<std::uint32_t>& bare);
    void selectedPartChanged(int part); // by the user: -1 for none
    void isolateToggled(bool on);

private:
    void checkAll(bool fur);

    QTreeWidget* m_tree = nullptr;
    QPushButton* m_all = nullptr;
    QPushButton* m_none = nullptr;
    QPushButton* m_isolate = nullptr;
};

} // namespace furstudio
