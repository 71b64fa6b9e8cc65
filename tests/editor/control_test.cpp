// Every kind of control in the parameter dock: moving it changes the preset
// and the image, undo restores both exactly, redo reapplies.
#include "editor_fixture.hpp"

#include "number_control.hpp"
#include "parameter_panel.hpp"
#include "ramp_bar.hpp"
#include "ramp_editor.hpp"
#include "texture_slot_editor.hpp"
#include "viewport.hpp"

#include <fur/image/image_io.hpp>
#include <fur/mesh/shapes.hpp>
#include <fur/mesh/uv_islands.hpp>
#include <fur/preset/preset_fields.hpp>

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QMouseEvent>
#include <QScrollBar>
#include <QSettings>
#include <QSlider>
#include <QSpinBox>
#include <QTest>
#include <QToolButton>
#include <QWheelEvent>
#include <functional>

class ControlTest : public QObject {
    Q_OBJECT
    EditorFixture f;

    furstudio::ParameterPanel& panel() { return *f.window().panel(); }

    void checkUndoableChange(const std::function<void()>& change,
                             const std::function<bool(const fur::Preset&)>& changed)
    {
        ::checkUndoableChange(f, change, changed);
    }

private slots:
    void init()
    {
        QVERIFY(f.open());
        f.freeze();
    }
    void cleanup() { f.close(); }

    void sliderDragIsOneUndoStep()
    {
        QSlider* slider = panel().number("shells.layers")->slider();
        checkUndoableChange(
            [&] {
                slider->setSliderDown(true);
                for (int position = 300; position <= 600; position += 50)
                    slider->setValue(position);
                slider->setSliderDown(false);
            },
            [](const fur::Preset& p) { return p.shells.layers == 77; });
        QCOMPARE(panel().number("shells.layers")->spinBox()->value(), 77.0);
    }

    void shiftDragsASliderTenTimesFinerWithoutAJump()
    {
        // Wind strength: a linear slider over 0-20. A drag with Shift moves
        // the handle a tenth of the mouse's travel; letting Shift go mid-drag
        // leaves the value where it is, and the drag goes on at full rate.
        // The whole drag is one undo step.
        furstudio::NumberControl* control = panel().number("wind.strength");
        QSlider* slider = control->slider();
        const double perPixel = 20.0 / slider->width(); // value a pixel of travel at full rate
        const int steps = f.document().undoStack()->index();
        const auto move = [&](int x, Qt::KeyboardModifiers modifiers) {
            QMouseEvent event(QEvent::MouseMove, QPointF(x, slider->height() / 2),
                              slider->mapToGlobal(QPointF(x, 0)), Qt::NoButton, Qt::LeftButton, modifiers);
            QCoreApplication::sendEvent(slider, &event);
        };
        slider->setSliderDown(true);
        const double start = control->value();
        move(20, Qt::ShiftModifier);
        move(120, Qt::ShiftModifier);
        const double fine = control->value();
        QVERIFY2(std::abs((fine - start) - 100.0 * 0.1 * perPixel) <= 0.021,
                 qPrintable(QString("fine: %1 for %2").arg(fine - start).arg(10.0 * perPixel)));
        move(125, Qt::NoModifier); // Shift let go: no jump
        QCOMPARE(control->value(), fine);
        move(145, Qt::NoModifier);
        QVERIFY2(std::abs((control->value() - fine) - 20.0 * perPixel) <= 0.021,
                 qPrintable(QString("full: %1 for %2").arg(control->value() - fine).arg(20.0 * perPixel)));
        slider->setSliderDown(false);
        QCOMPARE(f.document().undoStack()->index(), steps + 1);
        QCOMPARE(f.document().preset().wind.strength, control->value());
    }

