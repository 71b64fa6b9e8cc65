// Lit fur in the editor: the Shading group's controls with undo, the
// Lighting dock (lights, ambient, environment), Ctrl-drag on the key light,
// and the stage remembered between runs but never part of the document.
#include "editor_fixture.hpp"

#include "colour_button.hpp"
#include "lighting_panel.hpp"
#include "number_control.hpp"
#include "parameter_panel.hpp"
#include "viewport.hpp"

#include <fur/image/image_io.hpp>
#include <fur/lighting/stage_io.hpp>

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QLineF>
#include <QListWidget>
#include <QMouseEvent>
#include <QPushButton>
#include <QSettings>
#include <QTest>
#include <functional>

class LightingTest : public QObject {
    Q_OBJECT
    EditorFixture f;

    furstudio::ParameterPanel& panel() { return *f.window().panel(); }
    furstudio::LightingPanel& lighting() { return *f.window().lighting(); }

    void checkUndoable(const std::function<void()>& change,
                       const std::function<bool(const fur::Preset&)>& changed)
    {
        checkUndoableChange(f, change, changed);
    }

    static void choose(QComboBox* box, const QString& text)
    {
        const int i = box->findText(text);
        QVERIFY2(i >= 0, qPrintable(text));
        box->setCurrentIndex(i);
        emit box->activated(i); // as a click does
    }

private slots:
    void init()
    {
        QSettings().remove("viewport/stage");
        QVERIFY(f.open());
        f.freeze();
        QVERIFY(f.window().controller().newFromBuiltin("silky-fur"));
    }
    void cleanup() { f.close(); }

    void theShadingModelAndItsValuesAreUndoable()
    {
        QVERIFY(f.document().preset().shading.lit());
        furstudio::NumberControl* strength = panel().number("shading.primary.strength");
        QVERIFY(strength && strength->isEnabled());
        checkUndoable([&] { strength->spinBox()->setValue(1.5); },
                      [](const fur::Preset& p) { return p.shading.primary.strength == 1.5; });
        checkUndoable([&] { panel().number("shading.occlusion")->spinBox()->setValue(0.0); },
                      [](const fur::Preset& p) { return p.shading.occlusion == 0.0; });
        checkUndoable(
            [&] { choose(panel().comboBox("shading.secondaryMask"), "Noise"); },
            [](const fur::Preset& p) { return p.shading.secondaryMask == fur::SpecularMask::Noise; });
        f.prompter().colours.enqueue(QColor(255, 0, 0));
        checkUndoable([&] { panel().colourButton("shading.rimColour")->click(); },
                      [](const fur::Preset& p) { return p.shading.rimColour == glm::dvec3(1.0, 0.0, 0.0); });
        // Last: redo leaves the preset unlit, and its hair controls disabled.
        checkUndoable([&] { choose(panel().comboBox("shading.model"), "Unlit"); },
                      [](const fur::Preset& p) { return p.shading.model == fur::ShadingModel::Unlit; });
        QVERIFY(!panel().number("shading.primary.strength")->isEnabled());
    }

    void anUnlitPresetDisablesTheHairControlsAndIgnoresTheStage()
    {
        QVERIFY(f.window().controller().newFromBuiltin("leopard"));
        QVERIFY(!panel().number("shading.primary.strength")->isEnabled());
        QVERIFY(panel().comboBox("shading.model")->isEnabled());
        const QImage before = f.frame();
        QTest::qWait(200); // let pending updates land
        const long long frames = f.window().viewport()->framesRendered();
        lighting().number("azimuth")->spinBox()->setValue(120.0);
        QCOMPARE(f.window().viewport()->stage().lights[0].azimuthDegrees, 120.0);
        QTest::qWait(100);
        // Nothing to redraw: the stage does not reach an unlit preset.
        QCOMPARE(f.window().viewport()->framesRendered(), frames);
        QCOMPARE(f.frame(), before);
    }

