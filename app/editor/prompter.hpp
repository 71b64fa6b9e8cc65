#pragma once
// Every question the editor asks the user and every error it shows, behind
// one interface: the window uses dialogs, the tests answer from a script
// and record what was asked.
#include <QColor>
#include <QString>
#include <optional>

class QWidget;

namespace furstudio {

enum class SaveChoice { Save, Discard, Cancel };

class Prompter {
public:
    virtual ~Prompter() = default;
    virtual void showError(QWidget* parent, const QString& title, const QString& message) = 0;
    // "<document> has unsaved changes": save them, throw them away, or stay.
    virtual SaveChoice askToSave(QWidget* parent, const QString& documentName) = 0;
    virtual bool askToRestore(QWidget* parent, const QString& description) = 0;
    // Empty when cancelled.
    virtual QString openFile(QWidget* parent, const QString& caption, const QString& filter) = 0;
    virtual QString saveFile(QWidget* parent, const QString& caption, const QString& suggestion,
                             const QString& filter) = 0;
    virtual QString chooseFolder(QWidget* parent, const QString& caption, const QString& start) = 0;
    virtual std::optional<QColor> chooseColour(QWidget* parent, const QColor& initial) = 0;
};

// Qt's standard dialogs.
class DialogPrompter : public Prompter {
public:
    void showError(QWidget* parent, const QString& title, const QString& message) override;
    SaveChoice askToSave(QWidget* parent, const QString& documentName) override;
    bool askToRestore(QWidget* parent, const QString& description) override;
    QString openFile(QWidget* parent, const QString& caption, const QString& filter) override;
    QString saveFile(QWidget* parent, const QString& caption, const QString& suggestion,
                     const QString& filter) override;
    QString chooseFolder(QWidget* parent, const QString& caption, const QString& start) override;
    std::optional<QColor> chooseColour(QWidget* parent, const QColor& initial) override;
};

// Unattended runs (--screenshot, --measure-frames, --paint-stroke): nobody
// is there to answer. An error goes to stderr and ends the run with exit
// status 1 (at once when the event loop runs; before it, failed() tells
// main); every question gets the answer that changes nothing.
class StderrPrompter : public Prompter {
public:
    void showError(QWidget* parent, const QString& title, const QString& message) override;
    SaveChoice askToSave(QWidget*, const QString&) override { return SaveChoice::Discard; }
    bool askToRestore(QWidget*, const QString&) override { return false; }
    QString openFile(QWidget*, const QString&, const QString&) override { return {}; }
    QString saveFile(QWidget*, const QString&, const QString&, const QString&) override { return {}; }
    QString chooseFolder(QWidget*, const QString&, const QString&) override { return {}; }
    std::optional<QColor> chooseColour(QWidget*, const QColor&) override { return std::nullopt; }

    bool failed() const { return m_failed; }

private:
    bool m_failed = false;
};

} // namespace furstudio
