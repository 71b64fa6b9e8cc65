#pragma once
// One editor window per test: a fresh temporary folder for recovery files
// and user presets, scripted answers to every prompt, and helpers to look
// at what the viewport drew.
#include "scripted_prompter.hpp"

#include "main_window.hpp"

#include <fur/image/image.hpp>

#include <QImage>
#include <QTemporaryDir>
#include <functional>
#include <glm/vec3.hpp>
#include <memory>

class EditorFixture {
public:
    // Creates and shows the window with a new folder and a prompter that
    // has answered nothing yet; false when no frame appeared in time.
    bool open();
    // Animation off at t = 0 and no turntable: every frame is then the same
    // until something changes.
    void freeze();
    void close();

    furstudio::MainWindow& window() { return *m_window; }
    furstudio::Document& document() { return m_window->controller().document(); }
    ScriptedPrompter& prompter() { return m_prompter; }
    QString path(const QString& name) const { return m_dir->filePath(name); }
    // Renders a frame now and returns it.
    QImage frame();
    // A second window on this one's folders, as the next start after a
    // crash would open, that has been offered the recovery file (answered
    // by `prompter`).
    std::unique_ptr<furstudio::MainWindow> windowAfterCrash(ScriptedPrompter& prompter);

private:
    std::unique_ptr<QTemporaryDir> m_dir;
    ScriptedPrompter m_prompter;
    std::unique_ptr<furstudio::MainWindow> m_window;
};

// Runs `change`, which must make exactly one undo step that alters the
// preset (checked by `changed`) and the image and marks the document
// modified; then undo restores preset, image and modified state exactly and
// redo reapplies them.
void checkUndoableChange(EditorFixture& f, const std::function<void()>& change,
                         const std::function<bool(const fur::Preset&)>& changed);

// Fraction of pixels that differ from `background` by more than 8 levels.
double coverage(const QImage& image, const QColor& background);
// Mean colour of the pixels that are not background.
QColor meanFurColour(const QImage& image, const QColor& background);
// A two-triangle square facing +Z, `halfSize` around `centre`, with normals
// and UVs, as a .gltf with an embedded buffer.
// A frame as an opaque RGBA image, for fur::compareImages.
fur::Image toImage(const QImage& q);

void writeSquareGltf(const QString& path, const glm::dvec3& centre, double halfSize);
