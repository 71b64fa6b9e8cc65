// The viewport inside the window: what it shows at start, camera controls,
// mesh import framing, screenshots, and that an idle editor draws nothing.
#include "editor_fixture.hpp"

#include "parameter_panel.hpp"
#include "viewport.hpp"

#include <fur/image/image_metrics.hpp>
#include <fur/preset/preset.hpp>

#include <QAction>
#include <QLabel>
#include <QSettings>
#include <QStatusBar>
#include <QTest>

class ViewportTest : public QObject {
    Q_OBJECT
    EditorFixture f;

private slots:
    void init() { QVERIFY(f.open()); }
    void cleanup() { f.close(); }

    void aSlowFrameWhileTheUserOrbitsDrawsLighterThenRefines()
    {
        // The critter's shoulder up close (the close-up rule adds shells),
        // every full frame counted as slow: an orbit drag draws at half the
        // resolution with the authored shells, the status says so, and the
        // full frame follows once the input pauses.
        f.freeze();
        furstudio::Viewport& v = *f.window().viewport();
        v.setInteractiveFrameLimit(0.0);
        QVERIFY(f.window().controller().importMesh("critter"));
        v.setClipPlaying(false);
        v.setOrbitCamera(
            fur::OrbitCamera::lookingAt({34.0, -44.0, 52.0}, {22.0, 0.0, 36.0}, {0.0, 0.0, 1.0}, 24.0));
        f.frame();
        QVERIFY(!v.lastFrameWasPreview());
        QVERIFY(v.lastStats().addedShells);
        QTest::mousePress(&v, Qt::LeftButton, Qt::NoModifier, QPoint(100, 100));
        QTest::mouseMove(&v, QPoint(104, 101));
        const QImage moving = f.frame();
        const double movingMs = v.lastFrameMilliseconds();
        QVERIFY(v.lastFrameWasPreview());
        QCOMPARE(v.lastStats().shellCount, f.document().preset().shells.layers);
        const auto statusSays = [&](const QString& words) {
            for (const QLabel* label : f.window().statusBar()->findChildren<QLabel*>())
                if (label->text().contains(words))
                    return true;
            return false;
        };
        QVERIFY(statusSays("half resolution while you move"));
        QTest::mouseRelease(&v, Qt::LeftButton, Qt::NoModifier, QPoint(104, 101));
        QTest::qWait(furstudio::Viewport::kRefineMs + 200);
        const QImage refined = f.frame();
        QVERIFY(!v.lastFrameWasPreview());
        QVERIFY(v.lastStats().addedShells);
        QVERIFY(!statusSays("half resolution while you move"));
        // The same view, softer: near the full frame, not equal to it.
        QVERIFY(moving != refined);
        const double psnr = fur::compareImages(toImage(moving), toImage(refined)).psnr;
        qInfo("%dx%d: the lighter frame %.1f ms against the full frame's %.1f ms (%d shells), %.2f dB",
              refined.width(), refined.height(), movingMs, v.lastFrameMilliseconds(),
              v.lastStats().shellCount, psnr);
        QVERIFY2(psnr > 25.0, qPrintable(QString::number(psnr)));
    }

