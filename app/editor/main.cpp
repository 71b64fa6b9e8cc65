// furstudio: the fur material editor.
//   furstudio [PRESET | SCENE | --preset PRESET | --scene SCENE] [--mesh MESH]
// PRESET is a built-in preset's name or a preset file, SCENE a .furscene
// (docs/scene-format.md), MESH a built-in shape or a .gltf/.glb file. --screenshot and --measure-frames run
// without user input (docs/editor.md): they make the README's screenshot and the measured frame times.
#include "brush_bar.hpp"
#include "brush_tool.hpp"
#include "main_window.hpp"
#include "outline_panel.hpp"
#include "preset_library.hpp"
#include "prompter.hpp"
#include "scene_bar.hpp"
#include "scripted_stroke.hpp"
#include "viewport.hpp"

#include <fur/mesh/fur_parts.hpp>
#include <fur/scene/scene_file.hpp>

#include <QAction>
#include <QApplication>
#include <QCommandLineParser>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>
#include <vector>

namespace {

// Renders `frames` animated frames with the viewport at `size`, then prints
// the median, fastest and slowest frame time.
void measureFrames(furstudio::MainWindow& window, int frames, QSize size)
{
    furstudio::Viewport* viewport = window.viewport();
    viewport->setFixedSize(size);
    // Outlives this function: the frames arrive from the event loop.
    auto times = std::make_shared<std::vector<double>>();
    QObject::connect(
        viewport, &furstudio::Viewport::frameRendered, &window, [&window, viewport, times, frames] {
            times->push_back(viewport->lastFrameMilliseconds());
            if (int(times->size()) == frames + 5) { // the first frames warm caches and compile shaders
                std::vector<double> t(times->begin() + 5, times->end());
                std::sort(t.begin(), t.end());
                const auto& s = viewport->lastStats();
                std::printf("viewport %dx%d, %s, shells %d/%d, %zu triangles\n", viewport->width(),
                            viewport->height(), qPrintable(viewport->rendererDescription()), s.shellsDrawn,
                            s.shellsAuthored, s.triangles);
                std::printf("frame time over %d frames: median %.1f ms, min %.1f ms, max %.1f ms\n", frames,
                            t[t.size() / 2], t.front(), t.back());
                window.controller().document().undoStack()->setClean();
                std::fflush(stdout);
                QApplication::exit(0);
            }
        });
}

} // namespace

