// The brush in the viewport (docs/grooming.md, "Painting in the editor"):
// strokes comb the direction map and cut the length map where the mesh is
// under the cursor, each stroke one undo step restoring the map's bytes
// exactly, painted rectangles written to the GPU in place, the outline on
// the surface, X mirror, and painted maps saved beside the preset, exported,
// reopened and rendered by the command-line tool as the editor shows them.
#include "editor_fixture.hpp"

#include "brush_bar.hpp"
#include "brush_tool.hpp"
#include "direction_overlay.hpp"
#include "number_control.hpp"
#include "painted_map.hpp"
#include "parameter_panel.hpp"
#include "scripted_stroke.hpp"
#include "viewport.hpp"

#include <fur/image/image_io.hpp>
#include <fur/image/image_metrics.hpp>
#include <fur/material/material_textures.hpp>
#include <fur/mesh/mesh_picker.hpp>
#include <fur/preset/preset_io.hpp>

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QProcess>
#include <QTest>
#include <QUndoStack>
#include <QWheelEvent>
#include <cmath>

using furstudio::BrushTool;
using furstudio::PaintableMap;

namespace {

// Texels that differ between two maps of one size.
int changedTexels(const fur::Image& a, const fur::Image& b)
{
    int n = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
            for (int c = 0; c < a.channels; ++c)
                if (a.at(x, y, c) != b.at(x, y, c)) {
                    ++n;
                    break;
                }
    return n;
}

double largestDifference(const fur::Image& a, const fur::Image& b)
{
    double d = 0.0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i)
        d = std::max(d, double(std::abs(a.pixels[i] - b.pixels[i])));
    return d;
}

} // namespace

class PaintTest : public QObject {
    Q_OBJECT
    EditorFixture f;

    furstudio::Viewport& viewport() { return *f.window().viewport(); }
    BrushTool& brush() { return *f.window().brush(); }

    // Whether the ray under a widget point meets the shown (rest) mesh,
    // by a picker of the test's own.
    bool onMesh(const QPointF& point)
    {
        const fur::Mesh& mesh = viewport().mesh();
        std::vector<glm::dvec3> positions(mesh.positions.begin(), mesh.positions.end());
        const fur::MeshPicker picker(positions, mesh.indices);
        const furstudio::Viewport::Ray ray = viewport().meshRay(point);
        return picker.pick(ray.origin, ray.direction, 1.0).has_value();
    }
    QPointF centre() { return QPointF(viewport().width() / 2.0, viewport().height() / 2.0); }
    void stroke(const QPointF& from, const QPointF& to, int steps = 12)
    {
        brush().press(from);
        for (int i = 1; i <= steps; ++i)
            brush().drag(from + (to - from) * (double(i) / steps));
        brush().release();
    }
    void useBrush(BrushTool::Mode mode, double radius, double strength, bool mirror = false)
    {
        furstudio::BrushBar& bar = *f.window().brushBar();
        bar.modeBox()->setCurrentIndex(bar.modeBox()->findData(int(mode)));
        // A share of the mesh: strokes that paint the same texels at any view.
        bar.radiusUnitBox()->setCurrentIndex(bar.radiusUnitBox()->findData(int(BrushTool::RadiusUnit::Mesh)));
        bar.radiusBox()->setValue(radius * 100.0);
        bar.strengthBox()->setValue(strength * 100.0);
        bar.falloffBox()->setValue(30.0);
        bar.mirrorBox()->setChecked(mirror);
        QCOMPARE(brush().settings().mode, mode);
        QCOMPARE(brush().settings().mirrorX, mirror);
        QVERIFY(std::abs(brush().settings().radius - radius) < 1e-9);
    }
    const fur::Image& painted(PaintableMap which)
    {
        static const fur::Image none;
        const auto map = f.document().paintedMap(which);
        return map ? map->image : none;
    }

    // The preset on the box as `fur render` draws it at the viewport's
    // camera, time and background.
    fur::Image renderedByCli(const QString& preset, const QSize& size)
    {
        const QString out = f.path(QString("cli-%1.png").arg(++m_cliRuns));
        const QColor background = viewport().background();
        QProcess cli;
        cli.start(
            FUR_CLI,
            {"render", "--preset", preset, "--mesh", "box", "--size",
             QString("%1x%2").arg(size.width()).arg(size.height()), "--time", "0", "--background",
             QString("%1,%2,%3").arg(background.redF()).arg(background.greenF()).arg(background.blueF()),
             "--out", out});
        if (!cli.waitForFinished(180000) || cli.exitCode() != 0) {
            qWarning() << "fur render failed:" << cli.readAllStandardError();
            return {};
        }
        return fur::keepChannels(fur::loadImage(out.toStdString()).image, 4);
    }
    int m_cliRuns = 0;
private slots:
    void init()
    {
        QVERIFY(f.open());
        f.freeze();
        f.window().action("multisampling")->setChecked(false); // the command line's parity frame
        f.window().action("paint")->setChecked(true);
        QVERIFY(viewport().paintMode());
        QVERIFY(onMesh(centre()));
    }
    void cleanup() { f.close(); }