    void startsOnAnimatedLeopardFurWithTheDemoCamera()
    {
        furstudio::Viewport* v = f.window().viewport();
        QCOMPARE(QString::fromStdString(f.document().preset().name), QString("Leopard"));
        QCOMPARE(f.window().controller().meshSource(), QString("box"));
        QVERIFY(v->animating());
        QVERIFY(v->turntable());
        QVERIFY(v->cameraMode() == furstudio::Viewport::CameraMode::Demo);
        // Animating: frames keep coming by themselves.
        const long long frames = v->framesRendered();
        QTRY_VERIFY_WITH_TIMEOUT(v->framesRendered() >= frames + 3, 20000);

        const QImage image = f.frame();
        const double covered = coverage(image, v->background());
        QVERIFY2(covered > 0.25 && covered < 0.95, qPrintable(QString::number(covered)));
        // Leopard fur is warm: more red than blue.
        const QColor mean = meanFurColour(image, v->background());
        QVERIFY2(mean.red() > mean.blue() + 20, qPrintable(mean.name()));
        // The status bar reports the frame.
        const fur::FrameStats& s = v->lastStats();
        QCOMPARE(s.shellsAuthored, 20);
        QCOMPARE(s.shellsDrawn, 20);
        QCOMPARE(s.instancedDrawCalls, 1);
        QStringList labels;
        for (QLabel* label : f.window().statusBar()->findChildren<QLabel*>())
            labels << label->text();
        QVERIFY2(labels.join(' ').contains("shells 20 / 20"), qPrintable(labels.join(" | ")));
        QVERIFY2(labels.join(' ').contains("25,200 triangles"), qPrintable(labels.join(" | ")));
        QVERIFY(!v->rendererDescription().isEmpty());
    }

    void idleEditorDrawsNoFrames()
    {
        furstudio::Viewport* v = f.window().viewport();
        f.freeze();
        f.frame();
        QTest::qWait(200); // let pending updates land
        const long long frames = v->framesRendered();
        QTest::qWait(800);
        QCOMPARE(v->framesRendered(), frames);
    }

    void animationWithNothingMovingDrawsNoFrames()
    {
        // The clock runs, but with the wind still and no turntable the frame
        // cannot change: the renderer says so and nothing is drawn.
        furstudio::Viewport* v = f.window().viewport();
        f.window().action("turntable")->setChecked(false);
        fur::Preset still = f.document().preset();
        still.wind.waveScale = 0.0;
        still.wind.strength = 0.0;
        QVERIFY(f.window().controller().applyEdit(still, "still", "test.still", false));
        QVERIFY(v->animating());
        QTest::qWait(300);
        const long long frames = v->framesRendered();
        QTest::qWait(800);
        QCOMPARE(v->framesRendered(), frames);
        // Wind again: frames again.
        QVERIFY(f.document().undoStack()->canUndo());
        f.document().undoStack()->undo();
        QTRY_VERIFY_WITH_TIMEOUT(v->framesRendered() >= frames + 3, 20000);
    }