    void theGroupsFoldRememberedAndTheFilterFindsRows()
    {
        // A click on a title folds the group; a new window (the next run)
        // opens it folded. The filter shows the matching rows of every
        // group, folded or not, and hides the groups with none; cleared,
        // the groups are as they were folded.
        QSettings().remove("parameters/collapsed");
        QVERIFY(panel().groupNames().contains("Shading"));
        QVERIFY(panel().isRowShown("Shading", "Occlusion"));
        QTest::mouseClick(panel().groupHeader("Shading"), Qt::LeftButton);
        QVERIFY(panel().isGroupCollapsed("Shading"));
        QVERIFY(!panel().isRowShown("Shading", "Occlusion"));
        QVERIFY(panel().isRowShown("Wind", "Strength"));
        {
            furstudio::ParameterPanel next(f.prompter());
            QVERIFY(next.isGroupCollapsed("Shading"));
            QVERIFY(!next.isGroupCollapsed("Wind"));
        }
        panel().filterBox()->setText("occl");
        QVERIFY(panel().isRowShown("Shading", "Occlusion"));
        QVERIFY(panel().isRowShown("Shading", "Occlusion curve"));
        QVERIFY(!panel().isRowShown("Shading", "Rim power"));
        QVERIFY(!panel().isRowShown("Wind", "Strength"));
        QVERIFY(!panel().groupHeader("Wind")->isVisibleTo(&panel()));
        panel().filterBox()->clear();
        QVERIFY(!panel().isRowShown("Shading", "Occlusion"));
        QVERIFY(panel().isRowShown("Wind", "Strength"));
        QVERIFY(panel().groupHeader("Wind")->isVisibleTo(&panel()));
        QTest::mouseClick(panel().groupHeader("Shading"), Qt::LeftButton);
        QVERIFY(panel().isRowShown("Shading", "Occlusion"));
        QVERIFY(QSettings().value("parameters/collapsed").toStringList().isEmpty());
    }

    void everyLengthShowsItsUnit()
    {
        // Lengths are in preset units, centimetres (docs/meshes.md, "Units").
        for (const char* key : {"shells.length", "wind.strength", "motion.maxBend"})
            QCOMPARE(panel().number(key)->spinBox()->suffix(), QStringLiteral(" cm"));
    }

    void spinBoxEdit()
    {
        // Fur length 5 over Leopard's 20 layers: the thickness follows, the layers stay.
        checkUndoableChange([&] { panel().number("shells.length")->spinBox()->setValue(5.0); },
                            [](const fur::Preset& p) {
                                return std::abs(p.shells.thickness - 0.25) < 1e-12 && p.shells.layers == 20;
                            });
    }

    void shellCountAndLayersKeepTheFurLength()
    {
        const QImage before = f.frame();
        // Leopard drawn with 75 shells: the file keeps 20 layers of 0.15.
        checkUndoableChange([&] { panel().number("shells.count")->spinBox()->setValue(75); },
                            [](const fur::Preset& p) {
                                return p.shells.count == 75 && p.shells.layers == 20 &&
                                       p.shells.thickness == 0.15;
                            });
        panel().number("shells.count")->spinBox()->setValue(75);
        QCOMPARE(f.window().viewport()->lastStats().shellsAuthored, 20);
        f.frame();
        QCOMPARE(f.window().viewport()->lastStats().shellCount, 75);
        // The same fur, sampled finer: close to the authored image, not 4x longer.
        const QImage finer = f.frame();
        QVERIFY(finer != before);
        const double covered = coverage(finer, f.window().viewport()->background());
        const double coveredBefore = coverage(before, f.window().viewport()->background());
        QVERIFY2(std::abs(covered - coveredBefore) < 0.03,
                 qPrintable(QString("%1 against %2").arg(covered).arg(coveredBefore)));
        // Authored layers 40 halve the thickness: still 3 units of fur.
        panel().number("shells.layers")->spinBox()->setValue(40);
        QCOMPARE(f.document().preset().shells.layers, 40);
        QVERIFY(std::abs(f.document().preset().shells.length() - 3.0) < 1e-9);
        QCOMPARE(f.document().preset().shells.count, 75);
        // Drawing the authored count again clears the override (the file as the demo's).
        panel().number("shells.count")->spinBox()->setValue(40);
        QCOMPARE(f.document().preset().shells.count, 0);
    }

    void windStrengthAndDirection()
    {
        checkUndoableChange([&] { panel().number("wind.strength")->spinBox()->setValue(4.0); },
                            [](const fur::Preset& p) { return p.wind.strength == 4.0; });
        checkUndoableChange([&] { panel().number("wind.azimuth")->spinBox()->setValue(90.0); },
                            [](const fur::Preset& p) {
                                return std::abs(p.wind.direction.x) < 1e-12 &&
                                       std::abs(p.wind.direction.y - 1.0) < 1e-12 &&
                                       p.wind.direction.z == 0.0;
                            });
    }

    void checkBoxToggle()
    {
        checkUndoableChange([&] { panel().checkBox("textures.mipmaps")->click(); },
                            [](const fur::Preset& p) { return p.textures.mipmaps; });
    }

    void cullingBackFacingShellsIsAControlWithUndo()
    {
        // The demo box turned: its far side's shells past the outline go.
        checkUndoableChange([&] { panel().checkBox("shells.cullBackFaces")->click(); },
                            [](const fur::Preset& p) { return p.shells.cullBackFaces; });
    }