    void aCombStrokeIsOneUndoStepThatRestoresTheBytesExactly()
    {
        useBrush(BrushTool::Mode::Comb, 0.12, 1.0);
        QUndoStack& undo = *f.document().undoStack();
        const fur::Preset before = f.document().preset();
        const QImage beforeFrame = f.frame();
        const QPointF from = centre() - QPointF(40, 0), to = centre() + QPointF(40, 0);
        QVERIFY(onMesh(from) && onMesh(to));
        stroke(from, to);
        QVERIFY2(f.prompter().errors.isEmpty(), qPrintable(f.prompter().errors.join('\n')));
        QCOMPARE(undo.index(), 1);
        QCOMPARE(undo.text(0), QString("Comb stroke"));
        QVERIFY(f.document().isModified());
        // The slot names the painted map, the file it will be saved as;
        // Leopard combed nothing, so the comb is turned up to be seen.
        const fur::Preset& after = f.document().preset();
        QCOMPARE(after.textures.direction.kind, fur::TextureSlot::Kind::File);
        QCOMPARE(QString::fromStdString(after.textures.direction.file), QString("leopard-direction.png"));
        QCOMPARE(after.groom.strength, 1.0);
        const fur::Image stroked = painted(PaintableMap::Direction);
        QCOMPARE(stroked.width, furstudio::kPaintedMapSize);
        QCOMPARE(stroked.channels, 2);
        fur::Image neutral(stroked.width, stroked.height, 2);
        std::fill(neutral.pixels.begin(), neutral.pixels.end(), 0.5f);
        const int touched = changedTexels(stroked, neutral);
        QVERIFY2(touched > 500, qPrintable(QString::number(touched)));
        QVERIFY2(touched < stroked.width * stroked.height / 4, qPrintable(QString::number(touched)));
        const QImage afterFrame = f.frame();
        QVERIFY(afterFrame != beforeFrame);

        // A second stroke on the same map: no preset change, the texels go
        // to the GPU in place, not the whole map.
        const fur::UploadCounts counts = viewport().uploadCounts();
        stroke(centre() + QPointF(0, -30), centre() + QPointF(0, 30));
        QCOMPARE(undo.index(), 2);
        f.frame();
        QCOMPARE(viewport().uploadCounts().textures, counts.textures);
        QVERIFY(viewport().uploadCounts().regions > counts.regions);
        const fur::Image twice = painted(PaintableMap::Direction);
        QVERIFY(changedTexels(twice, stroked) > 0);

        undo.undo();
        QCOMPARE(changedTexels(painted(PaintableMap::Direction), stroked), 0);
        QCOMPARE(f.frame(), afterFrame);
        undo.undo();
        QVERIFY(f.document().preset() == before);
        QCOMPARE(f.frame(), beforeFrame);
        QVERIFY(!f.document().isModified());
        undo.redo();
        QCOMPARE(changedTexels(painted(PaintableMap::Direction), stroked), 0);
        QCOMPARE(f.frame(), afterFrame);
        undo.redo();
        QCOMPARE(changedTexels(painted(PaintableMap::Direction), twice), 0);
        // What the GPU holds after strokes written in place, undone and
        // redone, is the map: the same frame as the whole map handed over.
        const QImage inPlace = f.frame();
        viewport().setTextures(f.window().controller().loadDocumentTextures(f.document().preset()));
        QCOMPARE(f.frame(), inPlace);
    }

    void theHistoryKeepsToItsBudgetDroppingTheOldestSteps()
    {
        // A budget of about two and a half first strokes' data: each stroke
        // past it drops the oldest steps, never the newest; what is left
        // undoes and redoes exactly, and the document stays modified once
        // the saved state is gone from the history.
        useBrush(BrushTool::Mode::Comb, 0.08, 1.0);
        furstudio::Document& document = f.document();
        QUndoStack& undo = *document.undoStack();
        const QPointF c = centre();
        // Across, down, back, up...: each stroke combs its texels anew.
        const std::pair<QPointF, QPointF> strokes[] = {
            {c + QPointF(-40, -20), c + QPointF(40, -20)}, {c + QPointF(-10, -40), c + QPointF(-10, 40)},
            {c + QPointF(40, 10), c + QPointF(-40, 10)},   {c + QPointF(10, 40), c + QPointF(10, -40)},
            {c + QPointF(-40, 0), c + QPointF(40, 0)},
        };
        std::vector<fur::Image> after{painted(PaintableMap::Direction)}; // after[k]: the map after k strokes
        std::size_t budget = 0;
        for (const auto& [from, to] : strokes) {
            stroke(from, to);
            after.push_back(painted(PaintableMap::Direction));
            if (budget == 0) {
                const std::size_t one = document.historyBytes();
                QVERIFY2(one > 10000, qPrintable(QString::number(one))); // the texels, not only a preset
                budget = one * 5 / 2;
                document.setHistoryBudget(budget);
            }
            QVERIFY2(document.historyBytes() <= budget || undo.count() == 1,
                     qPrintable(QString("%1 bytes of %2").arg(document.historyBytes()).arg(budget)));
            QCOMPARE(undo.count() + document.droppedSteps(), int(after.size()) - 1);
            QCOMPARE(undo.index(), undo.count());
        }
        const int dropped = document.droppedSteps();
        QVERIFY2(dropped >= 2, qPrintable(QString::number(dropped)));
        const QImage lastFrame = f.frame();
        // Undo everything left: back to the strokes the history dropped,
        // not to before them; and still modified.
        while (undo.canUndo())
            undo.undo();
        QCOMPARE(changedTexels(painted(PaintableMap::Direction), after[std::size_t(dropped)]), 0);
        QVERIFY(document.isModified());
        QCOMPARE(document.preset().textures.direction.kind, fur::TextureSlot::Kind::File);
        while (undo.canRedo())
            undo.redo();
        QCOMPARE(changedTexels(painted(PaintableMap::Direction), after.back()), 0);
        QCOMPARE(f.frame(), lastFrame);
        // A step larger than the budget alone stays: the newest is never dropped.
        document.setHistoryBudget(1);
        stroke(strokes[1].first, strokes[1].second);
        QCOMPARE(undo.count(), 1);
        undo.undo();
        QCOMPARE(changedTexels(painted(PaintableMap::Direction), after.back()), 0);
    }

