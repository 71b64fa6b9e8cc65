// Scene files in the editor (docs/scene-format.md): what is set up around a
// preset (the mesh, its fur parts and scale, the clip and its time, the
// clocks and turntable, the camera, the stage, the background) saved as a
// .furscene, opened again to the same frame, and drawn by `fur render
// --scene` as the viewport shows it.
#include "editor_fixture.hpp"

#include "lighting_panel.hpp"
#include "outline_panel.hpp"
#include "scene_bar.hpp"
#include "viewport.hpp"

#include <fur/image/image_io.hpp>
#include <fur/image/image_metrics.hpp>
#include <fur/mesh/fur_parts.hpp>
#include <fur/scene/scene_file.hpp>

#include <QAction>
#include <QProcess>
#include <QTest>

class SceneFileTest : public QObject {
    Q_OBJECT
    EditorFixture f;

    furstudio::Viewport& viewport() { return *f.window().viewport(); }

    // The walking critter in Curly Wool (untitled: embedded), its base bare
    // and its body too (not the default), at a fur scale, a clip time, a
    // turn of the turntable, a camera, a stage and a background of its own.
    void setUpScene()
    {
        QVERIFY(f.window().controller().newFromBuiltin("curly-wool"));
        QVERIFY(f.window().controller().importMesh("critter"));
        f.window().sceneBar()->setFurScale({fur::FurScale::Mode::Value, 1.5});
        const int walk = *viewport().rig().findClip("Walk");
        f.window().sceneBar()->showClip(walk, 0.4);
        f.window().action("turntable")->setChecked(true);
        viewport().setTimeSeconds(6.0); // half a radian of the turntable; the clock is stopped
        viewport().setOrbitCamera(fur::OrbitCamera::lookingAt({70.0, -110.0, 60.0}, {0.0, 0.0, 22.0},
                                                              glm::dvec3(viewport().mesh().up), 32.0));
        fur::Stage stage = fur::defaultStage();
        stage.lights.pop_back();
        stage.lights.front().intensity = 1.6;
        f.window().lighting()->showStage(stage);
        emit f.window().lighting()->stageChanged(stage);
        viewport().setBackground(QColor(40, 60, 80));
    }

    fur::Image renderedByCli(const QString& scene, const QSize& size)
    {
        const QString out = f.path("cli-scene.png");
        QProcess cli;
        cli.start(FUR_CLI, {"render", "--scene", scene, "--size",
                            QString("%1x%2").arg(size.width()).arg(size.height()), "--out", out});
        if (!cli.waitForFinished(180000) || cli.exitCode() != 0) {
            qWarning() << "fur render failed:" << cli.readAllStandardError();
            return {};
        }
        return fur::keepChannels(fur::loadImage(out.toStdString()).image, 4);
    }

private slots:
    void init()
    {
        QVERIFY(f.open());
        f.freeze();
        f.window().action("multisampling")->setChecked(false); // the command line's parity frame
    }
    void cleanup() { f.close(); }

    void aSavedSceneOpensToTheSameFrameAndTheCommandLineDrawsIt()
    {
        setUpScene();
        const QImage before = f.frame();
        const QString path = f.path("walk.furscene");
        QVERIFY(f.window().saveSceneAs(path));
        QVERIFY2(f.prompter().errors.isEmpty(), qPrintable(f.prompter().errors.join('\n')));
        const fur::SceneFile saved = fur::loadSceneFile(path.toStdString());
        QVERIFY(saved.embeddedPreset);
        QCOMPARE(saved.mesh, std::string("critter"));
        QVERIFY(saved.turntable);
        QCOMPARE(saved.time, 6.0);
        QVERIFY(saved.furOn.empty() && saved.furOff.empty()); // the critter's default: its base bare

        // Everything else: a new scene is the demo's box.
        QVERIFY(f.window().newScene());
        QVERIFY(f.frame() != before);
        QCOMPARE(f.window().controller().meshSource(), QString("box"));

        QVERIFY(f.window().openScene(path));
        QVERIFY2(f.prompter().errors.isEmpty(), qPrintable(f.prompter().errors.join('\n')));
        QCOMPARE(f.window().controller().meshSource(), QString("critter"));
        QCOMPARE(viewport().furScale(), 1.5);
        QVERIFY(viewport().turntable());
        QCOMPARE(viewport().stage().lights.size(), fur::defaultStage().lights.size() - 1);
        const QImage reopened = f.frame();
        const double again = fur::compareImages(toImage(reopened), toImage(before)).psnr;
        QVERIFY2(again > 50.0, qPrintable(QString::number(again)));

        // The command-line tool: the same frame at the viewport's size.
        const double cli = fur::compareImages(toImage(before), renderedByCli(path, before.size())).psnr;
        qInfo("reopened against saved: %.2f dB; fur render --scene against the viewport: %.2f dB", again,
              cli);
        QVERIFY2(cli > 45.0, qPrintable(QString::number(cli)));
    }

    void partsSetOffTheDefaultAreKeptByName()
    {
        // The critter with fur on its base as well: not the default, so
        // the scene names the parts; reopened, the Outline shows them.
        QVERIFY(f.window().controller().importMesh("critter"));
        const std::vector<std::uint32_t> none;
        f.window().outline()->showMesh(viewport().mesh(), none);
        emit f.window().outline()->barePartsChanged(none);
        QVERIFY(viewport().bareParts().empty());
        const QString path = f.path("all.furscene");
        QVERIFY(f.window().saveSceneAs(path));
        const fur::SceneFile saved = fur::loadSceneFile(path.toStdString());
        QVERIFY2(!saved.furOn.empty(), "the furred parts by name");
        QVERIFY(f.window().newScene());
        QVERIFY(f.window().openScene(path));
        QVERIFY(viewport().bareParts().empty());
        QVERIFY(f.window().outline()->bareParts().empty());
    }

    void aBadSceneIsRefusedNamingItWithTheWindowAsItWas()
    {
        const QString path = f.path("bad.furscene");
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(R"({"format": "fur-studio-scene", "version": 1, "preset": "leopard", "mesh": "critter",
                       "animation": {"clip": "Run"}})");
        file.close();
        const QImage before = f.frame();
        QVERIFY(!f.window().openScene(path));
        QCOMPARE(f.prompter().errors.size(), 1);
        QVERIFY2(f.prompter().errors.front().contains("bad.furscene") &&
                     f.prompter().errors.front().contains("Run"),
                 qPrintable(f.prompter().errors.front()));
        QCOMPARE(f.window().controller().meshSource(), QString("box"));
        QCOMPARE(f.frame(), before);
    }
};

int runSceneFileTests(int argc, char** argv)
{
    SceneFileTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "scene_file_test.moc"
