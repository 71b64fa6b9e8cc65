// Files through the window's actions: save, open, export, recent files,
// drops, the unsaved-changes prompt, bad files and crash recovery.
#include "editor_fixture.hpp"
#include "plain_words.hpp"

#include "dialog_folders.hpp"

#include "number_control.hpp"
#include "parameter_panel.hpp"
#include "preset_library.hpp"
#include "viewport.hpp"

#include <fur/material/material_textures.hpp>
#include <fur/preset/builtin_presets.hpp>
#include <fur/preset/preset_io.hpp>

#include <QAction>
#include <QDir>
#include <QDoubleSpinBox>
#include <QDropEvent>
#include <QFile>
#include <QFileInfo>
#include <QLineEdit>
#include <QListWidget>
#include <QMimeData>
#include <QSet>
#include <QSettings>
#include <QTest>
#include <QUrl>

class FileTest : public QObject {
    Q_OBJECT
    EditorFixture f;

    void editLayers(int layers)
    {
        f.window().panel()->number("shells.layers")->spinBox()->setValue(layers);
        QCOMPARE(f.document().preset().shells.layers, layers);
    }

private slots:
    void init()
    {
        QVERIFY(f.open());
        f.freeze();
    }
    void cleanup() { f.close(); }

    void saveAsThenOpenRoundTrips()
    {
        editLayers(33);
        QVERIFY(f.window().isWindowModified());
        const QString file = f.path("mine/thick.json");
        f.prompter().files.enqueue(file);
        f.window().action("saveAs")->trigger();
        QVERIFY2(f.prompter().errors.isEmpty(), qPrintable(f.prompter().errors.join('\n')));
        QVERIFY(QFile::exists(file));
        QVERIFY(fur::loadPresetFile(file.toStdString()) == f.document().preset());
        QCOMPARE(f.document().path(), file);
        QVERIFY(!f.document().isModified());
        QVERIFY(!f.window().isWindowModified());
        QVERIFY(f.window().windowTitle().startsWith("thick.json"));
        QCOMPARE(f.window().controller().recentFiles().value(0), file);

        // Edit, then open the saved file again, throwing the edit away.
        const fur::Preset saved = f.document().preset();
        editLayers(40);
        QVERIFY(f.window().isWindowModified());
        f.prompter().files.enqueue(file);
        f.prompter().saveChoices.enqueue(furstudio::SaveChoice::Discard);
        f.window().action("open")->trigger();
        QCOMPARE(f.prompter().saveQuestions, 1);
        QVERIFY(f.document().preset() == saved);
        QVERIFY(!f.document().isModified());
        QCOMPARE(f.document().undoStack()->count(), 0);

        // Save (no dialog) writes the same path.
        editLayers(41);
        f.window().action("save")->trigger();
        QCOMPARE(fur::loadPresetFile(file.toStdString()).shells.layers, 41);
        QVERIFY(!f.document().isModified());
    }

    void saveAsElsewhereKeepsTextureFiles()
    {
        // A preset with a file texture next to it, saved into another folder:
        // the texture is still found from there.
        const QString texture = f.path("a/tex.png");
        QDir().mkpath(f.path("a"));
        fur::Image img(4, 4, 4);
        std::fill(img.pixels.begin(), img.pixels.end(), 1.0f);
        fur::writePng(img, texture.toStdString());
        fur::Preset p = fur::defaultPreset();
        p.textures.diffuse = fur::TextureSlot::fromFile("tex.png");
        fur::savePresetFile(p, f.path("a/p.json").toStdString());
        QVERIFY(f.window().controller().openPreset(f.path("a/p.json")));
        QVERIFY(f.window().controller().saveAs(f.path("b/c/q.json")));
        const fur::Preset moved = fur::loadPresetFile(f.path("b/c/q.json").toStdString());
        QCOMPARE(QString::fromStdString(moved.textures.diffuse.file), QString("../../a/tex.png"));
        QVERIFY(f.prompter().errors.isEmpty());
        fur::loadMaterialTextures(moved.textures, f.path("b/c/q.json").toStdString()); // throws if lost
    }