    void theLightingDockChangesTheImageAndIsRemembered()
    {
        QCOMPARE(lighting().stage(), fur::defaultStage());
        const QImage before = f.frame();
        lighting().lightList()->setCurrentRow(0);
        lighting().number("azimuth")->spinBox()->setValue(100.0);
        QCOMPARE(f.window().viewport()->stage().lights[0].azimuthDegrees, 100.0);
        const QImage turned = f.frame();
        QVERIFY(turned != before);
        // The stage is not the document's: no undo step, nothing modified.
        QCOMPARE(f.document().undoStack()->count(), 0);
        QVERIFY(!f.document().isModified());

        lighting().addButton()->click();
        QCOMPARE(lighting().stage().lights.size(), 4u);
        QVERIFY(!lighting().addButton()->isEnabled()); // at most four
        lighting().lightList()->setCurrentRow(3);
        lighting().number("intensity")->spinBox()->setValue(2.5);
        QCOMPARE(lighting().stage().lights[3].intensity, 2.5);
        f.prompter().colours.enqueue(QColor(0, 0, 255));
        lighting().lightColour()->click();
        QCOMPARE(lighting().stage().lights[3].colour, glm::dvec3(0.0, 0.0, 1.0));
        choose(lighting().spaceBox(), "World");
        QCOMPARE(lighting().stage().lights[3].space, fur::LightSpace::World);
        lighting().removeButton()->click();
        QCOMPARE(lighting().stage().lights.size(), 3u);
        choose(lighting().ambientBox(), "None");
        QCOMPARE(lighting().stage().ambient.kind, fur::AmbientKind::None);
        const fur::Stage edited = lighting().stage();
        QCOMPARE(f.window().viewport()->stage(), edited);

        // A new window (the next run) starts under the same stage.
        QCOMPARE(QSettings().value("viewport/stage").toString().toStdString(), fur::stageToJson(edited));
        f.close();
        QVERIFY(f.open());
        QCOMPARE(f.window().lighting()->stage(), edited);
        QCOMPARE(f.window().viewport()->stage(), edited);
    }

    void aLightCastsTheBodysShadowWhenAsked()
    {
        // The key light (casting by default) from behind and to the side:
        // unchecked, the fur away from it brightens; checked again, it
        // darkens as it was; the map's size is the stage's, remembered with it.
        lighting().lightList()->setCurrentRow(0);
        lighting().number("azimuth")->spinBox()->setValue(-120.0);
        QVERIFY(lighting().shadowsBox()->isChecked());
        QVERIFY(lighting().lightList()->item(0)->text().contains("shadows"));
        const QImage cast = f.frame();
        lighting().shadowsBox()->click();
        QVERIFY(!f.window().viewport()->stage().lights[0].shadows);
        QVERIFY(!lighting().lightList()->item(0)->text().contains("shadows"));
        const QImage open = f.frame();
        lighting().shadowsBox()->click();
        QVERIFY(lighting().shadowsBox()->isChecked());
        QVERIFY(f.window().viewport()->stage().lights[0].shadows);
        const QImage shadowed = f.frame();
        QCOMPARE(shadowed, cast);
        const QColor background = f.window().viewport()->background();
        QVERIFY(meanFurColour(shadowed, background).lightness() <
                meanFurColour(open, background).lightness());
        choose(lighting().shadowMapSizeBox(), QString::fromUtf8("512 × 512"));
        QCOMPARE(f.window().viewport()->stage().shadowMapSize, 512);
        QVERIFY(f.frame() != shadowed);
        // The stage's, not the document's; remembered with the stage.
        QCOMPARE(f.document().undoStack()->count(), 0);
        const QString remembered = QSettings().value("viewport/stage").toString();
        QVERIFY2(remembered.contains("\"shadows\": true") && remembered.contains("\"shadowMapSize\": 512"),
                 qPrintable(remembered));
        // Another light shows its own choice.
        lighting().lightList()->setCurrentRow(1);
        QVERIFY(!lighting().shadowsBox()->isChecked());

        // View > Shadow Map: the key light's map in the corner, the body
        // standing out (near the light light) of the empty map (black).
        furstudio::Viewport* viewport = f.window().viewport();
        QVERIFY(viewport->shadowMapPicture().isNull());
        f.window().action("shadowMap")->setChecked(true);
        f.frame();
        const QImage map = viewport->shadowMapPicture();
        QVERIFY(!map.isNull());
        QCOMPARE(viewport->shadowMapLight(), 0);
        int empty = 0, body = 0;
        for (int y = 0; y < map.height(); ++y)
            for (int x = 0; x < map.width(); ++x)
                (qGray(map.pixel(x, y)) == 0 ? empty : body) += 1;
        QVERIFY2(empty > 0 && body > 0, qPrintable(QString("%1 empty, %2 body").arg(empty).arg(body)));
        // No light casting: nothing to show; off: gone.
        lighting().lightList()->setCurrentRow(0);
        lighting().shadowsBox()->click();
        f.frame();
        QVERIFY(viewport->shadowMapPicture().isNull());
        lighting().shadowsBox()->click();
        f.frame();
        QVERIFY(!viewport->shadowMapPicture().isNull());
        f.window().action("shadowMap")->setChecked(false);
        QVERIFY(viewport->shadowMapPicture().isNull());
    }

