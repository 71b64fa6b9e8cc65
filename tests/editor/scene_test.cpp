// The preview scene under the viewport: an animated glTF mesh stands
// upright, its clips play with the fur (timeline: clip, play/pause, scrub,
// speed, loop), the fur scale fits the mesh, is editable and is
// remembered per mesh, and the Outline switches fur off a part (neither is
// written into the preset).
#include "editor_fixture.hpp"

#include "outline_panel.hpp"
#include "parameter_panel.hpp"
#include "scene_bar.hpp"
#include "texture_slot_editor.hpp"
#include "viewport.hpp"

#include <furtest/test_meshes.hpp>

#include <fur/mesh/fur_parts.hpp>
#include <fur/mesh/gltf_import.hpp>
#include <fur/render/fur_scale.hpp>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QPushButton>
#include <QSettings>
#include <QSlider>
#include <QTest>
#include <QToolButton>
#include <QTreeWidget>

class SceneTest : public QObject {
    Q_OBJECT
    EditorFixture f;

    furstudio::SceneBar& bar() { return *f.window().sceneBar(); }
    furstudio::Viewport& viewport() { return *f.window().viewport(); }

    QString importTube()
    {
        const QString file = f.path("tube.gltf");
        furtest::writeBendingCylinder(file.toStdString());
        if (!f.window().controller().importMesh(file))
            return {};
        return file;
    }

    // The bending tube standing on a platform: two parts.
    bool importStand()
    {
        const QString stand = f.path("stand.gltf");
        furtest::CylinderOptions withPlatform;
        withPlatform.platform = true;
        furtest::writeBendingCylinder(stand.toStdString(), withPlatform);
        return f.window().controller().importMesh(stand);
    }

private slots:
    void init() { QVERIFY(f.open()); }
    void cleanup() { f.close(); }

    void anAnimatedMeshListsItsClipsAndStandsUpright()
    {
        f.freeze();
        QVERIFY(!bar().clipChooser()->isEnabled()); // the box has no animation
        QVERIFY(!bar().playButton()->isEnabled());
        QVERIFY(!importTube().isEmpty());
        QCOMPARE(bar().clipChooser()->count(), 4);
        QCOMPARE(bar().clipChooser()->itemText(0), QString("Rest pose"));
        QCOMPARE(bar().clipChooser()->itemText(1), QString("Bend"));
        QCOMPARE(bar().clipChooser()->itemText(3), QString("Hop"));
        QVERIFY(viewport().orbitCamera().up == glm::dvec3(0.0, 1.0, 0.0));
        // In the rest pose the frame carries the rig's rest palette.
        QCOMPARE(viewport().frameParams().pose, viewport().rig().pose(-1, 0.0));
        const QImage image = f.frame();
        QVERIFY2(coverage(image, viewport().background()) > 0.02,
                 qPrintable(QString::number(coverage(image, viewport().background()))));
    }

    void aFileWithOneClipOpensWithItChosenAndPlaying()
    {
        // The critter has one clip, Walk: chosen and playing while the
        // animation runs; with the animation paused, chosen at its start.
        QVERIFY(f.window().controller().importMesh("critter"));
        QCOMPARE(bar().clipChooser()->currentText(), QString("Walk"));
        QCOMPARE(viewport().clip(), 0);
        QVERIFY(viewport().clipPlaying());
        QVERIFY(bar().playButton()->isChecked());
        f.freeze();
        QVERIFY(f.window().controller().importMesh("box"));
        QCOMPARE(viewport().clip(), -1);
        QVERIFY(f.window().controller().importMesh("critter"));
        QCOMPARE(viewport().clip(), 0);
        QVERIFY(!viewport().clipPlaying());
        QCOMPARE(viewport().clipTime(), 0.0);
        // The tube has three: it opens in the rest pose.
        QVERIFY(!importTube().isEmpty());
        QCOMPARE(viewport().clip(), -1);
    }