    void exportWritesALoadableBundle()
    {
        // Into a folder named after the (untitled) document in the one chosen.
        const QString parent = f.path("bundles");
        f.prompter().files.enqueue(parent);
        f.window().action("export")->trigger();
        QVERIFY2(f.prompter().errors.isEmpty(), qPrintable(f.prompter().errors.join('\n')));
        QCOMPARE(f.window().action("export")->text(), QString("&Export Bundle…"));
        const QString json = parent + "/leopard/leopard.json";
        QVERIFY(QFile::exists(json));
        const fur::Preset exported = fur::loadPresetFile(json.toStdString());
        QVERIFY(exported.textures.diffuse.kind == fur::TextureSlot::Kind::File);
        const fur::MaterialTextures textures =
            fur::loadMaterialTextures(exported.textures, json.toStdString());
        QVERIFY(!textures.diffuse.empty() && !textures.alpha.empty());
        // Opening the bundle shows the same fur as the built-in it came from.
        const QImage builtin = f.frame();
        QVERIFY(f.window().controller().openPreset(json));
        QCOMPARE(f.frame(), builtin);
        // A saved document: its file's name for the folder and the JSON.
        QVERIFY(f.window().controller().saveAs(f.path("my wolf.json")));
        QVERIFY(f.window().controller().exportBundle(parent));
        QVERIFY(QFile::exists(parent + "/my wolf/my wolf.json"));
    }

    void dialogsStartWhereTheLastOneEnded()
    {
        // DialogPrompter's dialogs start from dialogStart and tell
        // rememberDialogChoice what was chosen (dialog_folders.hpp).
        QSettings().remove("dialogs/lastFolder");
        QCOMPARE(furstudio::dialogStart(), QDir::homePath());
        const QString presets = QFileInfo(f.path("wolf.json")).absolutePath();
        furstudio::rememberDialogChoice(f.path("wolf.json"), false);
        QCOMPARE(furstudio::dialogStart(), presets);
        QCOMPARE(furstudio::dialogStart("Cow.json"), QDir(presets).filePath("Cow.json"));
        QCOMPARE(furstudio::dialogStart("/elsewhere/Cow.json"), QString("/elsewhere/Cow.json"));
        furstudio::rememberDialogChoice(QString(), false); // cancelled: unchanged
        QCOMPARE(furstudio::dialogStart(), presets);
        QDir().mkpath(f.path("bundles"));
        furstudio::rememberDialogChoice(f.path("bundles"), true);
        QCOMPARE(furstudio::dialogStart(), QFileInfo(f.path("bundles")).absoluteFilePath());
        QSettings().remove("dialogs/lastFolder");
    }