    void theMouseInPaintModePaintsAndAltOrbits()
    {
        useBrush(BrushTool::Mode::Comb, 0.1, 0.8);
        const QPoint c = centre().toPoint();
        QTest::mousePress(&viewport(), Qt::LeftButton, {}, c - QPoint(30, 0));
        for (int dx = -25; dx <= 30; dx += 5)
            QTest::mouseMove(&viewport(), c + QPoint(dx, 0));
        QTest::mouseRelease(&viewport(), Qt::LeftButton, {}, c + QPoint(30, 0));
        QCOMPARE(f.document().undoStack()->index(), 1);
        QCOMPARE(viewport().cameraMode(), furstudio::Viewport::CameraMode::Demo); // no orbit
        // Alt+drag orbits and paints nothing.
        QTest::mousePress(&viewport(), Qt::LeftButton, Qt::AltModifier, c);
        QTest::mouseMove(&viewport(), c + QPoint(40, 10));
        QTest::mouseRelease(&viewport(), Qt::LeftButton, Qt::AltModifier, c + QPoint(40, 10));
        QCOMPARE(f.document().undoStack()->index(), 1);
        QCOMPARE(viewport().cameraMode(), furstudio::Viewport::CameraMode::Orbit);
        // Paint mode off: a plain drag orbits.
        f.window().action("paint")->setChecked(false);
        QVERIFY(viewport().brushOutline().isEmpty());
    }

    void aStrokeOffTheMeshChangesNothing()
    {
        useBrush(BrushTool::Mode::Cut, 0.1, 1.0);
        const QPointF corner(5, 5);
        QVERIFY(!onMesh(corner));
        const fur::Preset before = f.document().preset();
        stroke(corner, corner + QPointF(30, 0));
        QCOMPARE(f.document().undoStack()->index(), 0);
        QVERIFY(f.document().preset() == before);
        QVERIFY(!f.document().paintedMap(PaintableMap::Length));
        QVERIFY(!f.document().isModified());
    }

    void theOutlineFollowsTheSurfaceUnderTheCursor()
    {
        useBrush(BrushTool::Mode::Comb, 0.1, 0.5);
        brush().hover(centre());
        const QPolygonF outline = viewport().brushOutline();
        QCOMPARE(outline.size(), 48);
        // Around the cursor, and as wide as the radius seen from here.
        QPointF mean(0, 0);
        for (const QPointF& p : outline)
            mean += p / double(outline.size());
        QVERIFY2(std::hypot(mean.x() - centre().x(), mean.y() - centre().y()) < 6.0,
                 qPrintable(QString("%1,%2").arg(mean.x()).arg(mean.y())));
        const QRectF box = outline.boundingRect();
        QVERIFY2(box.width() > 20 && box.width() < viewport().width() / 2.0,
                 qPrintable(QString::number(box.width())));
        // A bigger brush, a bigger circle; off the mesh, none.
        f.window().brushBar()->radiusBox()->setValue(20.0);
        brush().hover(centre());
        QVERIFY(viewport().brushOutline().boundingRect().width() > box.width() * 1.5);
        brush().hover(QPointF(5, 5));
        QVERIFY(viewport().brushOutline().isEmpty());
    }

    void theXMirrorPaintsTheOtherSideToo()
    {
        // On the sphere (the box's faces share their UVs): the mirror image
        // is on the other side of the plane x = 0, painted as much.
        QVERIFY(f.window().controller().importMesh("sphere"));
        f.frame();
        QVERIFY(onMesh(centre()));
        useBrush(BrushTool::Mode::Shorten, 0.08, 1.0);
        const QPointF from = centre() + QPointF(-20, 25), to = centre() + QPointF(20, 25);
        QVERIFY(onMesh(from) && onMesh(to));
        stroke(from, to);
        fur::Image full(painted(PaintableMap::Length).width, painted(PaintableMap::Length).height, 1);
        std::fill(full.pixels.begin(), full.pixels.end(), 1.0f);
        const int one = changedTexels(painted(PaintableMap::Length), full);
        QVERIFY(one > 100);
        f.document().undoStack()->undo();
        useBrush(BrushTool::Mode::Shorten, 0.08, 1.0, true);
        stroke(from, to);
        const int both = changedTexels(painted(PaintableMap::Length), full);
        QVERIFY2(both > one * 1.7 && both < one * 2.3, qPrintable(QString("%1 %2").arg(one).arg(both)));
    }