int main(int argc, char* argv[])
{
    furstudio::setDefaultSurfaceFormat();
    QApplication app(argc, argv);
    QApplication::setOrganizationName("FurStudio");
    QApplication::setApplicationName("Fur Studio");
    QApplication::setApplicationVersion("0.1.0");

    QCommandLineParser parser;
    parser.setApplicationDescription("Fur Studio: shell fur and moss material editor");
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(
        "preset", "A built-in preset (e.g. leopard), a preset file or a scene file (.furscene).",
        "[preset|scene]");
    // The same spelling as `fur render --preset`, so one command line serves both.
    const QCommandLineOption presetOption("preset", "The same as the positional PRESET.", "preset");
    const QCommandLineOption sceneOption(
        "scene", "A scene file (.furscene), as fur render --scene reads it; the other options override it.",
        "scene");
    const QCommandLineOption meshOption(
        "mesh", "A built-in shape (box, sphere, torus, plane) or a .gltf/.glb file.", "mesh");
    const QCommandLineOption screenshotOption("screenshot", "Save a picture of the whole window and quit.",
                                              "png");
    const QCommandLineOption measureOption("measure-frames", "Time N frames of the viewport and quit.", "N");
    const QCommandLineOption sizeOption(
        "viewport-size", "Viewport size for --measure-frames (default 1280x720).", "WxH", "1280x720");
    const QCommandLineOption pausedOption("paused", "Start with the animation off.");
    const QCommandLineOption multisampleOption("multisampling",
                                               "Multisampling on or off (default: remembered, or "
                                               "on where it costs under 1.3x a frame).",
                                               "on|off");
    // As fur render spells them: a clip at a time, fur off some parts.
    const QCommandLineOption animationOption(
        "animation", "Pose the mesh by this glTF clip (name or index), paused at --time.", "clip");
    const QCommandLineOption timeOption("time", "The clip's time in seconds (default 0).", "seconds", "0");
    const QCommandLineOption furOffOption(
        "fur-off", "No fur on the parts with these node, mesh or material names.", "names");
    const QCommandLineOption strokeOption(
        "paint-stroke",
        "Paint a brush stroke before --screenshot: MODE:RADIUS:X,Y;X,Y;... (comb, smooth-direction, "
        "lengthen, shorten, cut, smooth-length; the radius in per cent of the mesh's size; points as "
        "fractions of the viewport). Repeat for more strokes.",
        "stroke");
    const QCommandLineOption turntableOption("no-turntable", "Start with the turntable off.");
    parser.addOptions({presetOption, sceneOption, meshOption, screenshotOption, measureOption, sizeOption,
                       pausedOption, multisampleOption, animationOption, timeOption, furOffOption,
                       strokeOption, turntableOption});
    parser.process(app);

    // Unattended modes never wait for a person: errors go to stderr and the
    // run ends with a non-zero status instead of opening a dialog.
    const bool unattended =
        parser.isSet(screenshotOption) || parser.isSet(measureOption) || parser.isSet(strokeOption);
    furstudio::DialogPrompter dialogs;
    furstudio::StderrPrompter toStderr;
    furstudio::Prompter& prompter = unattended ? static_cast<furstudio::Prompter&>(toStderr) : dialogs;
    furstudio::MainWindow window(prompter, {});
    const QString preset = parser.isSet(presetOption)               ? parser.value(presetOption)
                           : parser.positionalArguments().isEmpty() ? QString()
                                                                    : parser.positionalArguments().front();
    const QString scene = parser.isSet(sceneOption)                ? parser.value(sceneOption)
                          : fur::isScenePath(preset.toStdString()) ? preset
                                                                   : QString();
    // Paused before anything opens: a mesh with one clip then opens at its
    // start instead of playing (a screenshot of it is the same every run).
    if (parser.isSet(pausedOption))
        window.action("animate")->setChecked(false);
    if (!scene.isEmpty() && !window.openScene(scene))
        return 1;
    if (!preset.isEmpty() && preset != scene && !window.controller().openPreset(preset))
        return 1;
    // A mesh exported with fur (fur export --gltf) opens with it where no
    // preset or scene was named.
    if (parser.isSet(meshOption) &&
        !window.importMesh(parser.value(meshOption), preset.isEmpty() && scene.isEmpty()))
        return 1;
    if (parser.isSet(animationOption)) {
        const std::optional<int> clip =
            window.viewport()->rig().findClip(parser.value(animationOption).toStdString());
        if (!clip) {
            std::fprintf(stderr, "furstudio: the mesh has no animation '%s'\n",
                         qPrintable(parser.value(animationOption)));
            return 2;
        }
        window.sceneBar()->showClip(*clip, parser.value(timeOption).toDouble());
    }
    if (parser.isSet(furOffOption)) {
        try {
            const std::vector<std::uint32_t> bare = fur::bareParts(window.viewport()->mesh(), {}, [&] {
                std::vector<std::string> names;
                for (const QString& n : parser.value(furOffOption).split(','))
                    names.push_back(n.toStdString());
                return names;
            }());
            window.outline()->showMesh(window.viewport()->mesh(), bare);
            window.viewport()->setBareParts(bare);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "furstudio: %s\n", e.what());
            return 2;
        }
    }
    if (parser.isSet(multisampleOption)) {
        const QString v = parser.value(multisampleOption);
        if (v != "on" && v != "off") {
            std::fprintf(stderr, "furstudio: --multisampling takes on or off, not %s\n", qPrintable(v));
            return 2;
        }
        window.viewport()->setMultisampling(v == "on"); // for this run; the View menu remembers a choice
    }
    if (parser.isSet(turntableOption))
        window.action("turntable")->setChecked(false);
    std::vector<furstudio::ScriptedStroke> strokes;
    for (const QString& text : parser.values(strokeOption)) {
        QString error;
        const auto stroke = furstudio::parseScriptedStroke(text, &error);
        if (!stroke) {
            std::fprintf(stderr, "furstudio: %s\n", qPrintable(error));
            return 2;
        }
        strokes.push_back(*stroke);
    }
    if (!strokes.empty())
        window.action("paint")->setChecked(true);
    window.show();
    if (!unattended)
        QTimer::singleShot(0, &window, [&window] { window.controller().offerRecovery(); });

    if (parser.isSet(screenshotOption)) {
        const QString path = parser.value(screenshotOption);
        // Wait for the thumbnails and a few frames of the animation.
        auto* poll = new QTimer(&window);
        QObject::connect(poll, &QTimer::timeout, &window, [&window, path, poll, strokes]() mutable {
            // The strokes once the viewport has its size and a frame drawn.
            if (!strokes.empty() && window.viewport()->framesRendered() > 0) {
                for (const furstudio::ScriptedStroke& stroke : strokes)
                    furstudio::playScriptedStroke(stroke, *window.brush(), *window.viewport());
                // The bar shows what the strokes painted with (a share of the mesh).
                window.brushBar()->showSettings(window.brush()->settings());
                strokes.clear();
            }
            if (window.viewport()->framesRendered() < 10 || !window.library()->thumbnailsDone()) {
                window.viewport()->update(); // a paused scene draws only when asked
                return;
            }
            poll->stop();
            const bool ok = window.grab().save(path);
            std::printf("%s %s\n", ok ? "wrote" : "could not write", qPrintable(path));
            QApplication::exit(ok ? 0 : 1);
        });
        poll->start(100);
    }
    if (parser.isSet(measureOption)) {
        const QStringList wh = parser.value(sizeOption).split('x');
        const QSize size(wh.value(0).toInt(), wh.value(1).toInt());
        const int frames = parser.value(measureOption).toInt();
        if (frames <= 0 || size.isEmpty()) {
            std::fprintf(stderr, "furstudio: --measure-frames needs N > 0 and --viewport-size WxH\n");
            return 2;
        }
        measureFrames(window, frames, size);
    }
    if (toStderr.failed())
        return 1;
    const int status = app.exec();
    return toStderr.failed() ? std::max(status, 1) : status;
}