    void prefilteredShellControlsWithUndo()
    {
        // The rule on and prefiltering allowed at any depth: the editor's
        // close view is deeper than 20 shells of 1.5 px, so the authored
        // count is drawn until each shell may stand for 16 px.
        panel().checkBox("lod.enabled")->click();
        panel().number("lod.prefilterDepth")->spinBox()->setValue(1000.0);
        QVERIFY(f.document().preset().lod.enabled);
        checkUndoableChange([&] { panel().number("lod.prefilterParallax")->spinBox()->setValue(16.0); },
                            [](const fur::Preset& p) { return p.lod.prefilterParallax == 16.0; });
        checkUndoableChange([&] { panel().number("lod.prefilterDepth")->spinBox()->setValue(0.0); },
                            [](const fur::Preset& p) { return p.lod.prefilterDepth == 0.0; });
    }

    void groomingControlsCombAndHangTheFur()
    {
        // Gravity hangs Leopard's fur on the demo box (its down, -Z).
        checkUndoableChange([&] { panel().number("groom.gravity")->spinBox()->setValue(0.7); },
                            [](const fur::Preset& p) { return p.groom.gravity == 0.7; });
        // Off the mesh's down: glTF's (-Y), sideways on the Z-up box.
        checkUndoableChange(
            [&] { panel().checkBox("groom.meshDown")->click(); },
            [](const fur::Preset& p) { return p.groom.gravityDirection == glm::dvec3(0, -1, 0); });
        // A direction map from its own generators only, then the comb bends along it.
        furstudio::TextureSlotEditor* direction = panel().slotEditor("textures.direction");
        QComboBox* kind = direction->kindBox();
        kind->setCurrentIndex(kind->findText("Generator"));
        emit kind->activated(kind->currentIndex());
        QCOMPARE(f.document().preset().textures.direction.generator.name, std::string("combed"));
        QVERIFY(direction->generatorBox()->findText("swirl") >= 0);
        QCOMPARE(direction->generatorBox()->findText("strands"), -1);
        QCOMPARE(direction->kindBox()->findText("Mesh colour"), -1);
        checkUndoableChange([&] { panel().number("groom.strength")->spinBox()->setValue(0.8); },
                            [](const fur::Preset& p) { return p.groom.strength == 0.8; });
    }

    void comboBoxChoice()
    {
        QComboBox* box = panel().rampEditor()->interpolationBox();
        checkUndoableChange(
            [&] { box->setCurrentIndex(box->findText("Constant")); },
            [](const fur::Preset& p) { return p.ramp.interpolation == fur::RampInterpolation::Constant; });
        QCOMPARE(f.document().undoStack()->undoText(), QString("Ramp interpolation"));
    }

    void rampStopValueAboveOne()
    {
        furstudio::RampEditor* ramp = panel().rampEditor();
        ramp->bar()->selectStop(0);
        checkUndoableChange([&] { ramp->channelBox(0)->setValue(2.5); },
                            [](const fur::Preset& p) { return p.ramp.stops[0].rgba.r == 2.5; });
        // The step says what changed; the ends say which is root and which tip.
        QCOMPARE(f.document().undoStack()->undoText(), QString("Ramp stop 1 colour"));
        QVERIFY(ramp->findChild<QLabel*>("rampRoot") && ramp->findChild<QLabel*>("rampTip"));
        QVERIFY(ramp->findChild<QLabel*>("rampRoot")->text().contains("root"));
    }

    void rampBarAddsDragsAndDeletesStops()
    {
        furstudio::RampBar* bar = panel().rampEditor()->bar();
        const int y = bar->height() / 2;
        const int stops = int(f.document().preset().ramp.stops.size());
        checkUndoableChange(
            [&] { QTest::mouseClick(bar, Qt::LeftButton, Qt::NoModifier, QPoint(bar->xAt(0.5), y)); },
            [&](const fur::Preset& p) { return int(p.ramp.stops.size()) == stops + 1; });
        // Stops are kept sorted: Leopard's two at the root and the tip, the
        // new one between them.
        QCOMPARE(stops, 2);
        const int newStop = 1;
        QCOMPARE(bar->selectedStop(), newStop);
        // Drag the new stop's handle: one step however many moves.
        const int handleY = bar->height() - 4;
        checkUndoableChange(
            [&] {
                QTest::mousePress(bar, Qt::LeftButton, Qt::NoModifier, QPoint(bar->xAt(0.5), handleY));
                for (double t = 0.5; t >= 0.2; t -= 0.05)
                    QTest::mouseMove(bar, QPoint(bar->xAt(t), handleY));
                QTest::mouseRelease(bar, Qt::LeftButton, Qt::NoModifier, QPoint(bar->xAt(0.2), handleY));
            },
            [&](const fur::Preset& p) {
                return std::abs(p.ramp.stops[std::size_t(newStop)].position - 0.2) < 0.01;
            });
        // A colour from the dialog (scripted), alpha included.
        f.prompter().colours.enqueue(QColor(255, 0, 0, 128));
        checkUndoableChange(
            [&] { QTest::mouseDClick(bar, Qt::LeftButton, Qt::NoModifier, QPoint(bar->xAt(0.2), handleY)); },
            [&](const fur::Preset& p) {
                const glm::dvec4 c = p.ramp.stops[std::size_t(newStop)].rgba;
                return c.r == 1.0 && c.g == 0.0 && std::abs(c.a - 128.0 / 255.0) < 1e-6;
            });
        checkUndoableChange(
            [&] {
                bar->setFocus();
                QTest::keyClick(bar, Qt::Key_Delete);
            },
            [&](const fur::Preset& p) { return int(p.ramp.stops.size()) == stops; });
    }

