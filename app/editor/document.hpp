#pragma once
// The open preset: its value, the file it belongs to, and its edit history.
// Every change goes through here so undo, the modified mark and autosave
// see the same thing.
#include <fur/preset/preset.hpp>

#include <QObject>
#include <QString>
#include <QUndoStack>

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

    // One undo step. With `continuing`, joins the previous step of the same
    // `key` (the rest of a slider drag); an edit that changes nothing is dropped.
    void edit(const fur::Preset& next, const QString& description, const QString& key, bool continuing);
    // A new document (New, Open): the history starts again. `recovered`
    // marks it modified although nothing was edited yet (crash recovery).
    void reset(const fur::Preset& preset, const QString& path, bool recovered = false);
    // After the preset was written to `path`.
    void markSaved(const QString& path);

    // Used by the undo commands only.
    void setFromHistory(const fur::Preset& preset);

signals:
    void presetChanged(); // edit, undo, redo or reset
    void pathChanged();
    void modifiedChanged(bool modified);

private:
    void setRecovered(bool recovered);

    fur::Preset m_preset;
    QString m_path;
    QUndoStack m_undo;
    bool m_recovered = false;
};

} // namespace furstudio