    void scrubbingPosesTheMeshAndTheFurFollows()
    {
        f.freeze();
        QVERIFY(!importTube().isEmpty());
        const QImage rest = f.frame();
        bar().clipChooser()->setCurrentIndex(1); // Bend
        QVERIFY(bar().scrubber()->isEnabled());
        bar().scrubber()->setValue(furstudio::SceneBar::kScrubSteps / 2); // 1 s of 2: fully bent
        QCOMPARE(viewport().clipTime(), 1.0);
        QCOMPARE(viewport().frameParams().pose, viewport().rig().pose(0, 1.0));
        const QImage bent = f.frame();
        QVERIFY(bent != rest);
        QVERIFY(!viewport().clipPlaying()); // scrubbing does not start playback
        // Back to the rest pose: the first image again.
        bar().clipChooser()->setCurrentIndex(0);
        QCOMPARE(f.frame(), rest);
    }

    void cameraFollowKeepsAClipThatMovesTheCharacterInView()
    {
        QSettings().remove("viewport/cameraFollow");
        f.freeze();
        QVERIFY(!importTube().isEmpty());
        bar().clipChooser()->setCurrentIndex(3); // Hop: up by 0.5 at half a second (a step)
        QVERIFY(bar().followBox()->isEnabled());
        // The fur's middle row in the image, as the centroid of its pixels.
        const auto furRow = [&](const QImage& image) {
            double sum = 0.0, count = 0.0;
            const QRgb background = viewport().background().rgb();
            for (int y = 0; y < image.height(); ++y)
                for (int x = 0; x < image.width(); ++x)
                    if (image.pixel(x, y) != background) {
                        sum += y;
                        count += 1.0;
                    }
            return count > 0.0 ? sum / count : -1.0;
        };
        const auto at = [&](double seconds) {
            bar().scrubber()->setValue(int(std::lround(seconds * furstudio::SceneBar::kScrubSteps)));
            return f.frame();
        };
        // Without follow the hop moves the fur up the image.
        const double restRow = furRow(at(0.25));
        QCOMPARE(viewport().clipTime(), 0.25); // the clip lasts 1 s
        const double hopRow = furRow(at(0.75));
        const double unfollowed = restRow - hopRow;
        QVERIFY2(unfollowed > 10.0, qPrintable(QString::number(unfollowed)));

        // With it the target moves as the furred parts' centre does, and the
        // fur stays where it was in the image.
        at(0.25);
        bar().followBox()->setChecked(true);
        QCOMPARE(QSettings().value("viewport/cameraFollow").toBool(), true);
        f.frame();
        const glm::dvec3 target = viewport().orbitCamera().target;
        const auto centre = [&] {
            const fur::FrameParams p = viewport().frameParams();
            return fur::furredBounds(viewport().mesh(), viewport().bareParts(), p.pose)
                .transformed(p.model)
                .centre();
        };
        const glm::dvec3 before = centre();
        const double followedRest = furRow(f.frame());
        const double followedHop = furRow(at(0.75));
        const glm::dvec3 moved = viewport().orbitCamera().target - target;
        const glm::dvec3 expected = centre() - before;
        QVERIFY2(expected.y > 0.1, qPrintable(QString::number(expected.y)));
        QVERIFY(glm::length(moved - expected) < 1e-9);
        QVERIFY2(std::abs(followedRest - followedHop) < 0.2 * unfollowed,
                 qPrintable(QString("%1 against %2").arg(followedRest - followedHop).arg(unfollowed)));
        bar().followBox()->setChecked(false);
        QSettings().remove("viewport/cameraFollow");
    }