    void rampStopsStaySortedAndRoundedAndTheDraggedStopStaysSelected()
    {
        // Stops added at 0.3 and 0.6 (between the root's and the tip's), the
        // one at 0.3 dragged past the other to 0.8: it is the third stop
        // then, still the one selected; every number has at most six
        // decimals, so the saved file holds what is shown.
        furstudio::RampBar* bar = panel().rampEditor()->bar();
        const int handleY = bar->height() - 4;
        QTest::mouseClick(bar, Qt::LeftButton, Qt::NoModifier, QPoint(bar->xAt(0.3), bar->height() / 2));
        QTest::mouseClick(bar, Qt::LeftButton, Qt::NoModifier, QPoint(bar->xAt(0.6), bar->height() / 2));
        QCOMPARE(bar->selectedStop(), 2);
        QTest::mousePress(bar, Qt::LeftButton, Qt::NoModifier, QPoint(bar->xAt(0.3), handleY));
        QCOMPARE(bar->selectedStop(), 1);
        const glm::dvec4 dragged = f.document().preset().ramp.stops[1].rgba;
        for (int step = 0; step <= 10; ++step)
            QTest::mouseMove(bar, QPoint(bar->xAt(0.3 + 0.05 * step), handleY));
        QTest::mouseRelease(bar, Qt::LeftButton, Qt::NoModifier, QPoint(bar->xAt(0.8), handleY));
        const fur::ColourRamp ramp = f.document().preset().ramp;
        QCOMPARE(int(ramp.stops.size()), 4);
        QCOMPARE(bar->selectedStop(), 2);
        QCOMPARE(ramp.stops[2].rgba, dragged);
        QVERIFY(std::abs(ramp.stops[2].position - 0.8) < 0.01);
        for (std::size_t i = 0; i + 1 < ramp.stops.size(); ++i)
            QVERIFY(ramp.stops[i].position <= ramp.stops[i + 1].position);
        for (const fur::ColourStop& stop : ramp.stops) {
            QCOMPARE(std::round(stop.position * 1e6) / 1e6, stop.position);
            for (int c = 0; c < 4; ++c)
                QCOMPARE(std::round(stop.rgba[c] * 1e6) / 1e6, stop.rgba[c]);
        }
    }

    void generatorParametersReadAsWords()
    {
        // Leopard's generator: its parameters by name in words, no JSON key.
        furstudio::TextureSlotEditor* diffuse = panel().slotEditor("textures.diffuse");
        QStringList labels;
        for (const QLabel* label : diffuse->findChildren<QLabel*>())
            labels << label->text();
        QVERIFY2(labels.contains("Rosette size") && labels.contains("Ring width") && labels.contains("Scale"),
                 qPrintable(labels.join(", ")));
        QVERIFY(!labels.contains("rosetteSize"));
    }

    void textureGeneratorSeedAndKind()
    {
        furstudio::TextureSlotEditor* diffuse = panel().slotEditor("textures.diffuse");
        checkUndoableChange([&] { diffuse->seedBox()->setValue(7); },
                            [](const fur::Preset& p) { return p.textures.diffuse.generator.seed == 7; });
        // Generator -> none: white fur.
        QComboBox* kind = diffuse->kindBox();
        checkUndoableChange(
            [&] {
                kind->setCurrentIndex(kind->findText("None"));
                emit kind->activated(kind->currentIndex());
            },
            [](const fur::Preset& p) { return p.textures.diffuse.kind == fur::TextureSlot::Kind::None; });
    }