    void aCutIsSavedBesideThePresetReopenedAndRenderedByTheCommandLine()
    {
        useBrush(BrushTool::Mode::Cut, 0.15, 1.0);
        const QColor background = viewport().background();
        const double furBefore = coverage(f.frame(), background);
        stroke(centre() - QPointF(50, 0), centre() + QPointF(50, 0));
        const fur::Preset& cut = f.document().preset();
        QCOMPARE(cut.length.source, fur::LengthSource::Texture);
        QCOMPARE(cut.length.mapSpace, fur::LengthMapSpace::Mesh);
        QVERIFY(coverage(f.frame(), background) < furBefore); // a bald stripe
        const QImage shown = f.frame();

        const QString json = f.path("cut/wolf.json");
        QVERIFY(f.window().controller().saveAs(json));
        QVERIFY2(f.prompter().errors.isEmpty(), qPrintable(f.prompter().errors.join('\n')));
        QVERIFY(!f.document().isModified());
        QCOMPARE(QString::fromStdString(f.document().preset().textures.length.file),
                 QString("wolf-length.png"));
        QVERIFY(QFile::exists(f.path("cut/wolf-length.png")));
        // The file holds the map to 16 bits.
        const fur::Preset saved = fur::loadPresetFile(json.toStdString());
        const fur::MaterialTextures loaded = fur::loadMaterialTextures(saved.textures, json.toStdString());
        QVERIFY(largestDifference(loaded.length, painted(PaintableMap::Length)) <= 0.5 / 65535.0 + 1e-7);

        // Painting on after the save, then Save: the file follows.
        stroke(centre() + QPointF(0, -40), centre() + QPointF(0, 40));
        QVERIFY(f.document().isModified());
        QVERIFY(f.window().controller().save());
        const fur::MaterialTextures again =
            fur::loadMaterialTextures(fur::loadPresetFile(json.toStdString()).textures, json.toStdString());
        QVERIFY(largestDifference(again.length, painted(PaintableMap::Length)) <= 0.5 / 65535.0 + 1e-7);
        const QImage painted2 = f.frame();
        QVERIFY(painted2 != shown);

        // Reopened from disk: the same picture.
        QVERIFY(f.window().controller().openPreset(json));
        QVERIFY(!f.document().paintedMap(PaintableMap::Length)); // read from the file now
        const QImage reopened = f.frame();
        QVERIFY2(fur::compareImages(toImage(reopened), toImage(painted2)).psnr > 50.0, "reopened");

        // The command-line tool, same size, camera, time and background.
        const double psnr = fur::compareImages(toImage(reopened), renderedByCli(json, reopened.size())).psnr;
        QVERIFY2(psnr > 45.0, qPrintable(QString::number(psnr)));
    }

    void saveAsOfAnUntitledDocumentWithStrokesKeepsTheHistory()
    {
        // Reported: nine steps, reproduced with one stroke on Cow; Save As
        // emptied the undo history because the painted map's name changed.
        QVERIFY(f.window().controller().newFromBuiltin("cow"));
        f.freeze();
        QVERIFY(f.document().path().isEmpty());
        QCOMPARE(f.document().undoStack()->count(), 0);
        const QImage untouched = f.frame();
        useBrush(BrushTool::Mode::Cut, 0.15, 1.0);
        stroke(centre() - QPointF(50, 0), centre() + QPointF(50, 0));
        useBrush(BrushTool::Mode::Comb, 0.12, 1.0);
        stroke(centre() + QPointF(0, -40), centre() + QPointF(0, 40));
        QUndoStack& undo = *f.document().undoStack();
        const int steps = undo.count();
        QVERIFY(steps >= 2);
        const QImage painted2 = f.frame();

        const QString json = f.path("saved/cow-cut.json");
        QVERIFY(f.window().controller().saveAs(json));
        QVERIFY2(f.prompter().errors.isEmpty(), qPrintable(f.prompter().errors.join('\n')));
        QCOMPARE(undo.count(), steps);
        QCOMPARE(undo.index(), steps);
        QVERIFY(!f.document().isModified());
        QCOMPARE(QString::fromStdString(f.document().preset().textures.length.file),
                 QString("cow-cut-length.png"));
        QCOMPARE(QString::fromStdString(f.document().preset().textures.direction.file),
                 QString("cow-cut-direction.png"));
        QCOMPARE(f.frame(), painted2); // saving changes nothing on screen

        // Undo goes back through both strokes to the untouched Cow, redo
        // forward to the saved state, which is clean again, with the names
        // the files were saved under.
        undo.undo();
        QVERIFY(f.document().isModified());
        undo.undo();
        QVERIFY(undo.index() <= steps - 2);
        while (undo.canUndo())
            undo.undo();
        QCOMPARE(f.frame(), untouched);
        while (undo.canRedo())
            undo.redo();
        QVERIFY(!f.document().isModified());
        QCOMPARE(f.frame(), painted2);
        QCOMPARE(QString::fromStdString(f.document().preset().textures.length.file),
                 QString("cow-cut-length.png"));
        QVERIFY(f.window().controller().save());
        QVERIFY(QFile::exists(f.path("saved/cow-cut-length.png")));
        QVERIFY(QFile::exists(f.path("saved/cow-cut-direction.png")));
    }

    void aCombedSwirlOnTheWolfHangingUnderGravityIsSavedReopenedExportedAndRenderedTheSame()
    {
        // The walk-through: Timber Wolf's long fur hung under
        // gravity with the panel, combed into a swirl with the brush.
        QVERIFY(f.window().controller().newFromBuiltin("timber-wolf"));
        f.window().panel()->number("groom.gravity")->spinBox()->setValue(0.8);
        QCOMPARE(f.document().preset().groom.gravity, 0.8);
        useBrush(BrushTool::Mode::Comb, 0.1, 0.8);
        const QPointF c = centre();
        std::vector<QPointF> swirl;
        for (int i = 0; i <= 24; ++i) {
            const double t = i / 24.0 * 1.75 * 2.0 * 3.14159265358979, r = 25.0 + 35.0 * i / 24.0;
            swirl.push_back(c + QPointF(r * std::cos(t), r * std::sin(t)));
        }
        brush().press(swirl.front());
        for (const QPointF& p : swirl)
            brush().drag(p);
        brush().release();
        QCOMPARE(f.document().undoStack()->index(), 2); // gravity, then the stroke
        const QImage shown = f.frame();

        const QString json = f.path("wolf/hanging-wolf.json");
        QVERIFY(f.window().controller().saveAs(json));
        QVERIFY(QFile::exists(f.path("wolf/hanging-wolf-direction.png")));
        QVERIFY(f.window().controller().openPreset(json));
        QVERIFY2(fur::compareImages(toImage(f.frame()), toImage(shown)).psnr > 50.0, "reopened");
        QVERIFY(f.window().controller().exportBundle(f.path("bundles"))); // named after the document
        for (const QString& preset : {json, f.path("bundles/hanging-wolf/hanging-wolf.json")}) {
            const double psnr = fur::compareImages(toImage(shown), renderedByCli(preset, shown.size())).psnr;
            QVERIFY2(psnr > 45.0, qPrintable(preset + ": " + QString::number(psnr)));
        }
    }