    void aBadPresetIsToldInPlainWordsFirstTheDetailsAfter()
    {
        // Each kind of bad file: the first line a sentence a user reads, the
        // core's message (file, place, reason) after "Details:".
        const std::string good = fur::presetToJson(fur::defaultPreset());
        const auto withText = [&](const std::string& from, const std::string& to) {
            std::string text = good;
            const auto at = text.find(from);
            if (at == std::string::npos)
                qFatal("%s is not in the default preset's text", from.c_str());
            return text.replace(at, from.size(), to);
        };
        struct Case {
            const char* file;
            std::string text;
            QString sentence;
        };
        const Case cases[] = {
            {"unknown.json", withText("\"version\": 1,", "\"version\": 1, \"hello\": 2,"),
             "This is not a Fur Studio preset (unknown key 'hello')."},
            {"syntax.json", "{\"format\": ", "This file is not valid JSON (line 1, column 11)."},
            {"format.json", withText("\"fur-studio-preset\"", "\"something-else\""),
             "This is not a Fur Studio preset."},
            {"array.json", "[1, 2]", "This is not a Fur Studio preset."},
            {"range.json", withText("\"layers\": 20", "\"layers\": 9999"),
             "A value in this preset is outside what it may be (/shells/layers)."},
        };
        for (const Case& c : cases) {
            QFile out(f.path(c.file));
            QVERIFY(out.open(QIODevice::WriteOnly));
            out.write(c.text.c_str());
            out.close();
            f.prompter().errors.clear();
            QVERIFY(!f.window().controller().openPreset(f.path(c.file)));
            QCOMPARE(f.prompter().errors.size(), 1);
            const QString message = f.prompter().errors.front();
            QCOMPARE(message.section('\n', 0, 0), "Cannot open preset: " + c.sentence); // title: message
            QVERIFY2(message.contains("Details: ") && message.contains(c.file), qPrintable(message));
        }
        // A texture file missing or not an image (the core's messages as it words them).
        for (const char* detail :
             {"wolf.json: /textures/alpha: strands.png: file does not exist",
              "wolf.json: /textures/alpha: strands.png: cannot read image: Not a PNG file"})
            QCOMPARE(furstudio::plainPresetProblem(detail),
                     QStringLiteral("A texture the preset names cannot be read (/textures/alpha)."));
        f.prompter().errors.clear();
        QVERIFY(!f.window().controller().openPreset(f.path("not-there.json")));
        QCOMPARE(
            f.prompter().errors.front().section('\n', 0, 0),
            QStringLiteral("Cannot open preset: The preset file cannot be read (it is missing, or not yours "
                           "to read)."));
    }

    void badPresetIsReportedAndChangesNothing()
    {
        editLayers(30);
        const QImage image = f.frame();
        const fur::Preset before = f.document().preset();
        const QString bad = f.path("bad.json");
        QFile out(bad);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(fur::presetToJson(fur::defaultPreset()).replace(0, 1, "[").c_str());
        out.close();
        // Asked about the unsaved edit before the file dialog (Discard lets
        // the file replace it), the bad file then changes nothing.
        f.prompter().saveChoices.enqueue(furstudio::SaveChoice::Discard);
        f.prompter().files.enqueue(bad);
        f.window().action("open")->trigger();
        QCOMPARE(f.prompter().errors.size(), 1);
        QVERIFY2(f.prompter().errors.front().contains("bad.json"), qPrintable(f.prompter().errors.front()));
        QCOMPARE(f.prompter().saveQuestions, 1);
        QVERIFY(f.document().preset() == before);
        QVERIFY(f.document().isModified());
        QCOMPARE(f.document().undoStack()->count(), 1);
        QCOMPARE(f.frame(), image);

        // Out of range: the message names the JSON path and the range.
        fur::Preset wild = fur::defaultPreset();
        std::string text = fur::presetToJson(wild);
        const auto at = text.find("\"layers\": 20");
        QVERIFY(at != std::string::npos);
        text.replace(at, 12, "\"layers\": 9999");
        QFile range(f.path("range.json"));
        QVERIFY(range.open(QIODevice::WriteOnly));
        range.write(text.c_str());
        range.close();
        QVERIFY(!f.window().controller().openPreset(f.path("range.json")));
        QVERIFY2(f.prompter().errors.back().contains("/shells/layers"),
                 qPrintable(f.prompter().errors.back()));
        QVERIFY(f.document().preset() == before);

        // Nested 100,000 deep: once a crash, now one error naming the depth.
        QFile deep(f.path("deep.json"));
        QVERIFY(deep.open(QIODevice::WriteOnly));
        deep.write(QByteArray(100000, '[') + QByteArray(100000, ']'));
        deep.close();
        QVERIFY(!f.window().controller().openPreset(f.path("deep.json")));
        QVERIFY2(f.prompter().errors.back().contains("deep.json") &&
                     f.prompter().errors.back().contains("deeper than 128 levels"),
                 qPrintable(f.prompter().errors.back()));
        QVERIFY(f.document().preset() == before);
        QCOMPARE(f.frame(), image);
    }