    void theDiffusesColourSpaceIsAControlWithUndo()
    {
        // Only the colour slot has one, shown for a file or a generator; a
        // lit preset decodes by it (an unlit one draws the same either way).
        QVERIFY(f.window().controller().newFromBuiltin("silky-fur"));
        furstudio::TextureSlotEditor* diffuse = panel().slotEditor("textures.diffuse");
        QVERIFY(panel().slotEditor("textures.alpha")->colourSpaceBox() == nullptr);
        QComboBox* space = diffuse->colourSpaceBox();
        QVERIFY(space != nullptr);
        QCOMPARE(f.document().preset().textures.diffuse.kind, fur::TextureSlot::Kind::Generator);
        QVERIFY(space->isVisibleTo(diffuse));
        QCOMPARE(space->currentText(), QString("sRGB colours"));
        checkUndoableChange(
            [&] {
                space->setCurrentIndex(space->findData(int(fur::ColourSpace::Linear)));
                emit space->activated(space->currentIndex());
            },
            [](const fur::Preset& p) { return p.textures.diffuse.colourSpace == fur::ColourSpace::Linear; });
        QComboBox* kind = diffuse->kindBox();
        kind->setCurrentIndex(kind->findText("Mesh colour"));
        emit kind->activated(kind->currentIndex());
        QVERIFY(!space->isVisibleTo(diffuse)); // a mesh's colours follow glTF's rules
    }

    void textureFilePickedAndReloadedWhenItChanges()
    {
        // A red 8x8 diffuse map, picked through the slot's file dialog.
        const QString file = f.path("diffuse.png");
        fur::Image red(8, 8, 4);
        for (std::size_t i = 0; i < red.pixels.size(); i += 4)
            red.pixels[i] = red.pixels[i + 3] = 1.0f;
        fur::writePng(red, file.toStdString());
        furstudio::TextureSlotEditor* diffuse = panel().slotEditor("textures.diffuse");
        f.prompter().files.enqueue(file);
        checkUndoableChange(
            [&] {
                QComboBox* kind = diffuse->kindBox();
                kind->setCurrentIndex(kind->findText("File"));
                emit kind->activated(kind->currentIndex());
            },
            [&](const fur::Preset& p) {
                return p.textures.diffuse.kind == fur::TextureSlot::Kind::File &&
                       QString::fromStdString(p.textures.diffuse.file) == file;
            });
        const QColor redFur = meanFurColour(f.frame(), f.window().viewport()->background());
        QVERIFY2(redFur.red() > 2 * redFur.blue(), qPrintable(redFur.name()));

        // Rewritten on disk (blue): the viewport follows without an edit.
        const int steps = f.document().undoStack()->count();
        QTest::qWait(50);
        fur::Image blue(8, 8, 4);
        for (std::size_t i = 0; i < blue.pixels.size(); i += 4)
            blue.pixels[i + 2] = blue.pixels[i + 3] = 1.0f;
        fur::writePng(blue, file.toStdString());
        QTRY_VERIFY_WITH_TIMEOUT(meanFurColour(f.frame(), f.window().viewport()->background()).blue() >
                                     2 * meanFurColour(f.frame(), f.window().viewport()->background()).red(),
                                 10000);
        QCOMPARE(f.document().undoStack()->count(), steps);
    }

    void badImageIsReportedAndChangesNothing()
    {
        const QString file = f.path("broken.png");
        QFile out(file);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write("\x89PNG\r\n\x1a\n not really a png");
        out.close();
        const fur::Preset before = f.document().preset();
        const QImage image = f.frame();
        panel().slotEditor("textures.alpha")->chooseFile(file);
        QCOMPARE(f.prompter().errors.size(), 1);
        QVERIFY2(f.prompter().errors.front().contains("broken.png"), qPrintable(f.prompter().errors.front()));
        QVERIFY(f.document().preset() == before);
        QCOMPARE(f.document().undoStack()->count(), 0);
        QCOMPARE(f.frame(), image);
        QCOMPARE(panel().slotEditor("textures.alpha")->kindBox()->currentText(), QString("Generator"));
    }

    void editBreakingAFileRuleIsRefused()
    {
        // A length texture source needs a length texture: refused like a bad file.
        QComboBox* source = panel().comboBox("length.source");
        const fur::Preset before = f.document().preset();
        source->setCurrentIndex(source->findData(int(fur::LengthSource::Texture)));
        emit source->activated(source->currentIndex());
        QCOMPARE(f.prompter().errors.size(), 1);
        QVERIFY2(f.prompter().errors.front().contains("/length/source"),
                 qPrintable(f.prompter().errors.front()));
        QVERIFY(f.document().preset() == before);
        QCOMPARE(source->currentData().toInt(), int(fur::LengthSource::None));
    }