    void exportBakesThePaintedMapsAsTheyAre()
    {
        useBrush(BrushTool::Mode::Comb, 0.12, 1.0);
        stroke(centre() - QPointF(40, 10), centre() + QPointF(40, 10));
        useBrush(BrushTool::Mode::Lengthen, 0.12, 1.0); // full length already: changes nothing
        stroke(centre(), centre() + QPointF(10, 0));
        QVERIFY(!f.document().paintedMap(PaintableMap::Length));
        QCOMPARE(f.document().undoStack()->index(), 1);
        QVERIFY(
            f.window().controller().exportBundle(f.path("bundles"))); // unsaved: the map is only in memory
        const QString json = f.path("bundles/leopard/leopard.json");
        const fur::Preset exported = fur::loadPresetFile(json.toStdString());
        QCOMPARE(QString::fromStdString(exported.textures.direction.file), QString("direction.png"));
        const fur::MaterialTextures textures =
            fur::loadMaterialTextures(exported.textures, json.toStdString());
        QVERIFY(largestDifference(textures.direction, painted(PaintableMap::Direction)) <=
                0.5 / 65535.0 + 1e-7);
        // The bundle opened shows the fur as combed here.
        const QImage shown = f.frame();
        f.prompter().saveChoices.enqueue(furstudio::SaveChoice::Discard);
        QVERIFY(f.window().controller().openPreset(json));
        QVERIFY2(fur::compareImages(toImage(f.frame()), toImage(shown)).psnr > 50.0, "exported");
    }

    void anAutosaveAfterACrashBringsThePaintedMapBack()
    {
        useBrush(BrushTool::Mode::Comb, 0.12, 1.0);
        stroke(centre() - QPointF(40, 0), centre() + QPointF(40, 0));
        f.window().controller().autosaveNow();
        QVERIFY(QFile::exists(f.path("recovery/recovery-direction.png")));
        // A second window on the same folders, as after a crash.
        ScriptedPrompter prompter;
        prompter.restoreAnswer = true;
        const auto restored = f.windowAfterCrash(prompter);
        QVERIFY2(prompter.errors.isEmpty(), qPrintable(prompter.errors.join('\n')));
        const auto map = restored->controller().document().paintedMap(PaintableMap::Direction);
        QVERIFY(map);
        QVERIFY(largestDifference(map->image, painted(PaintableMap::Direction)) <= 0.5 / 65535.0 + 1e-7);
        QVERIFY(restored->controller().textures().direction.width == map->image.width);
    }

    void aWrittenStrokeIsReadOrRefusedWithTheReason()
    {
        QString error;
        const auto stroke = furstudio::parseScriptedStroke("smooth-length:12.5:0.1,0.2;0.9,0.8", &error);
        QVERIFY2(stroke, qPrintable(error));
        QCOMPARE(stroke->mode, BrushTool::Mode::SmoothLength);
        QCOMPARE(stroke->radius, 0.125);
        QCOMPARE(int(stroke->points.size()), 2);
        QCOMPARE(stroke->points[1], QPointF(0.9, 0.8));
        for (const char* bad : {"comb:10", "brush:10:0.5,0.5", "comb:0:0.5,0.5", "comb:10:0.5",
                                "comb:10:1.5,0.5", "comb:10:"}) {
            error.clear();
            QVERIFY2(!furstudio::parseScriptedStroke(bad, &error), bad);
            QVERIFY2(error.contains(bad), qPrintable(error));
        }
        // Played, it paints as a stroke by hand does: one undo step.
        const auto played = furstudio::parseScriptedStroke("cut:10:0.4,0.5;0.6,0.5", &error);
        QVERIFY(played);
        furstudio::playScriptedStroke(*played, brush(), viewport());
        QCOMPARE(f.document().undoStack()->index(), 1);
        QCOMPARE(f.document().preset().length.source, fur::LengthSource::Texture);
        QVERIFY(!viewport().brushOutline().isEmpty());
    }
    void undoAcrossASlotChangeBringsBackTheMapThatSlotNamed()
    {
        useBrush(BrushTool::Mode::Comb, 0.12, 1.0);
        stroke(centre() - QPointF(40, 0), centre() + QPointF(40, 0));
        const auto first = f.document().paintedMap(PaintableMap::Direction);
        const fur::Image firstImage = first->image;
        const QImage firstFrame = f.frame();
        // The slot changed to a generator, then painted again: a new map,
        // under another name.
        fur::Preset generated = f.document().preset();
        generated.textures.direction =
            fur::TextureSlot::fromGenerator({"combed", 3, 64, {{"angle", 90.0}}, {}});
        QVERIFY(f.window().controller().applyEdit(generated, "direction", "textures.direction", false));
        stroke(centre() + QPointF(0, -40), centre() + QPointF(0, 40));
        const auto second = f.document().paintedMap(PaintableMap::Direction);
        QVERIFY(second && second != first);
        QCOMPARE(QString::fromStdString(second->file), QString("leopard-direction-2.png"));
        QCOMPARE(second->image.width, 64); // the generator's image, painted on
        QUndoStack& undo = *f.document().undoStack();
        undo.undo(); // the second stroke, and the map it made
        QCOMPARE(f.document().preset().textures.direction.kind, fur::TextureSlot::Kind::Generator);
        QVERIFY(!f.document().paintedMap(PaintableMap::Direction));
        undo.undo(); // the slot change: the first map is back, as it was
        QVERIFY(f.document().paintedMap(PaintableMap::Direction) == first);
        QCOMPARE(changedTexels(first->image, firstImage), 0);
        QCOMPARE(f.frame(), firstFrame);
        undo.redo();
        undo.redo();
        QVERIFY(f.document().paintedMap(PaintableMap::Direction) == second);
    }