    void unsavedChangesAskFirst()
    {
        editLayers(25);
        f.prompter().saveChoices.enqueue(furstudio::SaveChoice::Cancel);
        f.window().action("new.cow")->trigger();
        QCOMPARE(f.prompter().saveQuestions, 1);
        QCOMPARE(QString::fromStdString(f.document().preset().name), QString("Leopard"));
        QVERIFY(f.document().isModified());

        // Save: asks for a file, writes it, then goes on.
        const QString file = f.path("kept.json");
        f.prompter().saveChoices.enqueue(furstudio::SaveChoice::Save);
        f.prompter().files.enqueue(file);
        f.window().action("new.cow")->trigger();
        QCOMPARE(f.prompter().saveQuestions, 2);
        QCOMPARE(fur::loadPresetFile(file.toStdString()).shells.layers, 25);
        QCOMPARE(QString::fromStdString(f.document().preset().name), QString("Cow"));
        QVERIFY(!f.document().isModified());

        // Closing the window asks too, and Cancel keeps it open.
        editLayers(26);
        f.prompter().saveChoices.enqueue(furstudio::SaveChoice::Cancel);
        QVERIFY(!f.window().close());
        QVERIFY(f.window().isVisible());
        QCOMPARE(f.prompter().saveQuestions, 3);
    }

    void openAsksAboutUnsavedChangesBeforeItsFileDialogAndOnce()
    {
        const QString other = f.path("other.json");
        fur::savePresetFile(*fur::findBuiltinPreset("cow"), other.toStdString());
        editLayers(25);
        // Cancel: no file dialog comes (the scripted answer stays unread).
        f.prompter().files.enqueue(other);
        f.window().action("open")->trigger();
        QCOMPARE(f.prompter().saveQuestions, 1);
        QCOMPARE(f.prompter().files.size(), 1);
        QCOMPARE(QString::fromStdString(f.document().preset().name), QString("Leopard"));
        // Discard: the dialog, then the file opens without asking again.
        f.prompter().saveChoices.enqueue(furstudio::SaveChoice::Discard);
        f.window().action("open")->trigger();
        QCOMPARE(f.prompter().saveQuestions, 2);
        QVERIFY(f.prompter().files.isEmpty());
        QCOMPARE(QString::fromStdString(f.document().preset().name), QString("Cow"));
    }

    void redoAndSaveAsHaveTheKeysArtistsExpect()
    {
        QVERIFY(f.window().action("redo")->shortcuts().contains(QKeySequence(QStringLiteral("Ctrl+Y"))));
        QVERIFY(
            f.window().action("saveAs")->shortcuts().contains(QKeySequence(QStringLiteral("Ctrl+Shift+S"))));
        // The platform's own keys are kept beside them.
        QVERIFY(f.window().action("redo")->shortcuts().contains(QKeySequence(QKeySequence::Redo)));
        QVERIFY(f.window().action("saveAs")->shortcuts().contains(QKeySequence(QKeySequence::SaveAs)));
    }