    void aStrandShapeControlChangesTheImageWithUndo()
    {
        // Tapered tips on Leopard: the shaped variant's image, undone exactly.
        checkUndoableChange(
            [&] { panel().number("strand.tipThickness")->spinBox()->setValue(0.25); },
            [](const fur::Preset& p) { return p.strand.tipThickness == 0.25 && p.strand.shaped(); });
        f.frame(); // redone: the shaped variant draws
        QVERIFY2(f.window().viewport()->lastStats().variant.find("strand-shape") != std::string::npos,
                 f.window().viewport()->lastStats().variant.c_str());
    }

    void selfShadowingIsAControlWithUndoThatEnablesItsDensity()
    {
        // Silky Fur lit: self-shadowing from 0 compiles its variant, and
        // the density row is enabled only while it is on; each a step.
        QVERIFY(f.window().controller().newFromBuiltin("silky-fur"));
        f.frame();
        QVERIFY(!panel().number("shading.selfShadowDensity")->isEnabled());
        checkUndoableChange([&] { panel().number("shading.selfShadow")->spinBox()->setValue(0.75); },
                            [](const fur::Preset& p) { return p.shading.selfShadow == 0.75; });
        f.frame(); // redone: the variant draws
        QVERIFY2(f.window().viewport()->lastStats().variant.find("self-shadow") != std::string::npos,
                 f.window().viewport()->lastStats().variant.c_str());
        QVERIFY(panel().number("shading.selfShadowDensity")->isEnabled());
        checkUndoableChange([&] { panel().number("shading.selfShadowDensity")->spinBox()->setValue(9.0); },
                            [](const fur::Preset& p) { return p.shading.selfShadowDensity == 9.0; });
    }

    void finControlsChangeTheImageWithUndo()
    {
        // Fins on Leopard: the fin pass draws (one draw), undone exactly;
        // the fade is a step of its own.
        checkUndoableChange([&] { panel().number("fins.strength")->spinBox()->setValue(0.8); },
                            [](const fur::Preset& p) { return p.fins.strength == 0.8 && p.fins.on(); });
        f.frame(); // redone: fins draw
        QCOMPARE(f.window().viewport()->lastStats().finDrawCalls, 1);
        checkUndoableChange([&] { panel().number("fins.fade")->spinBox()->setValue(2.0); },
                            [](const fur::Preset& p) { return p.fins.fade == 2.0; });
    }

    void theTilingChoiceSwitchesToRealSizeWithUndo()
    {
        // Per UV (the demo's) to by real size: the tile is what Leopard's
        // uvScale gives on the demo box (a face's preset units per UV unit
        // over it), the UV tiling rows are disabled and the tile size's
        // enabled; undo goes back.
        QComboBox* tiling = panel().comboBox("textures.tiling");
        QVERIFY(tiling);
        QCOMPARE(tiling->currentData().toInt(), 0);
        QVERIFY(!panel().number("textures.tileSize")->isEnabled());
        QVERIFY(panel().number("textures.uvScale.u")->isEnabled());
        const double face = fur::findUvIslands(fur::makeRoundedBox()).islands[0].unitsPerUv();
        const double expected = face / f.document().preset().textures.uvScale.x;
        // On the box the look is kept: one repeat per face either way.
        const fur::Preset before = f.document().preset();
        const QImage perUv = f.frame();
        const int steps = f.document().undoStack()->index();
        tiling->setCurrentIndex(tiling->findData(1));
        emit tiling->activated(tiling->currentIndex());
        QCOMPARE(f.document().undoStack()->index(), steps + 1);
        QVERIFY(std::abs(f.document().preset().textures.tileSize - expected) < 1e-9);
        const QImage bySize = f.frame();
        int changed = 0;
        for (int y = 0; y < perUv.height(); ++y)
            for (int x = 0; x < perUv.width(); ++x) {
                const QColor a = perUv.pixelColor(x, y), b = bySize.pixelColor(x, y);
                changed += std::max({std::abs(a.red() - b.red()), std::abs(a.green() - b.green()),
                                     std::abs(a.blue() - b.blue())}) > 2;
            }
        QVERIFY2(changed < perUv.width() * perUv.height() / 100, qPrintable(QString::number(changed)));
        f.document().undoStack()->undo();
        QVERIFY(f.document().preset() == before);
        QCOMPARE(tiling->currentData().toInt(), 0);
        f.document().undoStack()->redo();
        QCOMPARE(tiling->currentData().toInt(), 1);
        QVERIFY(panel().number("textures.tileSize")->isEnabled());
        QVERIFY(!panel().number("textures.uvScale.u")->isEnabled());
        QVERIFY(!panel().number("textures.uvScale.v")->isEnabled());
        // The tile size itself is a number with undo; back per UV, 0 again.
        checkUndoableChange([&] { panel().number("textures.tileSize")->spinBox()->setValue(6.0); },
                            [](const fur::Preset& p) { return p.textures.tileSize == 6.0; });
        tiling->setCurrentIndex(tiling->findData(0));
        emit tiling->activated(tiling->currentIndex());
        QCOMPARE(f.document().preset().textures.tileSize, 0.0);
        QVERIFY(panel().number("textures.uvScale.u")->isEnabled());
    }