    void aModeChangeMidStrokeWaitsForTheNextStrokeAndUndoWaitsForItsEnd()
    {
        useBrush(BrushTool::Mode::Comb, 0.12, 1.0);
        brush().press(centre() - QPointF(40, 0));
        brush().drag(centre() - QPointF(20, 0));
        QVERIFY(!f.window().action("undo")->isEnabled());
        QVERIFY(!f.window().action("open")->isEnabled());
        f.window().brushBar()->modeBox()->setCurrentIndex(
            f.window().brushBar()->modeBox()->findData(int(BrushTool::Mode::Cut)));
        brush().drag(centre() + QPointF(20, 0));
        brush().drag(centre() + QPointF(40, 0));
        brush().release();
        QCOMPARE(f.document().undoStack()->index(), 1);
        QCOMPARE(f.document().undoStack()->text(0), QString("Comb stroke"));
        QVERIFY(!f.document().paintedMap(PaintableMap::Length));
        QVERIFY(f.window().action("undo")->isEnabled());
        QVERIFY(f.window().action("open")->isEnabled());
        // Paint mode switched off mid-stroke ends the stroke there.
        QTest::mousePress(&viewport(), Qt::LeftButton, {}, centre().toPoint());
        QTest::mouseMove(&viewport(), centre().toPoint() + QPoint(0, 30));
        f.window().action("paint")->setChecked(false);
        QVERIFY(!brush().stroking());
        QCOMPARE(f.document().undoStack()->index(), 2);
        QCOMPARE(f.document().undoStack()->text(1), QString("Cut stroke"));
    }

    void reopeningTheFileShowsTheFileNotTheDiscardedStrokes()
    {
        const QString json = f.path("kept/leopard.json");
        QVERIFY(f.window().controller().saveAs(json));
        const QImage saved = f.frame();
        useBrush(BrushTool::Mode::Comb, 0.12, 1.0);
        stroke(centre() - QPointF(40, 0), centre() + QPointF(40, 0));
        QVERIFY(f.frame() != saved);
        f.prompter().saveChoices.enqueue(furstudio::SaveChoice::Discard);
        QVERIFY(f.window().controller().openPreset(json));
        QVERIFY(!f.document().paintedMap(PaintableMap::Direction));
        QCOMPARE(f.frame(), saved);
    }

    void aLengthMapTiledByRealSizeStartsThePaintedMapAtFullLength()
    {
        // Per UV the tiled map is resampled over the mesh's UVs; by real size
        // each island tiles at its own rate, which the map alone cannot
        // know: the painted map starts at full length.
        fur::Preset preset = f.document().preset();
        preset.length.source = fur::LengthSource::Texture;
        fur::Image shown(4, 4, 1);
        for (std::size_t i = 0; i < shown.pixels.size(); ++i)
            shown.pixels[i] = float(i) / 16.0f;
        const fur::Image perUv = furstudio::startingMap(preset, PaintableMap::Length, shown);
        QVERIFY(*std::min_element(perUv.pixels.begin(), perUv.pixels.end()) < 0.5f);
        preset.textures.tileSize = 10.0;
        const fur::Image bySize = furstudio::startingMap(preset, PaintableMap::Length, shown);
        QVERIFY(!bySize.empty());
        QVERIFY(std::all_of(bySize.pixels.begin(), bySize.pixels.end(), [](float v) { return v == 1.0f; }));
    }

    void theBrushSettingsShowOnlyWhilePaintingAndBWorksFromAnyWindow()
    {
        // Painting (init): the bar shows; paint off, it hides, the Paint
        // toggle stays. B is the application's, not only the main window's.
        // (A tool bar lays its widgets out on the next events.)
        QCoreApplication::processEvents();
        QVERIFY(f.window().brushBar()->isVisibleTo(&f.window()));
        f.window().action("paint")->setChecked(false);
        QCoreApplication::processEvents();
        QVERIFY(!f.window().brushBar()->isVisibleTo(&f.window()));
        QCOMPARE(f.window().action("paint")->shortcutContext(), Qt::ApplicationShortcut);
        QCOMPARE(f.window().action("paint")->shortcut(), QKeySequence(Qt::Key_B));
        f.window().action("paint")->setChecked(true);
        QCoreApplication::processEvents();
        QVERIFY(f.window().brushBar()->isVisibleTo(&f.window()));
    }