    void libraryDoubleClickOpensAPresetWithThumbnails()
    {
        QTRY_VERIFY_WITH_TIMEOUT(f.window().library()->thumbnailsDone(), 30000);
        QListWidget* list = f.window().library()->list();
        QCOMPARE(list->count(), int(fur::builtinPresets().size()));
        // Every item's thumbnail drawn (its lit or unlit mark comes with it).
        for (int i = 0; i < list->count(); ++i)
            QVERIFY(list->item(i)->data(furstudio::PresetLibrary::kLitRole).isValid());
        // An even grid: the items of a column share their left edge, those of
        // a row their top, whatever the length of their names (an item laid
        // out before its thumbnail came once kept a place of its name's width).
        QCoreApplication::processEvents();
        QSet<int> lefts, tops;
        for (int i = 0; i < list->count(); ++i) {
            const QRect r = list->visualItemRect(list->item(i));
            lefts.insert(r.left());
            tops.insert(r.top());
        }
        const int columns = int(lefts.size());
        QVERIFY2(columns >= 1 && columns <= 3, qPrintable(QString::number(columns)));
        QCOMPARE(int(tops.size()), (list->count() + columns - 1) / columns);
        // Lit and unlit marked; the filter shows the names holding its text.
        const auto lit = [&](const char* name) {
            return list->findItems(name, Qt::MatchExactly).front()->data(furstudio::PresetLibrary::kLitRole);
        };
        QCOMPARE(lit("Lit Moss").toBool(), true);
        QCOMPARE(lit("Leopard").toBool(), false);
        f.window().library()->filter()->setText("WOLF");
        int shown = 0;
        for (int i = 0; i < list->count(); ++i)
            shown += !list->item(i)->isHidden();
        QCOMPARE(shown, 1);
        QVERIFY(!list->findItems("Timber Wolf", Qt::MatchExactly).front()->isHidden());
        f.window().library()->filter()->clear();
        QVERIFY(!list->findItems("Leopard", Qt::MatchExactly).front()->isHidden());
        const QList<QListWidgetItem*> moss = list->findItems("Moss", Qt::MatchExactly);
        QCOMPARE(moss.size(), 1);
        emit list->itemActivated(moss.front());
        QCOMPARE(QString::fromStdString(f.document().preset().name), QString("Moss"));

        // A preset saved into the user folder shows up in the library.
        QVERIFY(f.window().controller().saveAs(f.path("presets/my moss.json")));
        QTRY_VERIFY_WITH_TIMEOUT(list->findItems("my moss", Qt::MatchExactly).size() == 1, 10000);
    }

    void droppedFilesOpen()
    {
        const QString preset = f.path("dropped.json");
        fur::savePresetFile(*fur::findBuiltinPreset("chick"), preset.toStdString());
        auto drop = [&](const QString& file) {
            QMimeData data;
            data.setUrls({QUrl::fromLocalFile(file)});
            QDragEnterEvent enter(QPoint(10, 10), Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
            QApplication::sendEvent(&f.window(), &enter);
            QVERIFY(enter.isAccepted());
            QDropEvent dropEvent(QPointF(10, 10), Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
            QApplication::sendEvent(&f.window(), &dropEvent);
        };
        drop(preset);
        QTRY_COMPARE(QString::fromStdString(f.document().preset().name), QString("Chick"));
        const QString mesh = f.path("dropped.gltf");
        writeSquareGltf(mesh, glm::dvec3(0.0), 20.0);
        drop(mesh);
        QTRY_COMPARE(f.window().controller().meshSource(), QFileInfo(mesh).absoluteFilePath());
    }

    void autosaveIsOfferedAfterACrash()
    {
        editLayers(55);
        f.window().controller().autosaveNow();
        const fur::Preset edited = f.document().preset();
        // The first window "crashes": it is destroyed without closing, so
        // the recovery file stays. A new window on the same folders offers it.
        ScriptedPrompter prompter;
        prompter.restoreAnswer = true;
        const auto restored = f.windowAfterCrash(prompter);
        QCOMPARE(prompter.restoreQuestions, 1);
        QVERIFY(restored->controller().document().preset() == edited);
        QVERIFY(restored->controller().document().isModified());

        // Declined: the file is gone and not offered again.
        ScriptedPrompter declining;
        const auto again = f.windowAfterCrash(declining);
        QCOMPARE(declining.restoreQuestions, 1);
        ScriptedPrompter third;
        const auto last = f.windowAfterCrash(third);
        QCOMPARE(third.restoreQuestions, 0);
    }
};

int runFileTests(int argc, char** argv)
{
    FileTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "file_test.moc"