    void theTilingChoiceProjectsTriplanarWithUndo()
    {
        // Per UV to triplanar: a tile size as by real size, the projection
        // set, the sharpness row enabled only then, a number with undo.
        // Undo goes back to per UV; by real size from triplanar keeps the
        // tile.
        QComboBox* tiling = panel().comboBox("textures.tiling");
        QVERIFY(!panel().number("textures.triplanarSharpness")->isEnabled());
        const fur::Preset before = f.document().preset();
        const int steps = f.document().undoStack()->index();
        tiling->setCurrentIndex(tiling->findData(2));
        emit tiling->activated(tiling->currentIndex());
        QCOMPARE(f.document().undoStack()->index(), steps + 1);
        const fur::Preset projected = f.document().preset();
        QVERIFY(projected.textures.triplanar());
        QVERIFY(projected.textures.tileSize > 0.0);
        QVERIFY(panel().number("textures.triplanarSharpness")->isEnabled());
        QVERIFY(!panel().number("textures.uvScale.u")->isEnabled());
        f.document().undoStack()->undo();
        QVERIFY(f.document().preset() == before);
        QCOMPARE(tiling->currentData().toInt(), 0);
        QVERIFY(!panel().number("textures.triplanarSharpness")->isEnabled());
        f.document().undoStack()->redo();
        QCOMPARE(tiling->currentData().toInt(), 2);
        checkUndoableChange([&] { panel().number("textures.triplanarSharpness")->spinBox()->setValue(8.0); },
                            [](const fur::Preset& p) { return p.textures.triplanarSharpness == 8.0; });
        tiling->setCurrentIndex(tiling->findData(1));
        emit tiling->activated(tiling->currentIndex());
        QVERIFY(f.document().preset().textures.tilesByIsland());
        QCOMPARE(f.document().preset().textures.tileSize, projected.textures.tileSize);
    }

    void theAlphaThumbnailShowsOneStrandChannelAtATime()
    {
        // Leopard's strands mask: the profile, then each strand's random
        // value (another picture), then back; the preset does not change.
        QComboBox* view = panel().comboBox("textures.alpha.view");
        furstudio::TextureSlotEditor* alpha = panel().slotEditor("textures.alpha");
        const QImage profile = alpha->thumbnail();
        QVERIFY(!profile.isNull());
        const int steps = f.document().undoStack()->count();
        view->setCurrentIndex(1);
        const QImage random = alpha->thumbnail();
        QVERIFY(random != profile);
        QCOMPARE(f.document().undoStack()->count(), steps);
        view->setCurrentIndex(0);
        QCOMPARE(alpha->thumbnail(), profile);
        // The strand channel is offered for files in the alpha slot only.
        const auto offersStrand = [](const furstudio::TextureSlotEditor* editor) {
            for (const QComboBox* box : editor->findChildren<QComboBox*>())
                if (box->findText("Strand (red, green, blue)") >= 0)
                    return true;
            return false;
        };
        QVERIFY(offersStrand(alpha));
        QVERIFY(!offersStrand(panel().slotEditor("textures.length")));
    }

