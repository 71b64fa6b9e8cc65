#pragma once
// The editor's questions answered from a script, and what it asked or
// reported recorded, so tests can check that a prompt or an error appeared.
#include "prompter.hpp"

#include <QColor>
#include <QQueue>
#include <QStringList>

class ScriptedPrompter : public furstudio::Prompter {
public:
    QStringList errors;
    int saveQuestions = 0;
    int restoreQuestions = 0;
    QQueue<furstudio::SaveChoice> saveChoices; // empty: Cancel
    bool restoreAnswer = false;
    QQueue<QString> files;  // answers to open/save/folder dialogs; empty: cancelled
    QQueue<QColor> colours; // empty: cancelled

    void showError(QWidget*, const QString& title, const QString& message) override
    {
        errors << title + ": " + message;
    }
    furstudio::SaveChoice askToSave(QWidget*, const QString&) override
    {
        ++saveQuestions;
        return saveChoices.isEmpty() ? furstudio::SaveChoice::Cancel : saveChoices.dequeue();
    }
    bool askToRestore(QWidget*, const QString&) override
    {
        ++restoreQuestions;
        return restoreAnswer;
    }
    QString openFile(QWidget*, const QString&, const QString&) override { return next(); }
    QString saveFile(QWidget*, const QString&, const QString&, const QString&) override { return next(); }
    QString chooseFolder(QWidget*, const QString&, const QString&) override { return next(); }
    std::optional<QColor> chooseColour(QWidget*, const QColor&) override
    {
        if (colours.isEmpty())
            return std::nullopt;
        return colours.dequeue();
    }

private:
    QString next() { return files.isEmpty() ? QString() : files.dequeue(); }
};