    void aCloseUpAddsShellsAndTheShellsRowSaysSo()
    {
        // Zoomed in on the box until the fur is deeper than 4 px a shell:
        // the frame draws more than Leopard's 20, the "Drawn now" row says
        // auto and how many; back at the demo's view, the authored 20.
        furstudio::Viewport* v = f.window().viewport();
        f.freeze();
        f.frame();
        QLabel* drawn = f.window().panel()->drawnShellsLabel();
        QVERIFY(drawn);
        QCOMPARE(drawn->text(), QString("20 (authored)"));
        const QPoint centre = v->rect().center();
        f.window().action("frame")->trigger();
        for (int step = 0; step < 40 && !v->lastStats().addedShells; ++step) {
            QWheelEvent wheel(QPointF(centre), v->mapToGlobal(QPointF(centre)), QPoint(), QPoint(0, 120),
                              Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
            QApplication::sendEvent(v, &wheel);
            f.frame();
        }
        const fur::FrameStats& stats = v->lastStats();
        QVERIFY2(stats.addedShells, qPrintable(QString::number(stats.furDepthPixels)));
        QVERIFY(stats.shellCount > 20);
        QVERIFY(stats.floatBlended);
        QVERIFY2(drawn->text().startsWith(QString("auto: %1 (close-up").arg(stats.shellCount)),
                 qPrintable(drawn->text()));
        f.window().action("resetCamera")->trigger();
        f.frame();
        QCOMPARE(drawn->text(), QString("20 (authored)"));
    }

    void mouseOrbitsZoomsAndKeysFrameAndReset()
    {
        furstudio::Viewport* v = f.window().viewport();
        f.freeze();
        const QImage demo = f.frame();
        const QPoint centre = v->rect().center();
        QTest::mousePress(v, Qt::LeftButton, Qt::NoModifier, centre);
        QTest::mouseMove(v, centre + QPoint(60, 20));
        QTest::mouseRelease(v, Qt::LeftButton, Qt::NoModifier, centre + QPoint(60, 20));
        QVERIFY(v->cameraMode() == furstudio::Viewport::CameraMode::Orbit);
        const QImage orbited = f.frame();
        QVERIFY(orbited != demo);

        const double distance = v->orbitCamera().distance;
        QWheelEvent wheel(QPointF(centre), v->mapToGlobal(QPointF(centre)), QPoint(), QPoint(0, 120),
                          Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(v, &wheel);
        QVERIFY(v->orbitCamera().distance < distance);

        f.window().action("resetCamera")->trigger();
        QVERIFY(v->cameraMode() == furstudio::Viewport::CameraMode::Demo);
        QCOMPARE(f.frame(), demo);

        f.window().action("frame")->trigger();
        f.frame();
        QVERIFY(v->cameraMode() == furstudio::Viewport::CameraMode::Orbit);
        const glm::dvec3 target = v->orbitCamera().target;
        QVERIFY(std::abs(target.x) < 1e-9 && std::abs(target.y) < 1e-9 && std::abs(target.z) < 1e-9);
    }

    void importedGltfMeshIsFramed()
    {
        furstudio::Viewport* v = f.window().viewport();
        f.freeze();
        const QString file = f.path("square.gltf");
        const glm::dvec3 centre(1000.0, 500.0, 20.0);
        writeSquareGltf(file, centre, 10.0);
        QVERIFY(f.window().controller().importMesh(file));
        QVERIFY(f.prompter().errors.isEmpty());
        const QImage image = f.frame();
        QVERIFY(v->cameraMode() == furstudio::Viewport::CameraMode::Orbit);
        const glm::dvec3 target = v->orbitCamera().target;
        // The fur bounds grow evenly around the square: the same centre.
        QVERIFY2(std::abs(target.x - centre.x) < 1e-6 && std::abs(target.y - centre.y) < 1e-6,
                 qPrintable(QString("%1 %2").arg(target.x).arg(target.y)));
        QVERIFY(std::abs(target.z - centre.z) < 5.0);
        const double covered = coverage(image, v->background());
        QVERIFY2(covered > 0.05, qPrintable(QString::number(covered)));
        QCOMPARE(v->lastStats().culled, false);
        QCOMPARE(f.window().controller().meshSource(), QFileInfo(file).absoluteFilePath());

        // A built-in shape from the menu.
        f.window().action("mesh.sphere")->trigger();
        QCOMPARE(f.window().controller().meshSource(), QString("sphere"));
        QVERIFY(f.window().action("mesh.sphere")->isChecked());
        QVERIFY(!f.window().action("mesh.box")->isChecked());
    }

    void badMeshKeepsTheCurrentOne()
    {
        f.freeze();
        const QImage before = f.frame();
        const QString file = f.path("broken.gltf");
        QFile out(file);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(R"({"asset":{"version":"2.0"},"meshes":[{"primitives":[{"attributes":{"POSITION":7}}]}]})");
        out.close();
        QVERIFY(!f.window().controller().importMesh(file));
        QCOMPARE(f.prompter().errors.size(), 1);
        QVERIFY2(f.prompter().errors.front().contains("broken.gltf"),
                 qPrintable(f.prompter().errors.front()));
        QCOMPARE(f.window().controller().meshSource(), QString("box"));
        QCOMPARE(f.frame(), before);
    }

    void quitClosesACleanWindowWithoutAsking()
    {
        f.window().action("quit")->trigger();
        QVERIFY(!f.window().isVisible());
        QCOMPARE(f.prompter().saveQuestions, 0);
        QTest::qWait(300); // events after the close must find nothing dangling
    }

    void screenshotActionWritesTheViewport()
    {
        f.freeze();
        const QString file = f.path("shot.png");
        f.prompter().files.enqueue(file);
        f.window().action("screenshot")->trigger();
        const QImage written(file);
        QVERIFY(!written.isNull());
        QCOMPARE(written.convertToFormat(QImage::Format_RGBA8888), f.frame());
    }

    void multisamplingFollowsTheMeasuredCostThenTheUsersChoice()
    {
        furstudio::Viewport* v = f.window().viewport();
        QAction* multisampling = f.window().action("multisampling");
        // The first frame on this GL measured the cost and remembered it.
        QSettings settings;
        settings.beginGroup("viewport/multisampleCost");
        const QStringList keys = settings.childKeys();
        QCOMPARE(keys.size(), 1);
        const double cost = settings.value(keys.front()).toDouble();
        settings.endGroup();
        QVERIFY2(cost > 0.5 && cost < 50.0, qPrintable(QString::number(cost)));
        QCOMPARE(v->multisampling(), cost < furstudio::Viewport::kMultisampleCostLimit);
        QCOMPARE(multisampling->isChecked(), v->multisampling());

        // A cost over the limit turns it off in a new window, one under turns it on.
        for (const double stored : {2.0, 1.1}) {
            settings.setValue("viewport/multisampleCost/" + keys.front(), stored);
            f.close();
            QVERIFY(f.open());
            QCOMPARE(f.window().viewport()->multisampling(), stored < 1.3);
            QCOMPARE(f.window().action("multisampling")->isChecked(), stored < 1.3);
        }

        // The user's choice: edges antialiased, the same fur, and remembered.
        f.freeze();
        f.window().action("multisampling")->setChecked(false);
        const QImage plain = f.frame();
        f.window().action("multisampling")->setChecked(true);
        QVERIFY(f.window().viewport()->multisampling());
        const QImage smooth = f.frame();
        QVERIFY(plain != smooth);
        const QColor bg = f.window().viewport()->background();
        QVERIFY(std::abs(coverage(plain, bg) - coverage(smooth, bg)) < 0.02);
        QCOMPARE(QSettings().value("viewport/multisampling").toBool(), true);
        settings.setValue("viewport/multisampleCost/" + keys.front(), 5.0); // would say off
        f.close();
        QVERIFY(f.open());
        QVERIFY2(f.window().viewport()->multisampling(), "the user's choice wins over the measurement");
        QSettings().remove("viewport/multisampling");
    }

    void floatBlendingIsAViewSettingRemembered()
    {
        f.freeze();
        f.window().action("multisampling")->setChecked(false);
        const QImage eightBit = f.frame();
        f.window().action("floatBlending")->setChecked(true);
        QVERIFY(f.window().viewport()->floatBlending());
        const QImage dithered = f.frame();
        QVERIFY(eightBit != dithered);
        // The same fur within a couple of levels: only the rounding moved.
        double sum = 0.0;
        for (int y = 0; y < eightBit.height(); ++y)
            for (int x = 0; x < eightBit.width(); ++x)
                sum += std::abs(qRed(eightBit.pixel(x, y)) - qRed(dithered.pixel(x, y)));
        const double meanLevels = sum / (double(eightBit.width()) * eightBit.height());
        QVERIFY2(meanLevels < 2.0, qPrintable(QString::number(meanLevels)));
        QCOMPARE(f.document().undoStack()->count(), 0); // a view setting, not an edit
        f.close();
        QVERIFY(f.open());
        QVERIFY(f.window().viewport()->floatBlending());
        QVERIFY(f.window().action("floatBlending")->isChecked());
        f.window().action("floatBlending")->setChecked(false);
        QSettings().remove("viewport/multisampling");
    }
};

int runViewportTests(int argc, char** argv)
{
    ViewportTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "viewport_test.moc"