    // Sends the wheel turned one notch towards the user (scrolling down) at
    // the middle of `widget`.
    static void wheelDown(QWidget* widget)
    {
        const QPointF at(widget->width() / 2.0, widget->height() / 2.0);
        QWheelEvent wheel(at, widget->mapToGlobal(at), QPoint(), QPoint(0, -120), Qt::NoButton,
                          Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(widget, &wheel);
    }

    void theWheelScrollsThePanelAndEditsOnlyAFocusedControl()
    {
        // A window short enough that the parameters dock scrolls.
        f.window().resize(1000, 420);
        QTRY_VERIFY(panel().verticalScrollBar()->maximum() > 0);
        f.window().activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&f.window()));
        f.window().setFocus();
        const fur::Preset before = f.document().preset();
        const int steps = f.document().undoStack()->count();
        QDoubleSpinBox* spin = panel().number("shells.layers")->spinBox();
        QSlider* slider = panel().number("shells.layers")->slider();
        QComboBox* combo = panel().comboBox("length.source");
        QVERIFY(combo);
        for (QWidget* control :
             {static_cast<QWidget*>(spin), static_cast<QWidget*>(slider), static_cast<QWidget*>(combo)}) {
            QVERIFY(!control->hasFocus());
            QCOMPARE(control->focusPolicy() & Qt::WheelFocus, Qt::StrongFocus); // the wheel never focuses
            panel().verticalScrollBar()->setValue(0);
            wheelDown(control);
            QVERIFY2(panel().verticalScrollBar()->value() > 0, "the panel scrolled");
            QVERIFY(!control->hasFocus());
        }
        QVERIFY(f.document().preset() == before);
        QCOMPARE(f.document().undoStack()->count(), steps);

        // Focused (a click or Tab), the spin box takes the wheel: one step down.
        spin->setFocus();
        QTRY_VERIFY(spin->hasFocus());
        const double layers = spin->value();
        wheelDown(spin);
        QCOMPARE(spin->value(), layers - spin->singleStep());
        QCOMPARE(f.document().preset().shells.layers, int(layers - spin->singleStep()));
    }

    void everyPresetFieldHasItsControl()
    {
        // The panel's rows are made from the preset field table: each field
        // with a generated row has its control under its key, and moving a
        // number moves that field (read through the table's own path).
        for (const fur::PresetField& field : fur::presetFields()) {
            if (field.editor.row != fur::EditorRow::Generated)
                continue;
            const QString key = furstudio::ParameterPanel::text(field.editor.key);
            switch (field.type) {
            case fur::FieldType::Bool:
                QVERIFY2(panel().checkBox(key), qPrintable(key));
                break;
            case fur::FieldType::Choice:
                QVERIFY2(panel().comboBox(key), qPrintable(key));
                QCOMPARE(panel().comboBox(key)->count(), int(field.choices.size()));
                break;
            case fur::FieldType::Colour:
                QVERIFY2(panel().colourButton(key), qPrintable(key));
                break;
            case fur::FieldType::Slot:
                QVERIFY2(panel().slotEditor(key), qPrintable(key));
                break;
            case fur::FieldType::Integer:
            case fur::FieldType::Number:
            case fur::FieldType::Vector: {
                for (int c = 0; c < field.components; ++c) {
                    const QString componentKey =
                        field.components == 1
                            ? key
                            : key + "." + QString("uvxyz").mid(field.components == 2 ? c : 2 + c, 1);
                    furstudio::NumberControl* control = panel().number(componentKey);
                    QVERIFY2(control, qPrintable(componentKey));
                    // The spin box holds the field's own range: what it offers, a file can hold.
                    QVERIFY2(qFuzzyCompare(1.0 + control->spinBox()->minimum(), 1.0 + field.range.min),
                             qPrintable(componentKey));
                    QVERIFY2(qFuzzyCompare(control->spinBox()->maximum(), field.range.max),
                             qPrintable(componentKey));
                    const double before = field.get(f.document().preset(), c);
                    QDoubleSpinBox* spin = control->spinBox();
                    spin->setValue(spin->value() == spin->maximum() ? spin->value() - spin->singleStep()
                                                                    : spin->value() + spin->singleStep());
                    QVERIFY2(field.get(f.document().preset(), c) != before, qPrintable(componentKey));
                }
                break;
            }
            case fur::FieldType::Text:
            case fur::FieldType::Stops:
                break;
            }
        }
    }

    void everyNumberControlReachesThePreset()
    {
        // Each slider/spin pair changes the preset (the value it shows is the preset's).
        for (const QString& key : panel().numberKeys()) {
            furstudio::NumberControl* control = panel().number(key);
            QDoubleSpinBox* spin = control->spinBox();
            const fur::Preset before = f.document().preset();
            const double target = spin->value() == spin->maximum() ? spin->value() - spin->singleStep()
                                                                   : spin->value() + spin->singleStep();
            spin->setValue(target);
            QVERIFY2(f.prompter().errors.isEmpty(), qPrintable(key + ": " + f.prompter().errors.join('\n')));
            QVERIFY2(!(f.document().preset() == before), qPrintable(key));
            QCOMPARE(control->value(), spin->value());
        }
    }
};

int runControlTests(int argc, char** argv)
{
    ControlTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "control_test.moc"
