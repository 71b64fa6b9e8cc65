#pragma once
// The open preset: its value, the file it belongs to, and its edit history.
// Every change goes through here so undo, the modified mark and autosave
// see the same thing.
#include "history_step.hpp"
#include "painted_map.hpp"

#include <fur/preset/preset.hpp>

#include <QObject>
#include <QRect>
#include <QString>
#include <QUndoStack>
#include <memory>
#include <vector>

namespace furstudio {

class Document : public QObject {
    Q_OBJECT
public:
    explicit Document(QObject* parent = nullptr);

    const fur::Preset& preset() const { return m_preset; }
    // The preset file; empty until saved. Relative texture paths resolve against it.
    const QString& path() const { return m_path; }
    QUndoStack* undoStack() { return &m_undo; }
    bool isModified() const { return m_recovered || !m_undo.isClean(); }
    // For the title bar: the file name, or "Untitled (<preset name>)" when unsaved.
    QString displayName() const;

    // The history's budget: the bytes its steps may keep (history_step.hpp)
    // before the oldest are dropped, never the newest.
    static constexpr std::size_t kDefaultHistoryBudget = std::size_t(512) << 20;
    void setHistoryBudget(std::size_t bytes) { m_historyBudget = bytes; }
    std::size_t historyBytes() const;
    // Steps dropped from the oldest end since the document was opened.
    int droppedSteps() const { return m_droppedSteps; }
    // Pushes a step (its first redo applies it, as QUndoStack::push does),
    // then keeps the history within its budget.
    void push(std::unique_ptr<HistoryStep> step);

    // One undo step. With `continuing`, joins the previous step of the same
    // `key` (the rest of a slider drag); an edit that changes nothing is dropped.
    void edit(const fur::Preset& next, const QString& description, const QString& key, bool continuing);
    // A new document (New, Open): the history starts again. `recovered`
    // marks it modified although nothing was edited yet (crash recovery).
    // The painted maps go, but for `keep` (crash recovery brings them back).
    void reset(const fur::Preset& preset, const QString& path, bool recovered = false,
               std::vector<std::shared_ptr<PaintedMap>> keep = {});
    // After the preset was written to `path`.
    void markSaved(const QString& path);
    // After Save As wrote the preset to `path` with its files named anew:
    // the current preset and every one the history keeps go through
    // `rewrite` (relative paths as the new folder names the same files, the
    // painted maps' new names), and each map of `renames` takes its new file
    // name. The history stays; the document is saved at its present step.
    struct MapRename {
        std::shared_ptr<PaintedMap> map;
        std::string file;
    };
    void markSavedAs(const QString& path, const HistoryStep::PresetRewrite& rewrite,
                     const std::vector<MapRename>& renames);

    // Used by the undo commands only.
    void setFromHistory(const fur::Preset& preset);

    // The maps painted in this document (painted_map.hpp), in memory. The
    // one the preset's slot names now, or null.
    std::shared_ptr<PaintedMap> paintedMap(PaintableMap which) const;
    const std::vector<std::shared_ptr<PaintedMap>>& paintedMaps() const { return m_painted; }
    // Every map the preset's slots name now (what Save writes).
    std::vector<std::shared_ptr<PaintedMap>> paintedMapsInUse() const;
    void addPaintedMap(std::shared_ptr<PaintedMap> map);
    void removePaintedMap(const std::shared_ptr<PaintedMap>& map);
    // Bumped whenever the set of painted maps changes (reset, add, remove):
    // the images a slot's file stands for may have changed with it.
    int paintedRevision() const { return m_paintedRevision; }
    // The brush and the stroke commands changed `region` of `map`'s texels.
    void notifyPainted(const PaintedMap& map, const QRect& region) { emit painted(map, region); }

signals:
    void aboutToReset();  // New, Open, recovery: the document is about to be replaced
    void presetChanged(); // edit, undo, redo or reset
    void pathChanged();
    void modifiedChanged(bool modified);
    void painted(const PaintedMap& map, const QRect& region);

private:
    void setRecovered(bool recovered);
    void keepHistoryWithinBudget();

    fur::Preset m_preset;
    QString m_path;
    QUndoStack m_undo;
    std::vector<std::shared_ptr<PaintedMap>> m_painted;
    int m_paintedRevision = 0;
    bool m_recovered = false;
    std::size_t m_historyBudget = kDefaultHistoryBudget;
    int m_droppedSteps = 0;
};

} // namespace furstudio