    void playPausesAndLoopsOrHoldsAtTheEnd()
    {
        f.freeze();
        QVERIFY(!importTube().isEmpty());
        bar().clipChooser()->setCurrentIndex(3); // Hop: 1 s
        bar().speedBox()->setValue(4.0);
        QTest::mouseClick(bar().playButton(), Qt::LeftButton);
        QVERIFY(viewport().clipPlaying());
        // It plays though the wind's clock is frozen: frames keep coming.
        const long long frames = viewport().framesRendered();
        QTRY_VERIFY_WITH_TIMEOUT(viewport().framesRendered() >= frames + 3, 20000);
        QTest::mouseClick(bar().playButton(), Qt::LeftButton);
        QVERIFY(!viewport().clipPlaying());
        const double paused = viewport().clipTime();
        QTest::qWait(300);
        QCOMPARE(viewport().clipTime(), paused);
        // Looping: the time stays inside the clip however long it plays.
        QVERIFY(paused >= 0.0 && paused < 1.0);
        // Not looping: it stops at the end by itself and holds there.
        bar().loopBox()->setChecked(false);
        QTest::mouseClick(bar().playButton(), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(!viewport().clipPlaying(), 20000);
        QVERIFY(!bar().playButton()->isChecked());
        QCOMPARE(viewport().clipTime(), 1.0);
        QCOMPARE(bar().scrubber()->value(), furstudio::SceneBar::kScrubSteps);
    }

    void furScaleFitsIsEditableAndIsRememberedPerMesh()
    {
        f.freeze();
        QCOMPARE(viewport().furScale(), 1.0); // the box: the demo's own units
        QCOMPARE(bar().furScaleMode()->currentData().toInt(), int(fur::FurScale::Mode::RealSize));
        const QString file = importTube();
        QVERIFY(!file.isEmpty());
        const fur::ImportedMesh im = fur::importGltf(file.toStdString());
        const double fit = fur::FurScale{}.resolve(im.mesh);
        QCOMPARE(viewport().furScale(), fit);
        QCOMPARE(bar().furScaleMode()->currentData().toInt(), int(fur::FurScale::Mode::Fit));
        QCOMPARE(viewport().frameParams().furScale, fit);
        const QImage fitted = f.frame();
        // Real size: a glTF metre, a preset centimetre.
        bar().furScaleMode()->setCurrentIndex(
            bar().furScaleMode()->findData(int(fur::FurScale::Mode::RealSize)));
        QCOMPARE(viewport().furScale(), 0.01);
        QCOMPARE(bar().furScaleValue()->value(), 0.01);
        QVERIFY(f.frame() != fitted);
        // A value typed in makes the scale custom.
        bar().furScaleValue()->setValue(0.02);
        QMetaObject::invokeMethod(bar().furScaleValue(), "editingFinished");
        QCOMPARE(viewport().furScale(), 0.02);
        QCOMPARE(bar().furScaleMode()->currentData().toInt(), int(fur::FurScale::Mode::Value));
        // The preset is untouched.
        QVERIFY(!f.document().isModified());
        // Another mesh and back: this mesh's scale comes back.
        f.window().controller().importMesh("sphere");
        QCOMPARE(viewport().furScale(), 1.0);
        QVERIFY(f.window().controller().importMesh(file));
        QCOMPARE(viewport().furScale(), 0.02);
    }

    void theOutlineAndTheViewportShareTheSelectedPartAndFrameSelectedFramesIt()
    {
        f.freeze();
        QVERIFY(importStand());
        f.frame();
        const fur::Mesh& mesh = viewport().mesh();
        QCOMPARE(mesh.parts.size(), std::size_t(2));
        const int platform = mesh.parts[0].node == "Platform" ? 0 : 1, tube = 1 - platform;
        furstudio::OutlinePanel& outline = *f.window().outline();
        QVERIFY(viewport().selectionRect().isEmpty());
        // Selected in the Outline: the viewport boxes it.
        outline.tree()->topLevelItem(platform)->setSelected(true);
        QCOMPARE(viewport().selectedPart(), platform);
        QVERIFY(!viewport().selectionRect().isEmpty());
        // Frame Selected: the orbit camera round the platform (the
        // turntable is off: the model is the identity).
        f.window().action("frameSelected")->trigger();
        const fur::Bounds platformBounds = fur::furredBounds(mesh, {std::uint32_t(tube)});
        QVERIFY(glm::length(viewport().orbitCamera().target - platformBounds.centre()) < 1e-9);
        f.frame();
        QVERIFY2(viewport().selectionRect().width() > 0.5 * viewport().width(),
                 qPrintable(QString::number(viewport().selectionRect().width())));
        // A click on the tube selects it in both; one on the background, none.
        const fur::Bounds tubeBounds = fur::furredBounds(mesh, {std::uint32_t(platform)});
        const std::optional<QPointF> onTube = viewport().widgetPoint(tubeBounds.centre());
        QVERIFY(onTube);
        QCOMPARE(viewport().partAt(*onTube), tube);
        QTest::mouseClick(&viewport(), Qt::LeftButton, {}, onTube->toPoint());
        QCOMPARE(viewport().selectedPart(), tube);
        QCOMPARE(outline.selectedPart(), tube);
        QTest::mouseClick(&viewport(), Qt::LeftButton, {}, QPoint(2, 2));
        QCOMPARE(viewport().selectedPart(), -1);
        QCOMPARE(outline.selectedPart(), -1);
        // With nothing selected Frame Selected frames the fur: the tube's.
        f.window().action("frameSelected")->trigger();
        QVERIFY(glm::length(viewport().orbitCamera().target - tubeBounds.centre()) < 1e-9);
        // None and All: fur on no part, then on every one.
        QTest::mouseClick(outline.noneButton(), Qt::LeftButton);
        QCOMPARE(viewport().bareParts().size(), std::size_t(2));
        QTest::mouseClick(outline.allButton(), Qt::LeftButton);
        QVERIFY(viewport().bareParts().empty());
        QVERIFY(outline.bareParts().empty());
    }

    void isolateShowsTheSelectedPartAloneAndClicksPickAmongTheShownParts()
    {
        f.freeze();
        QVERIFY(importStand());
        const fur::Mesh& mesh = viewport().mesh();
        const int platform = mesh.parts[0].node == "Platform" ? 0 : 1, tube = 1 - platform;
        furstudio::OutlinePanel& outline = *f.window().outline();
        const QImage both = f.frame();
        const std::optional<QPointF> onTube =
            viewport().widgetPoint(fur::furredBounds(mesh, {std::uint32_t(platform)}).centre());
        QVERIFY(onTube);
        QCOMPARE(viewport().partAt(*onTube), tube);

        // The platform selected and isolated: the tube is hidden, in the
        // frame and to the mouse.
        outline.tree()->topLevelItem(platform)->setSelected(true);
        outline.isolateButton()->click();
        QVERIFY(viewport().isolating());
        QCOMPARE(viewport().frameParams().hiddenParts, std::vector<std::uint32_t>{std::uint32_t(tube)});
        const QImage platformAlone = f.frame();
        QVERIFY(platformAlone != both);
        QVERIFY(viewport().partAt(*onTube) != tube);
        // The tube selected instead: it alone.
        outline.tree()->setCurrentItem(outline.tree()->topLevelItem(tube));
        QCOMPARE(viewport().frameParams().hiddenParts, std::vector<std::uint32_t>{std::uint32_t(platform)});
        QCOMPARE(viewport().partAt(*onTube), tube);
        const QImage tubeAlone = f.frame();
        QVERIFY(tubeAlone != both && tubeAlone != platformAlone);
        // Nothing selected, or isolate off: every part, the first image again.
        QTest::mouseClick(&viewport(), Qt::LeftButton, {}, QPoint(2, 2));
        QCOMPARE(viewport().selectedPart(), -1);
        QVERIFY(viewport().frameParams().hiddenParts.empty());
        QCOMPARE(f.frame(), both);
        outline.tree()->topLevelItem(tube)->setSelected(true);
        outline.isolateButton()->click();
        QVERIFY(!viewport().isolating());
        QVERIFY(viewport().frameParams().hiddenParts.empty());
    }

    void aCharactersPlatformIsBareByDefaultAndTheFitGoesByTheBody()
    {
        f.freeze();
        const QString tube = f.path("tube.gltf"), stand = f.path("stand.gltf");
        furtest::writeBendingCylinder(tube.toStdString());
        furtest::CylinderOptions withPlatform;
        withPlatform.platform = true;
        furtest::writeBendingCylinder(stand.toStdString(), withPlatform);
        QVERIFY(f.window().controller().importMesh(tube));
        const double bodyFit = viewport().furScale();
        f.frame();
        const fur::OrbitCamera alone = viewport().orbitCamera();
        QVERIFY(f.window().controller().importMesh(stand));
        f.frame();
        // Framed on the body as without the platform (40 units across it).
        QVERIFY(glm::distance(viewport().orbitCamera().target, alone.target) < 1e-6);
        QCOMPARE(viewport().orbitCamera().distance, alone.distance);
        QTreeWidget* tree = f.window().outline()->tree();
        QCOMPARE(tree->topLevelItemCount(), 2);
        QCOMPARE(tree->topLevelItem(0)->checkState(0), Qt::Checked);   // the skinned body
        QCOMPARE(tree->topLevelItem(1)->checkState(0), Qt::Unchecked); // the platform
        QCOMPARE(viewport().bareParts(), (std::vector<std::uint32_t>{1}));
        QCOMPARE(viewport().furScale(), bodyFit);
        // Fur on the platform too, by the user: the fit takes it in.
        tree->topLevelItem(1)->setCheckState(0, Qt::Checked);
        QVERIFY(viewport().bareParts().empty());
        QVERIFY(viewport().furScale() > 10.0 * bodyFit);
    }

    void outlineSwitchesFurOffAPartAndRemembersIt()
    {
        f.freeze();
        const QString file = f.path("scene.gltf");
        furtest::writeTowerOnGround(file.toStdString());
        QVERIFY(f.window().controller().importMesh(file));
        QTreeWidget* tree = f.window().outline()->tree();
        QCOMPARE(tree->topLevelItemCount(), 2);
        QCOMPARE(tree->topLevelItem(1)->text(0), QString("Ground"));
        QCOMPARE(tree->topLevelItem(1)->text(1), QString("Disc"));
        QCOMPARE(tree->topLevelItem(1)->text(2), QString("Floor"));
        QCOMPARE(tree->topLevelItem(1)->checkState(0), Qt::Checked);
        const QImage allFur = f.frame();
        tree->topLevelItem(1)->setCheckState(0, Qt::Unchecked);
        QCOMPARE(viewport().bareParts(), (std::vector<std::uint32_t>{1}));
        QCOMPARE(viewport().frameParams().bareParts, (std::vector<std::uint32_t>{1}));
        // The fitted fur scale goes by the furred parts: the tower alone now.
        QCOMPARE(viewport().furScale(), fur::FurScale{}.resolve(viewport().mesh(), {1}));
        viewport().frameMesh(); // framed as an import of the mesh with that choice frames it
        const QImage bare = f.frame();
        QVERIFY(bare != allFur);
        QVERIFY(!f.document().isModified()); // the preview's choice, not the preset's
        // Another mesh and back: the choice comes back with the mesh.
        f.window().controller().importMesh("sphere");
        QVERIFY(viewport().bareParts().empty());
        QCOMPARE(tree->topLevelItemCount(), 1); // a built-in shape: fur on all of it
        QVERIFY(f.window().controller().importMesh(file));
        QCOMPARE(viewport().bareParts(), (std::vector<std::uint32_t>{1}));
        QCOMPARE(tree->topLevelItem(1)->checkState(0), Qt::Unchecked);
        QCOMPARE(f.frame(), bare);
    }

    void theDiffuseSlotTakesTheMeshsOwnColourAndBarePartsShowTheirTexture()
    {
        f.freeze();
        const QString file = f.path("textured.glb");
        furtest::writeTexturedTowerOnGround(file.toStdString());
        QVERIFY(f.window().controller().importMesh(file));
        const QColor leopard = meanFurColour(f.frame(), viewport().background());
        // "Mesh colour": the Coat's orange and cream checker colours the fur.
        furstudio::TextureSlotEditor* diffuse = f.window().panel()->slotEditor("textures.diffuse");
        QComboBox* kind = diffuse->kindBox();
        QVERIFY(kind->findText("Mesh colour") >= 0);
        QCOMPARE(f.window().panel()->slotEditor("textures.alpha")->kindBox()->findText("Mesh colour"), -1);
        checkUndoableChange(
            f,
            [&] {
                kind->setCurrentIndex(kind->findText("Mesh colour"));
                emit kind->activated(kind->currentIndex());
            },
            [](const fur::Preset& p) { return p.textures.diffuse.kind == fur::TextureSlot::Kind::Mesh; });
        const QColor coloured = meanFurColour(f.frame(), viewport().background());
        QVERIFY2(coloured != leopard, qPrintable(coloured.name() + " " + leopard.name()));
        // The floor bare: its blue checker (tinted by half red), not its fur.
        QTreeWidget* tree = f.window().outline()->tree();
        const QImage furred = f.frame();
        const int steps = f.document().undoStack()->count();
        tree->topLevelItem(1)->setCheckState(0, Qt::Unchecked);
        const QImage bare = f.frame();
        QVERIFY(bare != furred);
        QCOMPARE(f.document().undoStack()->count(), steps); // the preview's choice, not an edit
    }
};

int runSceneTests(int argc, char** argv)
{
    SceneTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "scene_test.moc"