    void exposureAndToneMappingGradeALitFrameOnly()
    {
        const QImage before = f.frame();
        lighting().number("exposure")->spinBox()->setValue(1.0);
        QCOMPARE(f.window().viewport()->stage().exposure, 1.0);
        const QImage brighter = f.frame();
        QVERIFY(brighter != before);
        // Brighter on the whole: the mean fur colour rises.
        QVERIFY(meanFurColour(brighter, f.window().viewport()->background()).lightness() >
                meanFurColour(before, f.window().viewport()->background()).lightness());
        choose(lighting().toneMappingBox(), "Filmic");
        QCOMPARE(f.window().viewport()->stage().toneMapping, fur::ToneMapping::Filmic);
        QVERIFY(f.frame() != brighter);
        // The stage's, not the document's; remembered with the stage.
        QCOMPARE(f.document().undoStack()->count(), 0);
        QVERIFY(QSettings().value("viewport/stage").toString().contains("filmic"));
        // An unlit preset ignores both.
        QVERIFY(f.window().controller().newFromBuiltin("leopard"));
        const QImage unlit = f.frame();
        lighting().number("exposure")->spinBox()->setValue(0.0);
        choose(lighting().toneMappingBox(), "None (clip)");
        QCOMPARE(f.frame(), unlit);
    }

    void ctrlDragTurnsTheKeyLight()
    {
        furstudio::Viewport* viewport = f.window().viewport();
        const fur::DirectionalLight key = viewport->stage().lights[0];
        const fur::OrbitCamera orbit = viewport->orbitCamera();
        const QPoint start(200, 200);
        QTest::mousePress(viewport, Qt::LeftButton, Qt::ControlModifier, start);
        QMouseEvent move(QEvent::MouseMove, QPointF(start + QPoint(40, -20)),
                         viewport->mapToGlobal(QPointF(start + QPoint(40, -20))), Qt::LeftButton,
                         Qt::LeftButton, Qt::ControlModifier);
        QApplication::sendEvent(viewport, &move);
        QTest::mouseRelease(viewport, Qt::LeftButton, Qt::ControlModifier, start + QPoint(40, -20));
        // Half a degree a pixel: right by 40 turns it 20 degrees, up by 20 raises it 10.
        const fur::DirectionalLight turned = viewport->stage().lights[0];
        QCOMPARE(turned.azimuthDegrees, key.azimuthDegrees + 20.0);
        QCOMPARE(turned.elevationDegrees, key.elevationDegrees + 10.0);
        QCOMPARE(lighting().stage(), viewport->stage());
        QCOMPARE(lighting().number("azimuth")->value(), turned.azimuthDegrees);
        // The camera did not move.
        QCOMPARE(viewport->orbitCamera().yaw, orbit.yaw);
        QCOMPARE(viewport->orbitCamera().pitch, orbit.pitch);
    }