    void theDirectionOverlayDrawsTheCombWhereItCombedAndToggles()
    {
        QVERIFY(f.window().controller().importMesh("sphere"));
        f.frame();
        QCheckBox* show = f.window().brushBar()->directionBox();
        show->setChecked(true);
        QVERIFY(brush().settings().showDirection);
        f.frame();
        // Leopard combs nothing: no direction map, no strokes.
        QVERIFY(viewport().directionStrokes().empty());

        // Combed to the right across the middle: under the stroke the overlay
        // points right in the view; well above and below it, nothing bends.
        useBrush(BrushTool::Mode::Comb, 0.12, 1.0);
        stroke(centre() + QPointF(-60, 0), centre() + QPointF(60, 0));
        f.frame();
        const std::vector<QLineF> strokes = viewport().directionStrokes();
        int under = 0;
        for (const QLineF& l : strokes) {
            const QPointF offset = l.p1() - centre();
            if (std::abs(offset.x()) < 30 && std::abs(offset.y()) < 30) {
                ++under;
                QVERIFY2(l.dx() > 0.9 * l.length() && l.length() > 0.5 * furstudio::kDirectionLength,
                         qPrintable(QString("%1,%2 %3").arg(l.dx()).arg(l.dy()).arg(l.length())));
            }
            QVERIFY2(std::abs(offset.y()) < 100, qPrintable(QString::number(offset.y())));
        }
        QVERIFY2(under >= 4, qPrintable(QString::number(under)));
        // A second comb, downwards on the left: there the overlay points down
        // (the tangent frame's other axis, and its handedness).
        stroke(centre() + QPointF(-90, -50), centre() + QPointF(-90, 50));
        f.frame();
        int down = 0;
        for (const QLineF& l : viewport().directionStrokes()) {
            const QPointF offset = l.p1() - (centre() + QPointF(-90, 0));
            if (std::abs(offset.x()) < 20 && std::abs(offset.y()) < 30) {
                ++down;
                QVERIFY2(l.dy() > 0.9 * l.length(), qPrintable(QString("%1,%2").arg(l.dx()).arg(l.dy())));
            }
        }
        QVERIFY2(down >= 2, qPrintable(QString::number(down)));
        f.document().undoStack()->undo(); // back to the one comb

        // Undo takes the comb away, and the overlay with it.
        f.document().undoStack()->undo();
        f.frame();
        for (const QLineF& l : viewport().directionStrokes())
            QVERIFY(l.length() < furstudio::kDirectionShortest * 2);
        f.document().undoStack()->redo();
        f.frame();
        QCOMPARE(viewport().directionStrokes().size(), strokes.size());

        // Off, or out of paint mode: none; on again, back.
        show->setChecked(false);
        f.frame();
        QVERIFY(viewport().directionStrokes().empty());
        show->setChecked(true);
        f.window().action("paint")->setChecked(false);
        f.frame();
        QVERIFY(viewport().directionStrokes().empty());
        f.window().action("paint")->setChecked(true);
        f.frame();
        QCOMPARE(viewport().directionStrokes().size(), strokes.size());
        show->setChecked(false); // the setting is remembered: leave it as found
    }

    void aRadiusInPixelsStaysOnScreenAndFSetsItByThePointer()
    {
        QVERIFY(f.window().controller().importMesh("sphere"));
        f.frame();
        furstudio::BrushBar& bar = *f.window().brushBar();
        bar.falloffBox()->setValue(50.0);
        const auto width = [&] {
            brush().hover(centre());
            return viewport().brushOutline().boundingRect().width();
        };
        const auto zoomIn = [&] {
            const QPointF at = centre();
            QWheelEvent wheel(at, viewport().mapToGlobal(at), QPoint(), QPoint(0, 120), Qt::NoButton,
                              Qt::NoModifier, Qt::NoScrollPhase, false);
            QApplication::sendEvent(&viewport(), &wheel);
            f.frame();
        };
        // A share of the mesh grows on screen as the view zooms in ...
        bar.radiusUnitBox()->setCurrentIndex(bar.radiusUnitBox()->findData(int(BrushTool::RadiusUnit::Mesh)));
        bar.radiusBox()->setValue(10.0);
        const double meshBefore = width();
        zoomIn();
        QVERIFY2(width() > 1.1 * meshBefore, qPrintable(QString("%1 %2").arg(meshBefore).arg(width())));
        // ... pixels do not: 40 px is a circle 80 px across at the sphere's middle, which faces the eye.
        bar.radiusUnitBox()->setCurrentIndex(
            bar.radiusUnitBox()->findData(int(BrushTool::RadiusUnit::Screen)));
        bar.radiusBox()->setValue(40.0);
        QCOMPARE(brush().settings().unit, BrushTool::RadiusUnit::Screen);
        QCOMPARE(brush().settings().radiusPixels, 40.0);
        QVERIFY(std::abs(brush().settings().radius - 0.1) < 1e-9); // the other unit's, kept
        const double pixelsBefore = width();
        QVERIFY2(std::abs(pixelsBefore - 80.0) < 4.0, qPrintable(QString::number(pixelsBefore)));
        zoomIn();
        QVERIFY2(std::abs(width() - 80.0) < 4.0, qPrintable(QString::number(width())));
        // The falloff's inner edge is drawn inside, half as wide at 50 %.
        const double inner = viewport().brushFalloffOutline().boundingRect().width();
        QVERIFY2(std::abs(inner - 40.0) < 4.0, qPrintable(QString::number(inner)));

        // F while painting: the brush's, not Frame Mesh's; Shift+F the strength's.
        QCOMPARE(f.window().action("brushRadius")->shortcut(), QKeySequence(Qt::Key_F));
        QCOMPARE(f.window().action("brushStrength")->shortcut(), QKeySequence(Qt::SHIFT | Qt::Key_F));
        QVERIFY(f.window().action("frame")->shortcut().isEmpty());
        // The radius follows the pointer's distance from the circle's centre
        // (its edge starts under the pointer); a click keeps it, painting nothing.
        brush().beginAdjusting(BrushTool::Adjust::Radius, centre());
        QVERIFY(brush().adjusting());
        brush().hover(centre() + QPointF(20.0, 0.0));
        QCOMPARE(brush().settings().radiusPixels, 60.0);
        QCOMPARE(bar.radiusBox()->value(), 60.0); // the bar follows
        QVERIFY(std::abs(viewport().brushOutline().boundingRect().width() - 120.0) < 1.0);
        brush().press(centre() + QPointF(20.0, 0.0));
        brush().release();
        QVERIFY(!brush().adjusting());
        QCOMPARE(f.document().undoStack()->count(), 0);
        QCOMPARE(furstudio::BrushBar::savedSettings().radiusPixels, 60.0);
        // The strength: right raises it; Esc takes it back.
        bar.strengthBox()->setValue(50.0);
        const double strength = brush().settings().strength;
        brush().beginAdjusting(BrushTool::Adjust::Strength, centre());
        brush().hover(centre() + QPointF(40.0, 0.0));
        QVERIFY(std::abs(brush().settings().strength - (strength + 40.0 * BrushTool::kStrengthPerPixel)) <
                1e-9);
        f.window().action("brushCancel")->trigger();
        QVERIFY(!brush().adjusting());
        QCOMPARE(brush().settings().strength, strength);
        // Out of paint mode F frames the mesh again.
        f.window().action("paint")->setChecked(false);
        QCOMPARE(f.window().action("frame")->shortcut(), QKeySequence(Qt::Key_F));
        QVERIFY(!f.window().action("brushRadius")->isEnabled());
        f.window().action("paint")->setChecked(true);
        bar.radiusUnitBox()->setCurrentIndex(bar.radiusUnitBox()->findData(int(BrushTool::RadiusUnit::Mesh)));
    }

