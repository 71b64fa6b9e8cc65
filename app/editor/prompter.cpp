#include "prompter.hpp"

#include "dialog_folders.hpp"

#include <QColorDialog>
#include <QCoreApplication>
#include <QFileDialog>
#include <QMessageBox>
#include <cstdio>

namespace furstudio {

void DialogPrompter::showError(QWidget* parent, const QString& title, const QString& message)
{
    QMessageBox::critical(parent, title, message);
}

void StderrPrompter::showError(QWidget*, const QString& title, const QString& message)
{
    std::fprintf(stderr, "furstudio: %s: %s\n", qPrintable(title), qPrintable(message));
    m_failed = true;
    QCoreApplication::exit(1);
}

SaveChoice DialogPrompter::askToSave(QWidget* parent, const QString& documentName)
{
    const auto answer = QMessageBox::warning(
        parent, QObject::tr("Unsaved changes"),
        QObject::tr("%1 has unsaved changes. Save them first?").arg(documentName),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save)
        return SaveChoice::Save;
    return answer == QMessageBox::Discard ? SaveChoice::Discard : SaveChoice::Cancel;
}

bool DialogPrompter::askToRestore(QWidget* parent, const QString& description)
{
    return QMessageBox::question(parent, QObject::tr("Recover unsaved work"), description,
                                 QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes) == QMessageBox::Yes;
}

// Each dialog starts where the last one ended (dialog_folders.hpp).
QString DialogPrompter::openFile(QWidget* parent, const QString& caption, const QString& filter)
{
    const QString path = QFileDialog::getOpenFileName(parent, caption, dialogStart(), filter);
    rememberDialogChoice(path, false);
    return path;
}

QString DialogPrompter::saveFile(QWidget* parent, const QString& caption, const QString& suggestion,
                                 const QString& filter)
{
    const QString path = QFileDialog::getSaveFileName(parent, caption, dialogStart(suggestion), filter);
    rememberDialogChoice(path, false);
    return path;
}

QString DialogPrompter::chooseFolder(QWidget* parent, const QString& caption, const QString& start)
{
    const QString folder = QFileDialog::getExistingDirectory(parent, caption, dialogStart(start));
    rememberDialogChoice(folder, true);
    return folder;
}

std::optional<QColor> DialogPrompter::chooseColour(QWidget* parent, const QColor& initial)
{
    const QColor c =
        QColorDialog::getColor(initial, parent, QObject::tr("Stop colour"), QColorDialog::ShowAlphaChannel);
    if (!c.isValid())
        return std::nullopt;
    return c;
}

} // namespace furstudio