    void aLightGizmoDragTurnsItsLightAndPicksIt()
    {
        QSettings().remove("viewport/lightGizmos");
        furstudio::Viewport* viewport = f.window().viewport();
        f.frame();
        const std::vector<furstudio::LightGizmo> gizmos = viewport->lightGizmos();
        QCOMPARE(gizmos.size(), 3u);
        const furstudio::GizmoFrame frame = viewport->gizmoFrame();
        const std::optional<QPointF> shownCentre = frame.projection.project(frame.centre);
        QVERIFY(shownCentre);
        const QPointF centre = *shownCentre;
        // Where the default stage's camera lights come from: the key
        // (-40°, 35°) upper left, the fill (60°, 10°) right and a little up,
        // the rim (170°, 30°) behind the fur; each arrow points inwards.
        const furstudio::LightGizmo &key = gizmos[0], &fill = gizmos[1], &rim = gizmos[2];
        QVERIFY(key.handle.x() < centre.x() && key.handle.y() < centre.y() && !key.behind);
        QVERIFY(fill.handle.x() > centre.x() && fill.handle.y() < centre.y() && !fill.behind);
        QVERIFY(rim.behind);
        for (const furstudio::LightGizmo& g : gizmos)
            QVERIFY(QLineF(g.tip, centre).length() < QLineF(g.handle, centre).length());

        // A click on the fill's handle picks it in the dock; nothing turns.
        const fur::Stage before = viewport->stage();
        const fur::OrbitCamera orbit = viewport->orbitCamera();
        const QPoint fillHandle = fill.handle.toPoint();
        QTest::mouseClick(viewport, Qt::LeftButton, Qt::NoModifier, fillHandle);
        QCOMPARE(lighting().selectedLight(), 1);
        QCOMPARE(viewport->selectedLight(), 1);
        QCOMPARE(viewport->stage(), before);

        // The key's handle dragged halfway to where the fill's was: the key
        // now comes from the right of the eye and above, and its handle sits
        // under the pointer in the next frame.
        const QPoint from = key.handle.toPoint();
        const QPoint to = ((centre + fill.handle) / 2.0).toPoint();
        QTest::mousePress(viewport, Qt::LeftButton, Qt::NoModifier, from);
        for (const QPoint at : {from + (to - from) / 2, to}) {
            QMouseEvent move(QEvent::MouseMove, QPointF(at), viewport->mapToGlobal(QPointF(at)),
                             Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
            QApplication::sendEvent(viewport, &move);
        }
        QTest::mouseRelease(viewport, Qt::LeftButton, Qt::NoModifier, to);
        const fur::DirectionalLight turned = viewport->stage().lights[0];
        QVERIFY2(turned.azimuthDegrees > 0.0 && turned.azimuthDegrees < 60.0,
                 qPrintable(QString::number(turned.azimuthDegrees)));
        QVERIFY2(turned.elevationDegrees > 0.0 && turned.elevationDegrees < 35.0,
                 qPrintable(QString::number(turned.elevationDegrees)));
        QCOMPARE(viewport->stage().lights[1], before.lights[1]);
        QCOMPARE(lighting().stage(), viewport->stage());
        QCOMPARE(lighting().selectedLight(), 0);
        QCOMPARE(lighting().number("azimuth")->value(), turned.azimuthDegrees);
        f.frame();
        const QPointF landed = viewport->lightGizmos()[0].handle;
        QVERIFY2(
            QLineF(landed, QPointF(to)).length() < 1.0,
            qPrintable(QString("%1,%2 for %3,%4").arg(landed.x()).arg(landed.y()).arg(to.x()).arg(to.y())));
        // The camera stayed; the stage is the preview's: no undo step.
        QCOMPARE(viewport->orbitCamera().yaw, orbit.yaw);
        QCOMPARE(viewport->orbitCamera().pitch, orbit.pitch);
        QCOMPARE(f.document().undoStack()->count(), 0);

        // A light from the view's side sits just behind the sphere's rim (in
        // perspective the rim is nearer the eye than the sphere's middle): it
        // is drawn as behind, and a small drag moves it a little, not over to
        // the near side.
        lighting().lightList()->setCurrentRow(1);
        lighting().number("azimuth")->spinBox()->setValue(90.0);
        lighting().number("elevation")->spinBox()->setValue(0.0);
        f.frame();
        const furstudio::LightGizmo side = viewport->lightGizmos()[1];
        QVERIFY(side.behind);
        QTest::mousePress(viewport, Qt::LeftButton, Qt::NoModifier, side.handle.toPoint());
        const QPoint nudged = side.handle.toPoint() + QPoint(0, -3);
        QMouseEvent nudge(QEvent::MouseMove, QPointF(nudged), viewport->mapToGlobal(QPointF(nudged)),
                          Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(viewport, &nudge);
        QTest::mouseRelease(viewport, Qt::LeftButton, Qt::NoModifier, nudged);
        QVERIFY2(std::abs(viewport->stage().lights[1].azimuthDegrees - 90.0) < 5.0,
                 qPrintable(QString::number(viewport->stage().lights[1].azimuthDegrees)));
        // A world light is dragged in the world's angles: its handle lands under the pointer too.
        choose(lighting().spaceBox(), "World");
        f.frame();
        const furstudio::LightGizmo world = viewport->lightGizmos()[1];
        const QPoint worldTo = ((centre + key.handle) / 2.0).toPoint();
        QTest::mousePress(viewport, Qt::LeftButton, Qt::NoModifier, world.handle.toPoint());
        QMouseEvent toward(QEvent::MouseMove, QPointF(worldTo), viewport->mapToGlobal(QPointF(worldTo)),
                           Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(viewport, &toward);
        QTest::mouseRelease(viewport, Qt::LeftButton, Qt::NoModifier, worldTo);
        QCOMPARE(viewport->stage().lights[1].space, fur::LightSpace::World);
        f.frame();
        QVERIFY(QLineF(viewport->lightGizmos()[1].handle, QPointF(worldTo)).length() < 1.0);

        // None while painting, when turned off (remembered), or for an unlit preset.
        f.window().action("paint")->setChecked(true);
        f.frame();
        QVERIFY(viewport->lightGizmos().empty());
        f.window().action("paint")->setChecked(false);
        f.frame();
        QCOMPARE(viewport->lightGizmos().size(), 3u);
        f.window().action("lightGizmos")->setChecked(false);
        f.frame();
        QVERIFY(viewport->lightGizmos().empty());
        QCOMPARE(QSettings().value("viewport/lightGizmos").toBool(), false);
        f.window().action("lightGizmos")->setChecked(true);
        QVERIFY(f.window().controller().newFromBuiltin("leopard"));
        f.frame();
        QVERIFY(viewport->lightGizmos().empty());
        QSettings().remove("viewport/lightGizmos");
    }

    void anEnvironmentIsPickedAndABadOneChangesNothing()
    {
        fur::Image sky(64, 32, 3);
        for (int y = 0; y < sky.height; ++y)
            for (int x = 0; x < sky.width; ++x)
                for (int c = 0; c < 3; ++c)
                    sky.at(x, y, c) = y < 16 ? 2.0f : 0.1f;
        fur::writeImage(sky, f.path("sky.exr").toStdString());
        const QImage before = f.frame();
        f.prompter().files.enqueue(f.path("sky.exr"));
        lighting().environmentButton()->click();
        QVERIFY2(f.prompter().errors.isEmpty(), qPrintable(f.prompter().errors.join('\n')));
        const fur::Stage withSky = lighting().stage();
        QCOMPARE(withSky.ambient.kind, fur::AmbientKind::Environment);
        QVERIFY(withSky.ambient.environment.coefficients[0].r > 0.5);
        QVERIFY(lighting().environmentThumbnail()->pixmap().width() > 0);
        QVERIFY(f.frame() != before);

        writeText(f.path("broken.hdr"), "#?RADIANCE\nnot an image\n");
        f.prompter().files.enqueue(f.path("broken.hdr"));
        lighting().environmentButton()->click();
        QCOMPARE(f.prompter().errors.size(), 1);
        QVERIFY2(f.prompter().errors[0].contains("broken.hdr"), qPrintable(f.prompter().errors[0]));
        QCOMPARE(lighting().stage(), withSky);
        QCOMPARE(f.window().viewport()->stage(), withSky);
    }

    void theEnvironmentTurnsAndShowsBehindTheFur()
    {
        // Not an environment: nothing to turn or show, both off.
        QVERIFY(!lighting().number("environmentRotation")->isEnabled());
        QVERIFY(!lighting().backdropBox()->isEnabled());
        // A sky above, and below a ground red on one side and green on the other.
        fur::Image sky(64, 32, 3);
        for (int y = 0; y < sky.height; ++y)
            for (int x = 0; x < sky.width; ++x) {
                const glm::vec3 c = y < 16   ? glm::vec3(0.2f, 0.4f, 0.9f)
                                    : x < 32 ? glm::vec3(0.8f, 0.1f, 0.1f)
                                             : glm::vec3(0.1f, 0.7f, 0.1f);
                for (int k = 0; k < 3; ++k)
                    sky.at(x, y, k) = c[k];
            }
        fur::writeImage(sky, f.path("sky.exr").toStdString());
        f.prompter().files.enqueue(f.path("sky.exr"));
        lighting().environmentButton()->click();
        QVERIFY(lighting().number("environmentRotation")->isEnabled());
        QVERIFY(lighting().backdropBox()->isEnabled());
        const QImage colour = f.frame();
        const QColor background = f.window().viewport()->background();
        const auto isBackground = [&](const QImage& image) {
            const QColor corner = image.pixelColor(2, 2);
            return std::abs(corner.red() - background.red()) <= 1 &&
                   std::abs(corner.green() - background.green()) <= 1 &&
                   std::abs(corner.blue() - background.blue()) <= 1;
        };
        QVERIFY(isBackground(colour));

        // Shown: the corner is the environment's, not the colour.
        choose(lighting().backdropBox(), "Environment");
        QCOMPARE(f.window().viewport()->stage().backdrop, fur::Backdrop::Environment);
        const QImage sharp = f.frame();
        QVERIFY(!isBackground(sharp));
        choose(lighting().backdropBox(), "Environment, blurred");
        QCOMPARE(f.window().viewport()->stage().backdrop, fur::Backdrop::BlurredEnvironment);
        const QImage blurred = f.frame();
        QVERIFY(blurred != sharp && !isBackground(blurred));

        // Turned half round: its light and backdrop both change.
        lighting().number("environmentRotation")->spinBox()->setValue(180.0);
        QCOMPARE(f.window().viewport()->stage().ambient.rotationDegrees, 180.0);
        QVERIFY(f.frame() != blurred);
        // Shift + right drag turns it in the viewport, half a degree a
        // pixel (180 + 40 px: 200, i.e. -160), the key light left as it was.
        {
            furstudio::Viewport* viewport = f.window().viewport();
            const fur::DirectionalLight key = viewport->stage().lights[0];
            const QPoint start(200, 200), end = start + QPoint(40, -20);
            QTest::mousePress(viewport, Qt::RightButton, Qt::ShiftModifier, start);
            QMouseEvent move(QEvent::MouseMove, QPointF(end), viewport->mapToGlobal(QPointF(end)),
                             Qt::RightButton, Qt::RightButton, Qt::ShiftModifier);
            QApplication::sendEvent(viewport, &move);
            QTest::mouseRelease(viewport, Qt::RightButton, Qt::ShiftModifier, end);
            QCOMPARE(viewport->stage().ambient.rotationDegrees, -160.0);
            QCOMPARE(viewport->stage().lights[0], key);
            QCOMPARE(lighting().stage(), viewport->stage());
            QCOMPARE(lighting().number("environmentRotation")->value(), -160.0);
            lighting().number("environmentRotation")->spinBox()->setValue(180.0);
        }
        // The stage's, not the document's; remembered with the stage.
        QCOMPARE(f.document().undoStack()->count(), 0);
        const QString remembered = QSettings().value("viewport/stage").toString();
        QVERIFY2(remembered.contains("\"rotation\": 180") && remembered.contains("blurred environment"),
                 qPrintable(remembered));

        // Another ambient: both off, the choice kept, the colour behind the fur.
        choose(lighting().ambientBox(), "Hemisphere");
        QVERIFY(!lighting().backdropBox()->isEnabled());
        QCOMPARE(lighting().stage().backdrop, fur::Backdrop::BlurredEnvironment);
        QVERIFY(isBackground(f.frame()));
    }

    void aStageIsSavedLoadedAndReset()
    {
        // A stage worth keeping: an environment beside the file, a fourth light.
        fur::Image sky(64, 32, 3);
        for (int y = 0; y < sky.height; ++y)
            for (int x = 0; x < sky.width; ++x)
                for (int c = 0; c < 3; ++c)
                    sky.at(x, y, c) = y < 16 ? 1.5f : 0.2f;
        fur::writeImage(sky, f.path("sky.exr").toStdString());
        f.prompter().files.enqueue(f.path("sky.exr"));
        lighting().environmentButton()->click();
        QVERIFY(lighting().lightCountLabel()->isHidden());
        lighting().addButton()->click();
        // Full: Add is off and says why, in the dock and in its tooltip.
        QVERIFY(!lighting().addButton()->isEnabled());
        QVERIFY(!lighting().lightCountLabel()->isHidden());
        QVERIFY2(lighting().lightCountLabel()->text().contains("at most 4 lights"),
                 qPrintable(lighting().lightCountLabel()->text()));
        QCOMPARE(lighting().addButton()->toolTip(), lighting().lightCountLabel()->text());
        const fur::Stage kept = lighting().stage();
        QCOMPARE(kept.lights.size(), 4u);

        // Saved in the format fur render --stage reads, the environment
        // relative to the file; the dock's stage is unchanged.
        f.prompter().files.enqueue(f.path("look.json"));
        lighting().saveStageButton()->click();
        QVERIFY2(f.prompter().errors.isEmpty(), qPrintable(f.prompter().errors.join('\n')));
        const fur::Stage onDisk = fur::loadStageFile(f.path("look.json").toStdString());
        QCOMPARE(onDisk.ambient.environmentFile, std::string("sky.exr"));
        QCOMPARE(onDisk.lights, kept.lights);
        QCOMPARE(onDisk.ambient.environment, kept.ambient.environment);
        QCOMPARE(lighting().stage(), kept);

        // Reset: the default stage, in the dock and the viewport.
        lighting().resetStageButton()->click();
        QCOMPARE(lighting().stage(), fur::defaultStage());
        QCOMPARE(f.window().viewport()->stage(), fur::defaultStage());
        QVERIFY(lighting().addButton()->isEnabled());

        // Loaded back: the same stage, its environment absolute again.
        f.prompter().files.enqueue(f.path("look.json"));
        lighting().loadStageButton()->click();
        QCOMPARE(lighting().stage(), kept);
        QCOMPARE(f.window().viewport()->stage(), kept);

        // A bad stage file is refused naming it; nothing changes.
        writeText(f.path("bad-stage.json"), R"({"format": "fur-studio-stage", "version": 1, "lights": 3})");
        f.prompter().files.enqueue(f.path("bad-stage.json"));
        lighting().loadStageButton()->click();
        QCOMPARE(f.prompter().errors.size(), 1);
        QVERIFY2(f.prompter().errors[0].contains("bad-stage.json"), qPrintable(f.prompter().errors[0]));
        QCOMPARE(lighting().stage(), kept);
        // Cancelled dialogs change nothing either.
        lighting().loadStageButton()->click();
        lighting().saveStageButton()->click();
        QCOMPARE(lighting().stage(), kept);
        QCOMPARE(f.prompter().errors.size(), 1);
    }

private:
    static void writeText(const QString& path, const QByteArray& text)
    {
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(text);
    }
};

int runLightingTests(int argc, char** argv)
{
    LightingTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "lighting_test.moc"