    void theMapViewShowsThePaintedMapInUvSpaceAsItIsPainted()
    {
        QVERIFY(f.window().controller().importMesh("sphere"));
        f.frame();
        QComboBox* map = f.window().brushBar()->mapBox();
        map->setCurrentIndex(map->findData(int(furstudio::MapInset::Length)));
        QCOMPARE(brush().settings().showMap, furstudio::MapInset::Length);
        // Nothing painted yet: the corner says so (a short picture, not a map).
        QVERIFY(!viewport().mapInsetPicture().isNull());
        QVERIFY(viewport().mapInsetPicture().height() < furstudio::kMapInsetSize);

        // A cut: the picture is the length map, texel for texel at its pixels' centres.
        useBrush(BrushTool::Mode::Cut, 0.1, 1.0);
        stroke(centre() + QPointF(-40, 0), centre() + QPointF(40, 0));
        const fur::Image& length = painted(PaintableMap::Length);
        const QImage picture = viewport().mapInsetPicture();
        QCOMPARE(picture.size(), QSize(furstudio::kMapInsetSize, furstudio::kMapInsetSize));
        int cut = 0;
        for (int y = 0; y < picture.height(); y += 3)
            for (int x = 0; x < picture.width(); x += 3) {
                const int tx = int((x + 0.5) * length.width / picture.width());
                const int ty = int((y + 0.5) * length.height / picture.height());
                const int expected = int(std::clamp(length.at(tx, ty, 0), 0.0f, 1.0f) * 255.0f + 0.5f);
                QCOMPARE(qRed(picture.pixel(x, y)), expected);
                cut += expected < 128;
            }
        QVERIFY2(cut > 10, qPrintable(QString::number(cut)));
        // The direction map: red and green are the map's, over mid-grey.
        map->setCurrentIndex(map->findData(int(furstudio::MapInset::Direction)));
        useBrush(BrushTool::Mode::Comb, 0.1, 1.0);
        stroke(centre() + QPointF(-40, 20), centre() + QPointF(40, 20));
        const fur::Image& direction = painted(PaintableMap::Direction);
        const QImage combed = viewport().mapInsetPicture();
        int bent = 0;
        for (int y = 0; y < combed.height(); y += 3)
            for (int x = 0; x < combed.width(); x += 3) {
                const int tx = int((x + 0.5) * direction.width / combed.width());
                const int ty = int((y + 0.5) * direction.height / combed.height());
                const QRgb p = combed.pixel(x, y);
                QCOMPARE(qGreen(p), int(std::clamp(direction.at(tx, ty, 1), 0.0f, 1.0f) * 255.0f + 0.5f));
                QCOMPARE(qBlue(p), 128);
                bent += std::abs(qRed(p) - 128) > 20;
            }
        QVERIFY2(bent > 10, qPrintable(QString::number(bent)));
        // Out of paint mode, or no map chosen: none.
        f.window().action("paint")->setChecked(false);
        QVERIFY(viewport().mapInsetPicture().isNull());
        f.window().action("paint")->setChecked(true);
        QVERIFY(!viewport().mapInsetPicture().isNull());
        map->setCurrentIndex(map->findData(int(furstudio::MapInset::None)));
        QVERIFY(viewport().mapInsetPicture().isNull());
    }

    void theBrushBarRemembersItsSettings()
    {
        useBrush(BrushTool::Mode::SmoothLength, 0.07, 0.25, true);
        const BrushTool::Settings saved = furstudio::BrushBar::savedSettings();
        QCOMPARE(saved, brush().settings());
        QCOMPARE(saved.mode, BrushTool::Mode::SmoothLength);
        QVERIFY(std::abs(saved.strength - 0.25) < 1e-9);
    }
};

int runPaintTests(int argc, char** argv)
{
    PaintTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "paint_test.moc"
